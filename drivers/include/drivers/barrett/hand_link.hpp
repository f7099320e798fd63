// The RT-path half of the Barrett driver: encodes setpoints, decodes feedback
// and watches reply ages. Allocation-free, never blocks (sends try once by
// default), no exceptions. Configuration (wake-up, HI) is in hand_setup.hpp.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "drivers/barrett/conversions.hpp"
#include "drivers/barrett/ids.hpp"
#include "drivers/barrett/properties.hpp"
#include "hal/can_bus.hpp"
#include "hal/clock.hpp"

namespace drivers::barrett {

struct HandLinkConfig {
  JointConversion conversion{};
  // PIDX of F1, F2, F3, spread: the 1-based slot each puck reads in a packed
  // torque frame. devices.md open question 2: libbarrett/pyHand use
  // {1, 2, 3, 4}; the BHand API writes {3, 4, 1, 2}. HandSetup can write it.
  std::array<std::uint8_t, kPuckCount> pidx{1, 2, 3, 4};
  // A requested position reply older than this is a fault.
  double reply_deadline_s = 0.010;
  // 0: try each send once (never waits); > 0: the bus may wait this long.
  double send_timeout_s = 0.0;
  // Bounds the work of one poll() so a babbling bus cannot stall the loop.
  std::size_t max_frames_per_poll = 64;
};

struct PuckFeedback {
  bool has_position = false;
  std::int32_t motor_counts = 0;
  std::optional<std::int32_t> joint_counts;  // JP, when the puck sends DLC 6
  hal::TimeNs position_time_ns = 0;
  std::optional<std::int32_t> strain;  // SG, 0..4095, ~2000 unloaded
  hal::TimeNs strain_time_ns = 0;
};

// Joint angles in SI, derived from the latest PuckFeedback.
struct HandJointState {
  std::array<FingerAngles, 3> fingers{};
  double spread_rad = 0.0;
};

// Inner-link targets for F1..F3 and the spread angle, radians.
struct HandJointTargets {
  std::array<double, 3> finger_inner_rad{};
  double spread_rad = 0.0;
};

struct HandFaults {
  std::array<bool, kPuckCount> reply_overdue{};
  bool bus_off = false;
  bool error_passive = false;
  bool any() const noexcept {
    return bus_off || error_passive || reply_overdue[0] || reply_overdue[1] || reply_overdue[2] ||
           reply_overdue[3];
  }
};

struct HandLinkCounters {
  std::uint64_t frames_received = 0;
  std::uint64_t position_replies = 0;
  std::uint64_t strain_replies = 0;
  std::uint64_t other_property_replies = 0;  // e.g. late answers to configuration GETs
  std::uint64_t unexpected_frames = 0;       // unknown ID, sender or layout
  std::uint64_t send_failures = 0;
  std::uint64_t reply_timeouts = 0;  // each time a puck's reply became overdue
};

class HandLink {
 public:
  // table: the hand pucks' property table (HandSetup::hand_table()).
  HandLink(hal::CanBus& bus, const hal::Clock& clock, const PropertyTable& table,
           const HandLinkConfig& config) noexcept;

  // GET P to the hand group; each puck answers with a packed position.
  // \note real-time safe
  hal::Status request_positions() noexcept;
  // GET SG to the hand group (strain-gauge pucks answer on the property group).
  // \note real-time safe
  hal::Status request_strain() noexcept;

  // SET P (32-bit) to one puck; the puck must be in MODE PID.
  // \note real-time safe
  hal::Status send_position_counts(Puck puck, std::int32_t motor_counts) noexcept;
  // SET P to each of the four pucks, converted from radians.
  // \note real-time safe
  hal::Status send_joint_targets(const HandJointTargets& targets) noexcept;
  // SET P once to the hand group: every puck in it (spread included) takes
  // the same motor counts, e.g. 0 to open everything.
  // \note real-time safe
  hal::Status send_group_position_counts(std::int32_t motor_counts) noexcept;
  // One packed torque frame (joint N·m for F1, F2, F3, spread; slots by PIDX).
  // The pucks must be in MODE TORQUE with TSTOP = 0, fed at >= 200 Hz.
  // \note real-time safe
  hal::Status send_joint_torques(const std::array<double, kPuckCount>& joint_nm) noexcept;

  // SET of any property to one puck (16 or 32 bits as the property is), e.g.
  // TSTOP, MT or CMD for a close in the pucks' own mode. not_supported if
  // the hand's table has no such property.
  // \note real-time safe
  hal::Status send_property(Puck puck, Property property, std::int32_t value) noexcept;

  // \note real-time safe
  hal::Status send_mode(Puck puck, Mode mode) noexcept;
  // \note real-time safe
  hal::Status send_group_mode(Mode mode) noexcept;
  // Stop: MODE IDLE to the whole hand (motor phases tied, no drive).
  // \note real-time safe
  hal::Status send_stop() noexcept { return send_group_mode(Mode::idle); }
  // Hold: MODE PID to the whole hand (holds the current P).
  // \note real-time safe
  hal::Status send_hold() noexcept { return send_group_mode(Mode::pid); }

  // Drains up to max_frames_per_poll received frames into the feedback.
  // Returns how many frames it took.
  // \note real-time safe
  std::size_t poll() noexcept;

  // Reply-age watchdog and bus state, as of now.
  // \note real-time safe
  HandFaults check_faults() noexcept;

  const PuckFeedback& feedback(Puck puck) const noexcept { return feedback_[index_of(puck)]; }
  HandJointState joint_state() const noexcept;
  const HandLinkCounters& counters() const noexcept { return counters_; }

 private:
  hal::Status send(const hal::CanFrame& frame) noexcept;
  hal::Status send_set(std::uint32_t can_id, Property property, std::int32_t value) noexcept;
  void handle(const hal::CanFrame& frame, hal::TimeNs now_ns) noexcept;

  hal::CanBus& bus_;
  const hal::Clock& clock_;
  PropertyTable table_;
  HandLinkConfig config_;
  std::array<PuckFeedback, kPuckCount> feedback_{};
  std::array<std::optional<hal::TimeNs>, kPuckCount> position_pending_since_ns_{};
  std::array<bool, kPuckCount> overdue_reported_{};
  HandLinkCounters counters_{};
};

}  // namespace drivers::barrett
