// Puck property names and the firmware-version-dependent table that maps them
// to wire IDs. Read VERS first (its ID is the same everywhere), then pick the
// table with property_table_for_version().
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace drivers::barrett {

enum class Property : std::uint8_t {
  vers,
  role,
  id,
  error,
  stat,
  mode,
  temp,
  otemp,
  therm,
  vbus,
  imotor,
  sg,
  grpa,
  grpb,
  grpc,
  cmd,
  save,
  load,
  def,
  t,
  mt,
  v,
  mv,
  mcv,
  mov,
  p,
  dp,
  e,
  ot,
  ct,
  m,
  ds,
  cts,
  pidx,
  hsg,
  lsg,
  ivel,
  ioff,
  hold,
  tstop,
  kp,
  kd,
  ki,
  accel,
  jidx,
  ipnm,
  poles,
  jp,
  tie,
  tact,
  ihit,
  count_  // number of properties, not a property
};
inline constexpr std::size_t kPropertyCount = static_cast<std::size_t>(Property::count_);

std::string_view property_name(Property property) noexcept;

// True for the properties that carry a 32-bit value (SET with DLC 6).
bool is_32_bit(Property property) noexcept;

// Values of STAT.
inline constexpr std::int32_t kStatReset = 0;  // Monitor firmware
inline constexpr std::int32_t kStatReady = 2;

// Values of MODE.
enum class Mode : std::uint8_t {
  idle = 0,
  duty = 1,
  torque = 2,
  pid = 3,
  velocity = 4,
  trapezoidal = 5
};

// Values written to CMD.
enum class Command : std::uint8_t {
  reset = 2,
  hi = 13,
  step_close = 14,
  step_open = 15,
  torque_close = 16,
  torque_open = 17,
  close = 18,
  move = 19,
  open = 20,
  stop = 21
};

// ROLE: the low 5 bits name the product; option bits flag extra sensors.
inline constexpr std::int32_t kRoleMask = 0x1F;
inline constexpr std::int32_t kRoleBhand = 5;
inline constexpr std::int32_t kRoleOptionStrainGauge = 0x0800;
inline constexpr std::int32_t kRoleOptionTactile = 0x1000;

class PropertyTable {
 public:
  constexpr PropertyTable() noexcept { ids_.fill(kAbsent); }

  // Wire ID of a property, or nullopt when this firmware has no such property
  // (or devices.md does not know its ID for this firmware).
  std::optional<std::uint8_t> id(Property property) const noexcept;
  // The property a wire ID stands for, if any.
  std::optional<Property> property_of(std::uint8_t wire_id) const noexcept;

  std::int32_t firmware_version() const noexcept { return firmware_version_; }

 private:
  friend PropertyTable property_table_for_version(std::int32_t firmware_version) noexcept;
  static constexpr std::uint8_t kAbsent = 0xFF;
  std::array<std::uint8_t, kPropertyCount> ids_{};
  std::int32_t firmware_version_ = 0;
};

// VERS >= 132: the table libbarrett, pyHand and RCPRG agree on (TACT from 142,
// IHIT from 175). 61..131: the same except HOLD = 94. Below 61 devices.md only
// knows P = 26 and the Monitor-firmware properties (VERS, ROLE, ID, ERROR,
// STAT), so everything else is absent and calls on it return not_supported.
PropertyTable property_table_for_version(std::int32_t firmware_version) noexcept;

// IDs that answer in every firmware, including Monitor (STAT = 0): used before
// VERS is known.
PropertyTable monitor_property_table() noexcept;

}  // namespace drivers::barrett
