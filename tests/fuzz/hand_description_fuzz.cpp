// Fuzzes the hand-description reader (a YAML file from whoever adds a hand;
// README "Adding a hand"): any text, as a description of the shipped Barrett
// URDF, written to a file beside a copy of that URDF and loaded through the
// real loader. Checks that a refused description throws the loader's one
// error type (std::runtime_error) with a message, never anything else, and
// that an accepted one is a hand the planner can use: at least one DOF, each
// with finite limits in order, and finite link poses from forward kinematics
// at the lower limits, the middle and the upper limits.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "fuzz_entry_points.hpp"
#include "fuzz_support.hpp"
#include "planner/models/hand_loader.hpp"
#include "usable_hand.hpp"

namespace hand_fuzz {
namespace {

// A folder of this process's own with the URDF the descriptions name.
const std::filesystem::path& work_folder() {
  static const std::filesystem::path folder = [] {
    std::filesystem::path path = std::filesystem::temp_directory_path() /
                                 ("hand_description_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(path);
    std::filesystem::copy_file(std::string(HAND_DATA_DIR) + "/hands/barrett/barrett.urdf",
                               path / "barrett.urdf",
                               std::filesystem::copy_options::overwrite_existing);
    return path;
  }();
  return folder;
}

}  // namespace

int hand_description_one_input(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path yaml = work_folder() / "hand.yaml";
  {
    std::ofstream out(yaml, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  planner::models::PackagePath packages;
  packages.add_root(work_folder().string());
  std::optional<planner::models::HandModel> hand;
  try {
    hand.emplace(planner::models::load_hand_description(yaml.string(), packages));
  } catch (const std::runtime_error& error) {
    check(std::string(error.what()).size() > 0);
    return 0;
  }
  check(hand->dof_count() >= 1);
  check_usable_hand(*hand);
  return 0;
}

}  // namespace hand_fuzz

#ifndef HAND_FUZZ_NO_ENTRY_POINT
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return hand_fuzz::hand_description_one_input(data, size);
}
#endif
