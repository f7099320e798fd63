// The one message format of yaml_error.hpp.
#include "planner/yaml/yaml_error.hpp"

#include <utility>

namespace planner::yaml {

std::string ErrorInfo::message() const {
  std::string text = source;
  if (line > 0) {
    text += ':' + std::to_string(line);
  }
  text += ": ";
  if (!key.empty()) {
    text += "key '" + key + "': ";
  }
  return text + problem;
}

Error::Error(ErrorInfo info) : std::runtime_error(info.message()), info_(std::move(info)) {}

}  // namespace planner::yaml
