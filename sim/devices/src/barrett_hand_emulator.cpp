// Barrett puck emulator: frame handling, modes and faults. The property
// defaults are the BHand API's (devices.md §A "Defaults").
#include "sim/barrett_hand_emulator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sim {

using namespace barrett;

namespace {

constexpr hal::TimeNs kSubstepNs = 1'000'000;  // dynamics resolution: 1 ms
constexpr double kStrainNoLoad = 2000.0;
constexpr double kStrainPerNewtonMetre = 2000.0;  // ±1 N·m spans most of 0..4095

double counts_per_s(std::int32_t counts_per_ms) noexcept {
  return counts_per_ms * 1000.0;
}

// ACCEL is Q8.8 counts/ms²; a zero would freeze the motor, so keep a floor.
double accel_counts_per_s2(std::int32_t accel_q8_8) noexcept {
  return std::max(1, accel_q8_8) / 256.0 * 1.0e6;
}

std::int32_t as_int(double counts) noexcept {
  constexpr double kLowest = std::numeric_limits<std::int32_t>::lowest();
  constexpr double kHighest = std::numeric_limits<std::int32_t>::max();
  return static_cast<std::int32_t>(std::lround(std::clamp(counts, kLowest, kHighest)));
}

}  // namespace

BarrettHandEmulator::BarrettHandEmulator(hal::CanBus& bus, const BarrettEmulatorConfig& config,
                                         hal::TimeNs power_up_ns) noexcept
    : bus_(bus), config_(config), power_up_ns_(power_up_ns), last_step_ns_(power_up_ns) {
  for (std::size_t i = 0; i < kPuckCount; ++i) {
    power_up(pucks_[i], i);
  }
}

void BarrettHandEmulator::power_up(Puck& puck, std::size_t index) noexcept {
  puck.node = static_cast<std::uint8_t>(kFirstHandNode + index);
  puck.is_finger = index != kSpreadIndex;
  puck.joint = PuckJointModel(puck.is_finger, config_.power_up_motor_counts[index]);
  puck.encoder_offset_counts = config_.power_up_motor_counts[index];
  puck.joint_encoder_offset_counts = puck.joint.joint_encoder_counts();
  puck.target_counts = puck.joint.motor_counts();
  puck.homing = false;
  auto& p = puck.properties;
  p.fill(0);
  const bool finger = puck.is_finger;
  p[prop::VERS] = config_.firmware_version;
  p[prop::ROLE] = 5 | (finger ? 0x0800 : 0);  // BHAND; fingers carry a strain gauge
  p[prop::SN] = 1000 + puck.node;
  p[prop::ID] = puck.node;
  p[prop::STAT] = static_cast<std::int32_t>(Stat::monitor);
  p[prop::MODE] = static_cast<std::int32_t>(Mode::idle);
  p[prop::TEMP] = 30;
  p[prop::THERM] = 30;
  p[prop::OTEMP] = 60;
  p[prop::VBUS] = 24;
  p[prop::IMOTOR] = 2048;
  p[prop::GRPA] = 0;
  p[prop::GRPB] = 7;
  p[prop::GRPC] = kGroupHand;
  p[prop::MT] = 3300;
  p[prop::MV] = finger ? 200 : 50;
  p[prop::MCV] = p[prop::MV];
  p[prop::MOV] = p[prop::MV];
  p[prop::DP] = finger ? 45000 : 17975;
  p[prop::CT] = finger ? 195000 : 35950;
  p[prop::OT] = 0;
  p[prop::DS] = 25600;
  p[prop::CTS] = 4096;
  p[prop::PIDX] = config_.pidx[index];
  p[prop::HOLD] = finger ? 0 : 1;
  p[prop::TSTOP] = 250;
  p[prop::KP] = 500;
  p[prop::KD] = 5000;
  p[prop::ACCEL] = 200;
  p[prop::JIDX] = static_cast<std::int32_t>(index + 1);
  p[prop::IPNM] = 20000;
}

bool BarrettHandEmulator::is_member(const Puck& puck, std::uint8_t group) const noexcept {
  return group == kGroupWholeBus || puck.properties[prop::GRPA] == group ||
         puck.properties[prop::GRPB] == group || puck.properties[prop::GRPC] == group;
}

