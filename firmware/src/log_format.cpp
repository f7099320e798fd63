// Text form of log records, on the logger thread (never on the RT path).
#include <cinttypes>
#include <cstdio>

#include "firmware/interaction.hpp"
#include "firmware/lifecycle.hpp"
#include "firmware/log_ring.hpp"
#include "firmware/ports/hand_actuator.hpp"
#include "hal/command_input.hpp"
#include "hal/status.hpp"

namespace firmware {

namespace {

template <typename Enum>
std::string_view name_of(double code) noexcept {
  return to_string(static_cast<Enum>(static_cast<int>(code)));
}

std::string_view health_name(double code) noexcept {
  switch (static_cast<ActuatorHealth>(static_cast<int>(code))) {
    case ActuatorHealth::ok:
      return "ok";
    case ActuatorHealth::not_answering:
      return "not_answering";
    case ActuatorHealth::bus_fault:
      return "bus_fault";
  }
  return "unknown";
}

}  // namespace

std::size_t format_log_record(const LogRecord& record, std::span<char> buffer) noexcept {
  if (buffer.empty()) {
    return 0;
  }
  const double time_s = static_cast<double>(record.time_ns) * 1e-9;
  const std::string_view event = to_string(record.event);
  const auto& a = record.args;
  int written = 0;
  auto sv = [](std::string_view text) { return static_cast<int>(text.size()); };
  switch (record.event) {
    case LogEvent::lifecycle_transition:
    case LogEvent::lifecycle_refused: {
      const auto from = name_of<LifecycleState>(a[0]);
      const auto to = name_of<LifecycleState>(a[1]);
      const auto reason = name_of<TransitionReason>(a[2]);
      written = std::snprintf(buffer.data(), buffer.size(), "%.6f %.*s %.*s -> %.*s reason=%.*s",
                              time_s, sv(event), event.data(), sv(from), from.data(), sv(to),
                              to.data(), sv(reason), reason.data());
      break;
    }
    case LogEvent::interaction_transition: {
      const auto from = name_of<InteractionState>(a[0]);
      const auto to = name_of<InteractionState>(a[1]);
      written = std::snprintf(buffer.data(), buffer.size(), "%.6f %.*s %.*s -> %.*s solution=%.0f",
                              time_s, sv(event), event.data(), sv(from), from.data(), sv(to),
                              to.data(), a[2]);
      break;
    }
    case LogEvent::command_received: {
      const auto command = name_of<hal::UserCommand>(a[0]);
      written = std::snprintf(buffer.data(), buffer.size(), "%.6f %.*s %.*s latency_s=%.6f", time_s,
                              sv(event), event.data(), sv(command), command.data(), a[1]);
      break;
    }
    case LogEvent::actuator_fault: {
      const auto health = health_name(a[0]);
      written = std::snprintf(buffer.data(), buffer.size(), "%.6f %.*s health=%.*s", time_s,
                              sv(event), event.data(), sv(health), health.data());
      break;
    }
    case LogEvent::actuator_command_failed: {
      const auto status = name_of<hal::Status>(a[0]);
      written = std::snprintf(buffer.data(), buffer.size(), "%.6f %.*s status=%.*s", time_s,
                              sv(event), event.data(), sv(status), status.data());
      break;
    }
    case LogEvent::fault_recovered: {
      const auto reason = name_of<TransitionReason>(a[0]);
      written = std::snprintf(buffer.data(), buffer.size(), "%.6f %.*s fault=%.*s", time_s,
                              sv(event), event.data(), sv(reason), reason.data());
      break;
    }
    case LogEvent::recovery_refused: {
      const auto why = name_of<RecoveryRefusal>(a[0]);
      written = std::snprintf(buffer.data(), buffer.size(), "%.6f %.*s reason=%.*s", time_s,
                              sv(event), event.data(), sv(why), why.data());
      break;
    }
    // %.9g: the pose and posture are read back by programs (the HIL's user).
    case LogEvent::selected_grasp_position:
    case LogEvent::selected_grasp_rotation:
      written = std::snprintf(buffer.data(), buffer.size(), "%.6f %.*s %.9g %.9g %.9g", time_s,
                              sv(event), event.data(), a[0], a[1], a[2]);
      break;
    case LogEvent::selected_grasp_dof:
      written = std::snprintf(buffer.data(), buffer.size(),
                              "%.6f %.*s dof=%.0f pregrasp_rad=%.9g closed_rad=%.9g", time_s,
                              sv(event), event.data(), a[0], a[1], a[2]);
      break;
    case LogEvent::log_records_dropped:
      written = std::snprintf(buffer.data(), buffer.size(), "%.6f %.*s dropped=%.0f total=%.0f",
                              time_s, sv(event), event.data(), a[0], a[1]);
      break;
    default:
      written = std::snprintf(buffer.data(), buffer.size(), "%.6f %.*s %g %g %g", time_s, sv(event),
                              event.data(), a[0], a[1], a[2]);
      break;
  }
  if (written < 0) {
    buffer[0] = '\0';
    return 0;
  }
  return std::min(static_cast<std::size_t>(written), buffer.size() - 1);
}

}  // namespace firmware
