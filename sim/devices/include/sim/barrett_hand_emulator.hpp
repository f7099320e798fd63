// Frame-level emulator of the BarrettHand's four motor pucks (F1..F3 = IDs
// 11..13, spread = 14) on any hal::CanBus endpoint: Monitor firmware at
// power-up, STAT wake-up, property GET/SET with the VERS >= 132 table, HI,
// the five motion modes, packed position and torque frames, the strain gauge,
// motor dynamics and TorqueSwitch breakaway, and injectable faults.
//
// The runner calls step(now_ns) once per simulated tick on one thread: it
// advances the dynamics to now (1 ms substeps), then answers every frame
// waiting on the bus. No allocation, no blocking.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>

#include "hal/can_bus.hpp"
#include "hal/clock.hpp"
#include "sim/barrett_puck_protocol.hpp"
#include "sim/puck_joint_model.hpp"
#include "sim/stepped_device.hpp"

namespace sim {

enum class BarrettHandModel : std::uint8_t {
  bh8_280,  // motor encoders only: packed position replies have DLC 3
  bh8_282,  // finger pucks add the joint encoder (JP): DLC 6
};

struct BarrettEmulatorConfig {
  BarrettHandModel model = BarrettHandModel::bh8_282;
  std::uint16_t firmware_version = 175;
  // PIDX of F1, F2, F3, spread: the slot each takes from a packed torque
  // frame. pyHand/libbarrett order {1,2,3,4}; the BHand API writes {3,4,1,2}.
  std::array<std::uint8_t, 4> pidx = {1, 2, 3, 4};
  // devices.md leaves bit 7 of each packed position field's first byte open;
  // the emulator sets it by default so that a parser must mask it.
  bool set_position_high_bit = true;
  // Newer firmware leaves Monitor on its own this long after power-up;
  // nullopt: waits for STAT = 2 (older firmware).
  std::optional<hal::TimeNs> self_start_after_ns;
  // True motor positions from the open stop at power-up (the encoders read 0
  // there until HI finds the stop).
  std::array<double, 4> power_up_motor_counts = {20000.0, 20000.0, 20000.0, 8000.0};
  // Time HI spends at the open stop before it zeroes the encoder and ends.
  hal::TimeNs hi_settle_ns = 200'000'000;
  // TSTOP: a puck told to move whose motor stands still for TSTOP ms leaves
  // its mode (IDLE, or PID holding where it is when HOLD is set).
  bool emulate_tstop = true;
  // Frames answered per step at most, so that a flood cannot stall the runner.
  std::size_t max_frames_per_step = 512;
};

struct BarrettEmulatorCounters {
  std::uint64_t frames_received = 0;
  std::uint64_t frames_ignored = 0;    // not for a hand puck, from another puck, remote
  std::uint64_t frames_malformed = 0;  // bad DLC, unknown property, SET byte 1 not 0
  std::uint64_t replies_sent = 0;
  std::uint64_t send_failures = 0;            // the bus refused a reply (full, bus-off)
  std::uint64_t stall_stops = 0;              // moves ended by TSTOP
  std::uint64_t delayed_replies_dropped = 0;  // a slow puck's delay line was full
};

class BarrettHandEmulator final : public SteppedDevice {
 public:
  static constexpr std::size_t kMaxDelayedReplies = 64;

  BarrettHandEmulator(hal::CanBus& bus, const BarrettEmulatorConfig& config,
                      hal::TimeNs power_up_ns = 0) noexcept;

  // \note allocation-free; call from one thread
  void step(hal::TimeNs now_ns) noexcept override;

  // The physics that decides contacts; nullptr: free space. Not owned.
  void set_contact_hook(FingerContactHook* hook) noexcept { contact_hook_ = hook; }

  // Faults. puck_index 0..3 = F1, F2, F3, spread.
  // A silent puck neither answers nor obeys; its motor goes idle.
  void set_puck_silent(std::size_t puck_index, bool silent) noexcept;
  // The VERS the puck reports (the emulator keeps the VERS >= 132 table).
  void set_firmware_version(std::size_t puck_index, std::uint16_t version) noexcept;
  // A slow puck: its replies go out delay_ns after the request (0: at once).
  // Up to kMaxDelayedReplies replies wait; more are dropped (counted).
  void set_reply_delay(std::size_t puck_index, hal::TimeNs delay_ns) noexcept;
  // The emulator's CAN controller is bus-off: it neither reads nor sends.
  void set_bus_off(bool bus_off) noexcept { bus_off_ = bus_off; }

