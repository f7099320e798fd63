// A value or JSON null, for the reports' optional figures (session_report,
// task_report). Internal to sim_session.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>

namespace sim::detail {

template <typename T>
nlohmann::json optional_json(const std::optional<T>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

}  // namespace sim::detail
