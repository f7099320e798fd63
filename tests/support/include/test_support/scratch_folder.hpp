// A scratch folder of its own for each test process, removed with its
// contents when the object goes. ctest runs every test case as a separate
// process, in parallel: a fixed folder name let one case overwrite the files
// another case was reading (CI failure of BadInput.EigengraspLength...).
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace test_support {

class ScratchFolder {
 public:
  // Creates `<temp>/<tag>_<pid>`.
  explicit ScratchFolder(const std::string& tag)
      : path_(std::filesystem::temp_directory_path() / (tag + "_" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(path_);
  }
  ~ScratchFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

}  // namespace test_support
