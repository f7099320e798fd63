// The configuration-time half of the Barrett driver: blocking property
// GET/SET with timeouts, wake-up, enumeration, role check, HI and simple
// moves. May take seconds; reports progress through a callback. All waiting
// goes through hal::Clock, so a simulated clock runs it in lockstep.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "drivers/barrett/ids.hpp"
#include "drivers/barrett/properties.hpp"
#include "hal/can_bus.hpp"
#include "hal/clock.hpp"

namespace drivers::barrett {

struct HandSetupConfig {
  double wake_gap_s = 0.010;           // between per-puck STAT=2 writes (bus-off risk otherwise)
  double wake_settle_s = 1.0;          // after the last write, before polling STAT
  double stat_timeout_s = 0.050;       // per STAT poll after wake-up
  double enumerate_timeout_s = 0.001;  // per node GET STAT during enumeration
  double get_timeout_s = 0.050;        // any other GET
  double fingers_hi_timeout_s = 6.0;
  double spread_hi_timeout_s = 4.0;
  double mode_poll_interval_s = 0.050;  // MODE polling while HI or a move runs
  double move_timeout_s = 10.0;
  double receive_poll_interval_s = 0.0002;  // sleep between empty receives
  // pyHand broadcasts STAT=2 to the whole bus; libbarrett writes each puck.
  bool broadcast_wake = false;
  // Write HandLinkConfig::pidx to the pucks during configure_hand().
  bool write_pidx = false;
  std::array<std::uint8_t, kPuckCount> pidx{1, 2, 3, 4};
};

enum class SetupStep : std::uint8_t {
  wake,
  enumerate,
  role_check,
  hi_fingers,
  hi_spread,
  configure,
  move
};
std::string_view to_string(SetupStep step) noexcept;

struct SetupProgress {
  SetupStep step = SetupStep::wake;
  std::uint8_t node = 0;  // 0: the step as a whole
  hal::Status status = hal::Status::ok;
  std::string_view detail;
};
using SetupProgressCallback = std::function<void(const SetupProgress&)>;

struct NodeInfo {
  std::uint8_t node = 0;
  std::int32_t stat = -1;
  std::int32_t vers = -1;  // -1: did not answer
  std::int32_t role = -1;
  std::int32_t cts = -1;
  std::int32_t ipnm = -1;
  bool is_bhand() const noexcept { return role >= 0 && (role & kRoleMask) == kRoleBhand; }
  bool has_strain_gauge() const noexcept { return role >= 0 && (role & kRoleOptionStrainGauge); }
  bool has_tactile() const noexcept { return role >= 0 && (role & kRoleOptionTactile); }
};

class HandSetup {
 public:
  HandSetup(hal::CanBus& bus, hal::Clock& clock, const HandSetupConfig& config = {},
            SetupProgressCallback progress = {});

  // GET by wire ID: sends the request, waits for the node's property reply.
  hal::Status get_raw(std::uint8_t node, std::uint8_t property_id, std::int32_t& value,
                      double timeout_s);
  // GET/SET by name, using the node's table (Monitor table until enumerated).
  hal::Status get(std::uint8_t node, Property property, std::int32_t& value);
  hal::Status set(std::uint8_t node, Property property, std::int32_t value);
  // SET to a group, using the hand's table.
  hal::Status set_group(std::uint8_t group, Property property, std::int32_t value);

  // STAT=2 to each node (10 ms gaps) or broadcast, wait, then poll STAT until
  // every node reads READY.
  hal::Status wake_up(std::span<const std::uint8_t> nodes);
  // GET STAT to nodes 1..31; for each that answers read VERS (selects its
  // property table), ROLE, CTS and IPNM.
  hal::Status enumerate(std::vector<NodeInfo>& found);
  // All four hand pucks present, awake and with ROLE BHAND. problem names
  // what is missing.
  static bool hand_complete(const std::vector<NodeInfo>& found, std::string& problem);

  // Wake, enumerate and check the four hand pucks; selects hand_table().
  hal::Status bring_up(std::vector<NodeInfo>& found, std::string& problem);
  // HI: fingers first (MODE -> 0 within 6 s), then the spread (MODE 0 or 3
  // within 4 s).
  hal::Status initialise_hand();
  // Open/close all fingers (CMD O / C to the hand group) and wait until done.
  hal::Status open_hand();
  hal::Status close_hand();
  // Trapezoidal move of the listed pucks to motor counts (E, then MODE 5),
  // waiting until each is done (MODE IDLE, or PID with HOLD != 0).
  hal::Status move_to(std::span<const std::pair<Puck, std::int32_t>> targets);
  // Writes PIDX to the four pucks when write_pidx is set (the torque-slot
  // order HandLink packs with); otherwise leaves the pucks' own PIDX alone.
  hal::Status configure_hand();

  // The hand pucks' table (from F1's VERS; all four must agree).
  const PropertyTable& hand_table() const noexcept { return hand_table_; }
  const PropertyTable& table_for(std::uint8_t node) const noexcept;
  std::uint64_t stray_frames() const noexcept { return stray_frames_; }

 private:
  void report(SetupStep step, std::uint8_t node, hal::Status status, std::string_view detail);
  hal::Status send(const hal::CanFrame& frame);
  void sleep_s(double seconds);
  hal::Status wait_for_modes(std::span<const Puck> pucks, bool accept_pid, double timeout_s,
                             SetupStep step);
  hal::Status wait_until_done(std::span<const Puck> pucks, double timeout_s);

  hal::CanBus& bus_;
  hal::Clock& clock_;
  HandSetupConfig config_;
  SetupProgressCallback progress_;
  std::array<PropertyTable, kMaxNode + 1> node_tables_{};
  PropertyTable hand_table_;
  std::uint64_t stray_frames_ = 0;
};

}  // namespace drivers::barrett