std::int32_t BarrettHandEmulator::property(std::size_t puck_index,
                                           std::uint8_t property_id) const noexcept {
  const Puck& puck = pucks_[puck_index];
  switch (property_id) {
    case prop::P:
      return as_int(puck.joint.motor_counts() - puck.encoder_offset_counts);
    case prop::JP:
      return as_int(puck.joint.joint_encoder_counts() - puck.joint_encoder_offset_counts);
    case prop::SG:
      return as_int(std::clamp(
          kStrainNoLoad + kStrainPerNewtonMetre * puck.contact.fingertip_torque_nm, 0.0, 4095.0));
    default:
      return property_id < kPropertyCount ? puck.properties[property_id] : 0;
  }
}

void BarrettHandEmulator::set_puck_silent(std::size_t puck_index, bool silent) noexcept {
  pucks_[puck_index].silent = silent;
}

void BarrettHandEmulator::set_reply_delay(std::size_t puck_index, hal::TimeNs delay_ns) noexcept {
  pucks_[puck_index].reply_delay_ns = std::max<hal::TimeNs>(0, delay_ns);
}

void BarrettHandEmulator::set_firmware_version(std::size_t puck_index,
                                               std::uint16_t version) noexcept {
  pucks_[puck_index].properties[prop::VERS] = version;
}

void BarrettHandEmulator::step(hal::TimeNs now_ns) noexcept {
  advance_dynamics(now_ns);
  if (config_.self_start_after_ns && now_ns - power_up_ns_ >= *config_.self_start_after_ns) {
    for (Puck& puck : pucks_) {
      if (puck.properties[prop::STAT] == static_cast<std::int32_t>(Stat::monitor) && !puck.silent) {
        puck.properties[prop::STAT] = static_cast<std::int32_t>(Stat::ready);
      }
    }
  }
  if (bus_off_) {
    return;
  }
  now_ns_ = now_ns;
  send_due_replies(now_ns);
  hal::CanFrame frame;
  for (std::size_t i = 0; i < config_.max_frames_per_step; ++i) {
    if (bus_.receive(frame) != hal::Status::ok) {
      break;
    }
    ++counters_.frames_received;
    handle_frame(frame, now_ns);
  }
}

void BarrettHandEmulator::advance_dynamics(hal::TimeNs now_ns) noexcept {
  while (last_step_ns_ < now_ns) {
    const hal::TimeNs substep_ns = std::min(kSubstepNs, now_ns - last_step_ns_);
    last_step_ns_ += substep_ns;
    const double dt_s = static_cast<double>(substep_ns) * 1e-9;
    for (std::size_t i = 0; i < kPuckCount; ++i) {
      advance_puck(pucks_[i], i, dt_s, last_step_ns_);
    }
  }
}

