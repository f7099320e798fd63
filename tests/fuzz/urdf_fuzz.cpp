// Fuzzes the bare-URDF hand loader (a URDF file from whoever adds a hand;
// urdfdom and tinyxml2 underneath): any text, written to a file and loaded
// as a hand of one rigid DOF per movable joint. Checks that a refused file
// throws the loader's one error type (std::runtime_error) with a message,
// never anything else, and that an accepted hand has DOFs with finite
// limits in order and finite link poses at its lower, middle and upper
// limits.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "fuzz_entry_points.hpp"
#include "fuzz_support.hpp"
#include "planner/models/hand_loader.hpp"
#include "usable_hand.hpp"

namespace hand_fuzz {

int urdf_one_input(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("urdf_fuzz_" + std::to_string(::getpid()) + ".urdf");
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  std::optional<planner::models::HandModel> hand;
  try {
    hand.emplace(planner::models::load_hand_urdf(path.string(), planner::models::PackagePath{}));
  } catch (const std::runtime_error& error) {
    check(std::string(error.what()).size() > 0);
  }
  std::filesystem::remove(path);
  if (!hand) {
    return 0;
  }
  check_usable_hand(*hand);
  return 0;
}

}  // namespace hand_fuzz

#ifndef HAND_FUZZ_NO_ENTRY_POINT
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return hand_fuzz::urdf_one_input(data, size);
}
#endif
