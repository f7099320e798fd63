// RT half of the Barrett driver. Every path here is bounded and allocation-free.
#include "drivers/barrett/hand_link.hpp"

#include <cmath>

#include "drivers/barrett/frame_codec.hpp"
#include "hal/time_units.hpp"

namespace drivers::barrett {
namespace {

using hal::seconds_to_ns;

hal::Status worse(hal::Status current, hal::Status next) noexcept {
  return current == hal::Status::ok ? next : current;
}

}  // namespace

HandLink::HandLink(hal::CanBus& bus, const hal::Clock& clock, const PropertyTable& table,
                   const HandLinkConfig& config) noexcept
    : bus_(bus), clock_(clock), table_(table), config_(config) {}

hal::Status HandLink::send(const hal::CanFrame& frame) noexcept {
  const hal::TimeNs deadline_ns = clock_.now_ns() + seconds_to_ns(config_.send_timeout_s);
  const hal::Status status = bus_.send(frame, deadline_ns);
  if (status != hal::Status::ok) {
    ++counters_.send_failures;
  }
  return status;
}

hal::Status HandLink::send_set(std::uint32_t can_id, Property property,
                               std::int32_t value) noexcept {
  const auto wire_id = table_.id(property);
  if (!wire_id) {
    return hal::Status::not_supported;
  }
  return send(encode_set(can_id, *wire_id, value,
                         is_32_bit(property) ? ValueWidth::bits32 : ValueWidth::bits16));
}

hal::Status HandLink::request_positions() noexcept {
  const auto wire_id = table_.id(Property::p);
  if (!wire_id) {
    return hal::Status::not_supported;
  }
  const hal::Status status = send(encode_get(id_to_group(kGroupHand), *wire_id));
  if (status == hal::Status::ok) {
    const hal::TimeNs now_ns = clock_.now_ns();
    for (auto& pending : position_pending_since_ns_) {
      // Keep the oldest outstanding request: the age is what the watchdog judges.
      if (!pending) {
        pending = now_ns;
      }
    }
  }
  return status;
}

hal::Status HandLink::request_strain() noexcept {
  const auto wire_id = table_.id(Property::sg);
  if (!wire_id) {
    return hal::Status::not_supported;
  }
  return send(encode_get(id_to_group(kGroupHand), *wire_id));
}

hal::Status HandLink::send_position_counts(Puck puck, std::int32_t motor_counts) noexcept {
  return send_set(id_to_node(node_of(puck)), Property::p, motor_counts);
}

hal::Status HandLink::send_joint_targets(const HandJointTargets& targets) noexcept {
  hal::Status status = hal::Status::ok;
  for (std::size_t finger = 0; finger < 3; ++finger) {
    status = worse(
        status, send_position_counts(static_cast<Puck>(finger),
                                     finger_counts_from_inner_rad(targets.finger_inner_rad[finger],
                                                                  config_.conversion)));
  }
  return worse(
      status, send_position_counts(Puck::spread,
                                   spread_counts_from_rad(targets.spread_rad, config_.conversion)));
}

hal::Status HandLink::send_group_position_counts(std::int32_t motor_counts) noexcept {
  return send_set(id_to_group(kGroupHand), Property::p, motor_counts);
}

hal::Status HandLink::send_joint_torques(const std::array<double, kPuckCount>& joint_nm) noexcept {
  std::array<std::int32_t, 4> slots{};
  for (std::size_t puck = 0; puck < kPuckCount; ++puck) {
    const std::uint8_t pidx = config_.pidx[puck];
    if (pidx < 1 || pidx > 4) {
      return hal::Status::invalid_argument;
    }
    const double ratio = puck == index_of(Puck::spread) ? config_.conversion.spread_ratio
                                                        : config_.conversion.finger_inner_ratio;
    slots[pidx - 1U] = puck_torque_from_joint_nm(joint_nm[puck], ratio, config_.conversion);
  }
  return send(encode_packed_torque(id_to_group(kGroupHand), slots));
}

hal::Status HandLink::send_property(Puck puck, Property property, std::int32_t value) noexcept {
  return send_set(id_to_node(node_of(puck)), property, value);
}

hal::Status HandLink::send_mode(Puck puck, Mode mode) noexcept {
  return send_set(id_to_node(node_of(puck)), Property::mode, static_cast<std::int32_t>(mode));
}

hal::Status HandLink::send_group_mode(Mode mode) noexcept {
  return send_set(id_to_group(kGroupHand), Property::mode, static_cast<std::int32_t>(mode));
}

std::size_t HandLink::poll() noexcept {
  std::size_t taken = 0;
  hal::CanFrame frame;
  while (taken < config_.max_frames_per_poll && bus_.receive(frame) == hal::Status::ok) {
    ++taken;
    handle(frame, clock_.now_ns());
  }
  return taken;
}

void HandLink::handle(const hal::CanFrame& frame, hal::TimeNs now_ns) noexcept {
  ++counters_.frames_received;
  const DecodedFrame decoded = decode_puck_frame(frame);
  const std::uint8_t from_node = decoded.kind == FrameKind::packed_position
                                     ? decoded.position.from_node
                                     : decoded.property.from_node;
  const auto puck = puck_of_node(from_node);
  if (decoded.kind == FrameKind::unexpected || !puck) {
    ++counters_.unexpected_frames;
    return;
  }
  PuckFeedback& feedback = feedback_[index_of(*puck)];
  if (decoded.kind == FrameKind::packed_position) {
    ++counters_.position_replies;
    feedback.has_position = true;
    feedback.motor_counts = decoded.position.motor_counts;
    feedback.joint_counts = decoded.position.joint_counts;
    feedback.position_time_ns = now_ns;
    position_pending_since_ns_[index_of(*puck)].reset();
    overdue_reported_[index_of(*puck)] = false;
    return;
  }
  if (table_.property_of(decoded.property.property_id) == Property::sg) {
    ++counters_.strain_replies;
    feedback.strain = decoded.property.value;
    feedback.strain_time_ns = now_ns;
    return;
  }
  ++counters_.other_property_replies;
}

HandFaults HandLink::check_faults() noexcept {
  HandFaults faults;
  const hal::TimeNs now_ns = clock_.now_ns();
  const hal::TimeNs deadline_ns = seconds_to_ns(config_.reply_deadline_s);
  for (std::size_t puck = 0; puck < kPuckCount; ++puck) {
    const auto& pending = position_pending_since_ns_[puck];
    faults.reply_overdue[puck] = pending.has_value() && now_ns - *pending > deadline_ns;
    if (faults.reply_overdue[puck] && !overdue_reported_[puck]) {
      overdue_reported_[puck] = true;
      ++counters_.reply_timeouts;
    }
  }
  const hal::CanBusState state = bus_.state();
  faults.bus_off = state == hal::CanBusState::bus_off;
  faults.error_passive = state == hal::CanBusState::error_passive;
  return faults;
}

HandJointState HandLink::joint_state() const noexcept {
  HandJointState state;
  for (std::size_t finger = 0; finger < 3; ++finger) {
    state.fingers[finger] = finger_angles(feedback_[finger].motor_counts,
                                          feedback_[finger].joint_counts, config_.conversion);
  }
  state.spread_rad =
      spread_rad_from_counts(feedback_[index_of(Puck::spread)].motor_counts, config_.conversion);
  return state;
}

}  // namespace drivers::barrett