void BarrettHandEmulator::advance_puck(Puck& puck, std::size_t index, double dt_s,
                                       hal::TimeNs now_ns) noexcept {
  puck.contact = FingerContact{};
  if (puck.is_finger && contact_hook_ != nullptr && !puck.homing) {
    puck.contact = contact_hook_->finger_contact(index, puck.joint.finger_angles());
  }
  const auto& p = puck.properties;
  // Host-written limits are taken as magnitudes: a negative MV or MT from a
  // bad frame must not invert a clamp.
  const double max_velocity = std::abs(counts_per_s(p[prop::MV]));
  const double accel = accel_counts_per_s2(p[prop::ACCEL]);
  if (puck.silent) {
    puck.joint.stop();
    return;
  }
  if (puck.homing) {
    if (!puck.at_open_stop) {
      puck.joint.drive_velocity(-max_velocity, accel, dt_s, puck.contact);
      if (puck.joint.motor_counts() <= 0.0) {
        puck.at_open_stop = true;
        puck.stop_reached_ns = now_ns;
      }
    } else if (now_ns - puck.stop_reached_ns >= config_.hi_settle_ns) {
      puck.homing = false;
      puck.encoder_offset_counts = puck.joint.motor_counts();
      puck.joint_encoder_offset_counts = puck.joint.joint_encoder_counts();
      puck.target_counts = puck.joint.motor_counts();
      set_mode(puck, p[prop::HOLD] != 0 ? Mode::pid : Mode::idle);
    }
    return;
  }
  switch (static_cast<Mode>(p[prop::MODE])) {
    case Mode::torque: {
      const double full_scale = std::max(1.0, std::abs(static_cast<double>(p[prop::MT])));
      const double torque = std::clamp(static_cast<double>(p[prop::T]), -full_scale, full_scale);
      puck.joint.drive_velocity(torque / full_scale * max_velocity, accel, dt_s, puck.contact);
      break;
    }
    case Mode::pid:
      puck.joint.drive_to(puck.target_counts, max_velocity, accel, dt_s, puck.contact);
      break;
    case Mode::velocity: {
      const double velocity = std::clamp(counts_per_s(p[prop::V]), -max_velocity, max_velocity);
      puck.joint.drive_velocity(velocity, accel, dt_s, puck.contact);
      break;
    }
    case Mode::trapezoidal:
      if (puck.joint.drive_to(puck.target_counts, max_velocity, accel, dt_s, puck.contact)) {
        set_mode(puck, p[prop::HOLD] != 0 ? Mode::pid : Mode::idle);
      }
      break;
    case Mode::idle:
    case Mode::duty:
    default:
      puck.joint.stop();
      break;
  }
  apply_stall_timeout(puck, now_ns);
}

void BarrettHandEmulator::apply_stall_timeout(Puck& puck, hal::TimeNs now_ns) noexcept {
  // TSTOP: a motor that is told to move but stands still this long counts as
  // stopped, and the puck leaves its mode (why streaming needs TSTOP = 0).
  constexpr double kStillCountsPerS = 100.0;
  constexpr double kMoveErrorCounts = 50.0;
  const auto& p = puck.properties;
  const auto mode = static_cast<Mode>(p[prop::MODE]);
  bool driving = false;
  if (mode == Mode::pid || mode == Mode::trapezoidal) {
    driving = std::abs(puck.target_counts - puck.joint.motor_counts()) > kMoveErrorCounts;
  } else if (mode == Mode::torque) {
    driving = p[prop::T] != 0;
  } else if (mode == Mode::velocity) {
    driving = p[prop::V] != 0;
  }
  const bool still = std::abs(puck.joint.velocity_counts_per_s()) < kStillCountsPerS;
  if (!config_.emulate_tstop || p[prop::TSTOP] <= 0 || !driving || !still) {
    puck.stalled_since_ns = -1;
    return;
  }
  if (puck.stalled_since_ns < 0) {
    puck.stalled_since_ns = now_ns;
  } else if (now_ns - puck.stalled_since_ns >=
             static_cast<hal::TimeNs>(p[prop::TSTOP]) * 1'000'000) {
    puck.stalled_since_ns = -1;
    ++counters_.stall_stops;
    puck.target_counts = puck.joint.motor_counts();
    set_mode(puck, p[prop::HOLD] != 0 ? Mode::pid : Mode::idle);
  }
}

void BarrettHandEmulator::handle_frame(const hal::CanFrame& frame, hal::TimeNs now_ns) noexcept {
  const bool from_host = ((frame.id & kFromMask) >> 5) == kHostNode;
  if (frame.extended || frame.remote || !from_host || frame.dlc == 0 || frame.dlc > 8) {
    ++counters_.frames_ignored;
    return;
  }
  const bool to_group = (frame.id & kGroupFlag) != 0;
  const auto to = static_cast<std::uint8_t>(frame.id & kToMask);
  bool delivered = false;
  for (Puck& puck : pucks_) {
    const bool addressed = to_group ? is_member(puck, to) : to == puck.node;
    if (addressed && !puck.silent) {
      delivered = true;
      handle_for_puck(puck, frame, now_ns);
    }
  }
  if (!delivered) {
    ++counters_.frames_ignored;
  }
}

