// The Barrett hand rig: the puck emulator with its finger-contact physics on
// the virtual CAN bus; the controller assembly brings the host end up with
// the real Barrett driver (HandSetup, HandLink, BarrettHandActuator). A third
// endpoint is the bus analyser (BarrettMotionAudit) and the source of
// frames from foreign IDs.
#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/barrett_audit_limits.hpp"
#include "sim/barrett_hand_emulator.hpp"
#include "sim/barrett_motion_audit.hpp"
#include "sim/bus_load_meter.hpp"
#include "sim/hand_object_physics.hpp"
#include "sim/simulated_hand_rig.hpp"
#include "sim/virtual_can_bus.hpp"

namespace sim {

namespace {

constexpr double kCanBitRate = 1'000'000.0;
constexpr std::size_t kHostEndpoint = 0;
constexpr std::size_t kEmulatorEndpoint = 1;
constexpr std::size_t kAnalyserEndpoint = 2;
// IDs no hand puck sends from, with what the host must do: ignore them.
struct ForeignFrame {
  std::uint32_t id;
  std::uint8_t dlc;
  bool extended;
  bool remote;
};
constexpr std::array<ForeignFrame, 6> kForeignFrames{{
    {0x426, 4, false, false},     // property reply from node 1 (a WAM puck)
    {0x543, 6, false, false},     // position reply from node 10 (the safety puck)
    {0x563, 0, false, true},      // a remote frame on F1's position-reply ID
    {0x1234567, 8, true, false},  // an extended frame
    {0x7FF, 8, false, false},     // node 31 to group 31
    {0x5E6, 2, false, false},     // property reply from node 15, short
}};

// The host's end of the bus, able to block: a send of the position request
// (GET P to the hand group, once per RT cycle) spins for stall_ns while
// stalls are left, on the calling thread and the real monotonic clock.
class StallingCanBus final : public hal::CanBus {
 public:
  explicit StallingCanBus(hal::CanBus& bus) noexcept : bus_(bus) {}

  void stall(std::uint32_t sends, hal::TimeNs stall_ns) noexcept {
    stall_ns_.store(stall_ns, std::memory_order_relaxed);
    stalls_left_.store(sends, std::memory_order_release);
  }

  hal::Status send(const hal::CanFrame& frame, hal::TimeNs deadline_ns) noexcept override {
    const bool position_request = frame.dlc == 1 && frame.data[0] == barrett::prop::P &&
                                  frame.id == (barrett::kGroupFlag | barrett::kGroupHand);
    if (position_request && stalls_left_.load(std::memory_order_acquire) > 0) {
      stalls_left_.fetch_sub(1, std::memory_order_acq_rel);
      const auto until = std::chrono::steady_clock::now() +
                         std::chrono::nanoseconds(stall_ns_.load(std::memory_order_relaxed));
      while (std::chrono::steady_clock::now() < until) {
      }
    }
    return bus_.send(frame, deadline_ns);
  }
  hal::Status receive(hal::CanFrame& frame) noexcept override { return bus_.receive(frame); }
  hal::Status set_filters(std::span<const hal::CanFilter> filters) noexcept override {
    return bus_.set_filters(filters);
  }
  hal::CanBusState state() const noexcept override { return bus_.state(); }
  hal::CanCounters counters() const noexcept override { return bus_.counters(); }

 private:
  hal::CanBus& bus_;
  std::atomic<std::uint32_t> stalls_left_{0};
  std::atomic<hal::TimeNs> stall_ns_{0};
};

class BarrettHandRig final : public SimulatedHandRig, private SteppedDevice {
 public:
  BarrettHandRig(const planner::models::HandModel& hand, const planner::models::ObjectModel& object,
                 const firmware::ControllerConfig& config)
      : bus_(3),
        stalling_(bus_.endpoint(kHostEndpoint)),
        host_bus_(stalling_),
        emulator_(bus_.endpoint(kEmulatorEndpoint), BarrettEmulatorConfig{}),
        physics_(hand, object),
        audit_(barrett_audit_limits(config)) {
    emulator_.set_contact_hook(&physics_);
  }

  // The emulator, then the analyser reads what went over the bus: frames
  // carry the time of the device step that saw them (at most one 1 ms tick
  // after they were sent, so reaction times are rounded up).
  SteppedDevice& device() noexcept override { return *this; }
  bool has_can() const noexcept override { return true; }
  hal::CanBus* can_bus() noexcept override { return &host_bus_; }

  void set_hand_pose(const planner::Pose& X_ObjectHand) noexcept override {
    physics_.set_hand_pose(X_ObjectHand);
    physics_.set_spread_rad(emulator_.spread_angle_rad());
  }

