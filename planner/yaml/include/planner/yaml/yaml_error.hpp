// The one error of every YAML file the project reads (configuration,
// scenarios, hand descriptions), and its one message format:
//   FILE:LINE: key 'a.b.c': problem
// (": LINE" left out when the line is not known, "key '...': " when the
// problem is the whole document's). No yaml-cpp here, so headers that only
// report errors need not see it.
#pragma once

#include <stdexcept>
#include <string>

namespace planner::yaml {

struct ErrorInfo {
  std::string source;  // file name, or what the caller called the text
  std::string key;  // dotted path of the offending key ("hand.dofs[1].max_rad"); "" = the document
  int line = 0;     // 1-based, 0 when unknown
  std::string problem;  // what is wrong and what is expected

  // "handctl.yaml:12: key 'rt.rate_hz': must be a number, got 'fast'"
  std::string message() const;
};

// Thrown by the checked reader (checked_yaml.hpp); what() is info().message().
class Error : public std::runtime_error {
 public:
  explicit Error(ErrorInfo info);
  const ErrorInfo& info() const noexcept { return info_; }
  const std::string& source() const noexcept { return info_.source; }
  const std::string& key() const noexcept { return info_.key; }
  int line() const noexcept { return info_.line; }
  const std::string& problem() const noexcept { return info_.problem; }

 private:
  ErrorInfo info_;
};

}  // namespace planner::yaml
