// Follows a text file another process appends to (tail -f): each poll()
// hands the complete lines written since the last one to a callback. The
// file may not exist yet; poll() keeps trying to open it. Not real-time.
#pragma once

#include <functional>
#include <string>
#include <string_view>

namespace sim {

class TextFileFollower {
 public:
  explicit TextFileFollower(std::string path) : path_(std::move(path)) {}
  ~TextFileFollower();
  TextFileFollower(const TextFileFollower&) = delete;
  TextFileFollower& operator=(const TextFileFollower&) = delete;

  // Reads what is there without waiting; returns the number of lines handed on.
  std::size_t poll(const std::function<void(std::string_view line)>& on_line);

 private:
  std::string path_;
  int fd_ = -1;
  std::string partial_;  // a line not finished yet
};

}  // namespace sim