  // What a GET of the property would answer now (P: motor encoder counts).
  std::int32_t property(std::size_t puck_index, std::uint8_t property_id) const noexcept;
  const PuckJointModel& joint(std::size_t puck_index) const noexcept {
    return pucks_[puck_index].joint;
  }
  FingerLinkAngles finger_angles(std::size_t finger_index) const noexcept {
    return pucks_[finger_index].joint.finger_angles();
  }
  double spread_angle_rad() const noexcept {
    return pucks_[barrett::kSpreadIndex].joint.spread_angle_rad();
  }
  // The joint angle the puck's position loop drives toward now (the finger's
  // inner joint, or the spread), from its target in motor counts; NaN when
  // no position loop runs (MODE IDLE, DUTY, TORQUE, VELOCITY).
  double target_angle_rad(std::size_t puck_index) const noexcept {
    using namespace barrett_units;
    const Puck& puck = pucks_[puck_index];
    const auto mode = static_cast<barrett::Mode>(puck.properties[barrett::prop::MODE]);
    if (mode != barrett::Mode::pid && mode != barrett::Mode::trapezoidal) {
      return std::numeric_limits<double>::quiet_NaN();
    }
    return puck.target_counts * kRadPerMotorCount /
           (puck.is_finger ? kFingerInnerRatio : kSpreadRatio);
  }
  bool hi_in_progress(std::size_t puck_index) const noexcept { return pucks_[puck_index].homing; }
  const BarrettEmulatorCounters& counters() const noexcept { return counters_; }

 private:
  struct Puck {
    std::uint8_t node = 0;
    bool is_finger = true;
    std::array<std::int32_t, barrett::kPropertyCount> properties{};
    PuckJointModel joint{true, 0.0};
    double encoder_offset_counts = 0.0;        // true position that reads as P = 0
    double joint_encoder_offset_counts = 0.0;  // JP reading subtracted (zeroed by HI)
    double target_counts = 0.0;                // true position the PID/trapezoid aims at
    bool homing = false;
    bool at_open_stop = false;
    hal::TimeNs stop_reached_ns = 0;
    bool silent = false;
    hal::TimeNs reply_delay_ns = 0;
    hal::TimeNs stalled_since_ns = -1;  // -1: moving or not asked to
    FingerContact contact;
  };

  void power_up(Puck& puck, std::size_t index) noexcept;
  void advance_dynamics(hal::TimeNs now_ns) noexcept;
  void advance_puck(Puck& puck, std::size_t index, double dt_s, hal::TimeNs now_ns) noexcept;
  void apply_stall_timeout(Puck& puck, hal::TimeNs now_ns) noexcept;
  void handle_frame(const hal::CanFrame& frame, hal::TimeNs now_ns) noexcept;
  void handle_for_puck(Puck& puck, const hal::CanFrame& frame, hal::TimeNs now_ns) noexcept;
  void handle_set(Puck& puck, std::uint8_t property_id, std::int32_t value,
                  hal::TimeNs now_ns) noexcept;
  void handle_command(Puck& puck, std::int32_t command, hal::TimeNs now_ns) noexcept;
  void reply_property(const Puck& puck, std::uint8_t property_id) noexcept;
  void reply_position(const Puck& puck) noexcept;
  void start_move(Puck& puck, double target_encoder_counts) noexcept;
  void set_mode(Puck& puck, barrett::Mode mode) noexcept;
  bool is_member(const Puck& puck, std::uint8_t group) const noexcept;
  void send(const hal::CanFrame& frame) noexcept;
  // A reply of this puck: now, or into the delay line of a slow puck.
  void send_reply(const Puck& puck, const hal::CanFrame& frame) noexcept;
  void send_due_replies(hal::TimeNs now_ns) noexcept;

  struct DelayedReply {
    hal::TimeNs due_ns = 0;
    hal::CanFrame frame;
  };

  hal::CanBus& bus_;
  BarrettEmulatorConfig config_;
  hal::TimeNs power_up_ns_;
  hal::TimeNs last_step_ns_;
  std::array<Puck, barrett::kPuckCount> pucks_;
  FingerContactHook* contact_hook_ = nullptr;
  bool bus_off_ = false;
  hal::TimeNs now_ns_ = 0;                                  // of the step handling frames
  std::array<DelayedReply, kMaxDelayedReplies> delayed_{};  // in due order
  std::size_t delayed_count_ = 0;
  BarrettEmulatorCounters counters_;
};

}  // namespace sim