  HandPosture posture() const noexcept override {
    const BarrettPosture barrett = barrett_posture(emulator_);
    HandPosture posture;
    posture.dof_count = barrett.dofs_rad.size();
    std::copy(barrett.dofs_rad.begin(), barrett.dofs_rad.end(), posture.dofs_rad.begin());
    std::copy(barrett.breakaway_at_rad.begin(), barrett.breakaway_at_rad.end(),
              posture.breakaway_at_rad.begin());
    return posture;
  }

  HandPosture setpoints() const noexcept override {
    HandPosture setpoints;
    setpoints.dof_count = 4;  // spread, f1, f2, f3
    setpoints.dofs_rad[0] = emulator_.target_angle_rad(barrett::kSpreadIndex);
    for (std::size_t finger = 0; finger < 3; ++finger) {
      setpoints.dofs_rad[finger + 1] = emulator_.target_angle_rad(finger);
    }
    return setpoints;
  }
  std::uint64_t can_bits() const noexcept override { return host_bus_.bits(); }

  bool silence_puck(std::size_t puck) noexcept override {
    emulator_.set_puck_silent(puck, true);
    silent_puck_ = puck;
    return true;
  }
  bool inject_bus_off() noexcept override {
    bus_.endpoint(0).inject_state(hal::CanBusState::bus_off);
    return true;
  }
  bool unsilence_puck() noexcept override {
    if (silent_puck_ >= barrett::kPuckCount) {
      return false;
    }
    emulator_.set_puck_silent(silent_puck_, false);
    silent_puck_ = barrett::kPuckCount;
    return true;
  }
  bool end_bus_off() noexcept override {
    bus_.endpoint(0).inject_state(hal::CanBusState::error_active);
    return true;
  }
  bool set_puck_reply_delay(std::size_t puck, hal::TimeNs delay_ns) noexcept override {
    emulator_.set_reply_delay(puck, delay_ns);
    return true;
  }
  bool inject_bus_state(hal::CanBusState state) noexcept override {
    bus_.endpoint(kHostEndpoint).inject_state(state);
    return true;
  }
  bool send_foreign_frame(std::uint64_t index) noexcept override {
    const ForeignFrame& foreign = kForeignFrames[index % kForeignFrames.size()];
    hal::CanFrame frame;
    frame.id = foreign.id;
    frame.dlc = foreign.dlc;
    frame.extended = foreign.extended;
    frame.remote = foreign.remote;
    for (std::size_t i = 0; i < frame.dlc && !frame.remote; ++i) {
      frame.data[i] = static_cast<std::uint8_t>(0x5A ^ (index * 31 + i));
    }
    return bus_.endpoint(kAnalyserEndpoint).send(frame, 0) == hal::Status::ok;
  }
  bool stall_host_sends(std::uint32_t cycles, hal::TimeNs stall_ns) noexcept override {
    stalling_.stall(cycles, stall_ns);
    return true;
  }
  void mark_fault(hal::TimeNs at_ns) noexcept override { audit_.mark(at_ns); }
  void mark_arm_time() noexcept override { bits_at_arm_ = host_bus_.bits(); }

  void finish(SessionResult& result, double run_s) const override {
    result.has_can = true;  // the frame counts come from the controller's report
    result.can_bus_load =
        run_s > 0.0 ? static_cast<double>(host_bus_.bits() - bits_at_arm_) / (kCanBitRate * run_s)
                    : 0.0;
    result.bus_audit = audit_.figures();
    result.motors_stopped = true;
    for (std::size_t puck = 0; puck < barrett::kPuckCount; ++puck) {
      if (puck != silent_puck_ && emulator_.property(puck, barrett::prop::MODE) !=
                                      static_cast<std::int32_t>(barrett::Mode::idle)) {
        result.motors_stopped = false;
      }
    }
  }

 private:
  void step(hal::TimeNs now_ns) noexcept override {
    emulator_.step(now_ns);
    hal::CanFrame frame;
    while (bus_.endpoint(kAnalyserEndpoint).receive(frame) == hal::Status::ok) {
      (void)audit_.record(frame, now_ns);
    }
  }

  VirtualCanBus bus_;
  StallingCanBus stalling_;
  BusLoadMeter host_bus_;
  BarrettHandEmulator emulator_;
  HandObjectPhysics physics_;
  BarrettMotionAudit audit_;
  std::uint64_t bits_at_arm_ = 0;
  std::size_t silent_puck_ = barrett::kPuckCount;  // none
};

}  // namespace

std::unique_ptr<SimulatedHandRig> make_barrett_hand_rig(const planner::models::HandModel& hand,
                                                        const planner::models::ObjectModel& object,
                                                        const firmware::ControllerConfig& config) {
  return std::make_unique<BarrettHandRig>(hand, object, config);
}

}  // namespace sim