void BarrettHandEmulator::handle_for_puck(Puck& puck, const hal::CanFrame& frame,
                                          hal::TimeNs now_ns) noexcept {
  const std::uint8_t property_id = frame.data[0] & 0x7Fu;
  const bool is_set = (frame.data[0] & kSetFlag) != 0;
  const bool monitor = puck.properties[prop::STAT] == static_cast<std::int32_t>(Stat::monitor);
  if (monitor && property_id > kLastMonitorProperty) {
    ++counters_.frames_ignored;  // Monitor firmware knows only IDs 0..10
    return;
  }
  if (!is_known_property(property_id)) {
    ++counters_.frames_malformed;
    return;
  }
  if (!is_set) {
    if (property_id == prop::P) {
      reply_position(puck);
    } else {
      reply_property(puck, property_id);
    }
    return;
  }
  if (frame.dlc == 8 && frame.data[0] == kPackedTorqueMarker) {
    const auto slot = static_cast<std::uint8_t>(puck.properties[prop::PIDX]);
    if (slot >= 1 && slot <= 4) {
      const std::int32_t torque = decode_packed_torque_slot(frame, slot);
      puck.properties[prop::T] = std::clamp(torque, -kPackedTorqueLimit, kPackedTorqueLimit);
    }
    return;
  }
  if ((frame.dlc != 4 && frame.dlc != 6) || frame.data[1] != 0) {
    ++counters_.frames_malformed;
    return;
  }
  std::uint32_t bits = frame.data[2] | (static_cast<std::uint32_t>(frame.data[3]) << 8);
  std::int32_t value = static_cast<std::int16_t>(bits);
  if (frame.dlc == 6) {
    bits |= (static_cast<std::uint32_t>(frame.data[4]) << 16) |
            (static_cast<std::uint32_t>(frame.data[5]) << 24);
    value = static_cast<std::int32_t>(bits);
  }
  handle_set(puck, property_id, value, now_ns);
}

void BarrettHandEmulator::handle_set(Puck& puck, std::uint8_t property_id, std::int32_t value,
                                     hal::TimeNs now_ns) noexcept {
  auto& p = puck.properties;
  switch (property_id) {
    case prop::STAT:
      if (value == static_cast<std::int32_t>(Stat::ready)) {
        p[prop::STAT] = value;
      }
      return;
    case prop::VERS:
    case prop::ID:
    case prop::SN:
    case prop::SG:
    case prop::JP:
      return;  // read-only
    case prop::MODE:
      puck.homing = false;
      set_mode(puck, static_cast<Mode>(value));
      return;
    case prop::CMD:
      handle_command(puck, value, now_ns);
      return;
    case prop::P:
      if (p[prop::MODE] == static_cast<std::int32_t>(Mode::pid)) {
        puck.target_counts = value + puck.encoder_offset_counts;
      } else {
        // Outside PID, writing P redefines where the encoder is (zeroing).
        puck.encoder_offset_counts = puck.joint.motor_counts() - value;
      }
      return;
    case prop::E:
      p[prop::E] = value;
      if (p[prop::MODE] == static_cast<std::int32_t>(Mode::trapezoidal)) {
        puck.target_counts = value + puck.encoder_offset_counts;
      }
      return;
    case prop::M:
      start_move(puck, value);
      return;
    case prop::T:
      p[prop::T] = std::clamp(value, -kPackedTorqueLimit, kPackedTorqueLimit);
      return;
    default:
      p[property_id] = value;
      return;
  }
}

void BarrettHandEmulator::handle_command(Puck& puck, std::int32_t command, hal::TimeNs) noexcept {
  auto& p = puck.properties;
  const std::int32_t position =
      property(static_cast<std::size_t>(puck.node - kFirstHandNode), prop::P);
  switch (command) {
    case cmd::HI:
      puck.homing = true;
      puck.at_open_stop = false;
      p[prop::MODE] = static_cast<std::int32_t>(Mode::velocity);  // reads non-zero until done
      return;
    case cmd::M:
      start_move(puck, p[prop::DP]);
      return;
    case cmd::C:
    case cmd::TC:
      start_move(puck, p[prop::CT]);
      return;
    case cmd::O:
    case cmd::TO:
      start_move(puck, p[prop::OT]);
      return;
    case cmd::IC:
      start_move(puck, static_cast<double>(position) + p[prop::DS]);
      return;
    case cmd::IO:
      start_move(puck, static_cast<double>(position) - p[prop::DS]);
      return;
    case cmd::T:
      puck.homing = false;
      puck.target_counts = puck.joint.motor_counts();
      set_mode(puck, p[prop::HOLD] != 0 ? Mode::pid : Mode::idle);
      return;
    case cmd::RESET:
      puck.homing = false;
      p[prop::STAT] = static_cast<std::int32_t>(Stat::monitor);
      set_mode(puck, Mode::idle);
      return;
    default:
      return;  // LOAD, SAVE, DEF...: nothing to emulate
  }
}

void BarrettHandEmulator::start_move(Puck& puck, double target_encoder_counts) noexcept {
  puck.homing = false;
  puck.properties[prop::E] = as_int(target_encoder_counts);
  puck.target_counts = target_encoder_counts + puck.encoder_offset_counts;
  puck.properties[prop::MODE] = static_cast<std::int32_t>(Mode::trapezoidal);
}

void BarrettHandEmulator::set_mode(Puck& puck, Mode mode) noexcept {
  switch (mode) {
    case Mode::pid:
      // Entering PID holds where the motor is until P is written.
      if (puck.properties[prop::MODE] != static_cast<std::int32_t>(Mode::trapezoidal)) {
        puck.target_counts = puck.joint.motor_counts();
      }
      break;
    case Mode::trapezoidal:
      puck.target_counts = puck.properties[prop::E] + puck.encoder_offset_counts;
      break;
    case Mode::idle:
    case Mode::duty:
    case Mode::torque:
    case Mode::velocity:
      break;
    default:
      return;  // not a mode: ignored
  }
  puck.properties[prop::MODE] = static_cast<std::int32_t>(mode);
}

void BarrettHandEmulator::reply_property(const Puck& puck, std::uint8_t property_id) noexcept {
  const auto index = static_cast<std::size_t>(puck.node - kFirstHandNode);
  send_reply(puck, encode_property_frame(puck_to_group_id(puck.node, kGroupPropertyReply),
                                         property_id, property(index, property_id)));
}

void BarrettHandEmulator::reply_position(const Puck& puck) noexcept {
  const auto index = static_cast<std::size_t>(puck.node - kFirstHandNode);
  hal::CanFrame frame;
  frame.id = puck_to_group_id(puck.node, kGroupPositionReply);
  encode_packed_position_field(property(index, prop::P), config_.set_position_high_bit,
                               &frame.data[0]);
  frame.dlc = 3;
  if (config_.model == BarrettHandModel::bh8_282 && puck.is_finger) {
    encode_packed_position_field(property(index, prop::JP), config_.set_position_high_bit,
                                 &frame.data[3]);
    frame.dlc = 6;
  }
  send_reply(puck, frame);
}

void BarrettHandEmulator::send_reply(const Puck& puck, const hal::CanFrame& frame) noexcept {
  if (puck.reply_delay_ns == 0) {
    send(frame);
    return;
  }
  // One delay for all slow pucks keeps the line in due order; a later call
  // with a shorter delay only sends some replies a little late.
  if (delayed_count_ == delayed_.size()) {
    ++counters_.delayed_replies_dropped;
    return;
  }
  delayed_[delayed_count_++] = {now_ns_ + puck.reply_delay_ns, frame};
}

void BarrettHandEmulator::send_due_replies(hal::TimeNs now_ns) noexcept {
  std::size_t sent = 0;
  while (sent < delayed_count_ && delayed_[sent].due_ns <= now_ns) {
    send(delayed_[sent].frame);
    ++sent;
  }
  std::copy(delayed_.begin() + static_cast<std::ptrdiff_t>(sent),
            delayed_.begin() + static_cast<std::ptrdiff_t>(delayed_count_), delayed_.begin());
  delayed_count_ -= sent;
}

void BarrettHandEmulator::send(const hal::CanFrame& frame) noexcept {
  if (bus_.send(frame, 0) == hal::Status::ok) {
    ++counters_.replies_sent;
  } else {
    ++counters_.send_failures;
  }
}

}  // namespace sim
