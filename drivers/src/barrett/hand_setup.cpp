// Configuration-time Barrett sequences (devices.md §A "Wake-up and
// enumeration", "Sequences"). Blocking by design, but only through hal::Clock.
#include "drivers/barrett/hand_setup.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "drivers/barrett/frame_codec.hpp"
#include "hal/time_units.hpp"

namespace drivers::barrett {
namespace {

using hal::seconds_to_ns;

constexpr std::array<Puck, 3> kFingers{Puck::f1, Puck::f2, Puck::f3};
constexpr std::array<Puck, 1> kSpread{Puck::spread};

}  // namespace

std::string_view to_string(SetupStep step) noexcept {
  switch (step) {
    case SetupStep::wake:
      return "wake";
    case SetupStep::enumerate:
      return "enumerate";
    case SetupStep::role_check:
      return "role-check";
    case SetupStep::hi_fingers:
      return "hi-fingers";
    case SetupStep::hi_spread:
      return "hi-spread";
    case SetupStep::configure:
      return "configure";
    case SetupStep::move:
      return "move";
  }
  return "unknown";
}

HandSetup::HandSetup(hal::CanBus& bus, hal::Clock& clock, const HandSetupConfig& config,
                     SetupProgressCallback progress)
    : bus_(bus),
      clock_(clock),
      config_(config),
      progress_(std::move(progress)),
      hand_table_(monitor_property_table()) {
  node_tables_.fill(monitor_property_table());
}

void HandSetup::report(SetupStep step, std::uint8_t node, hal::Status status,
                       std::string_view detail) {
  if (progress_) {
    progress_(SetupProgress{step, node, status, detail});
  }
}

hal::Status HandSetup::send(const hal::CanFrame& frame) {
  return bus_.send(frame, clock_.now_ns() + seconds_to_ns(config_.get_timeout_s));
}

void HandSetup::sleep_s(double seconds) {
  (void)clock_.sleep_until_ns(clock_.now_ns() + seconds_to_ns(seconds));
}

const PropertyTable& HandSetup::table_for(std::uint8_t node) const noexcept {
  return node_tables_[std::min<std::size_t>(node, kMaxNode)];
}

hal::Status HandSetup::get_raw(std::uint8_t node, std::uint8_t property_id, std::int32_t& value,
                               double timeout_s) {
  // Drop what is already queued so an old answer cannot pass for this one.
  hal::CanFrame frame;
  while (bus_.receive(frame) == hal::Status::ok) {
    ++stray_frames_;
  }
  const hal::Status sent = send(encode_get(id_to_node(node), property_id));
  if (sent != hal::Status::ok) {
    return sent;
  }
  const hal::TimeNs deadline_ns = clock_.now_ns() + seconds_to_ns(timeout_s);
  while (true) {
    const hal::Status received = bus_.receive(frame);
    if (received == hal::Status::ok) {
      const auto reply = decode_property_reply(frame);
      if (reply && reply->from_node == node && reply->property_id == property_id) {
        value = reply->value;
        return hal::Status::ok;
      }
      ++stray_frames_;
      continue;
    }
    if (received != hal::Status::would_block) {
      return received;
    }
    const hal::TimeNs now_ns = clock_.now_ns();
    if (now_ns >= deadline_ns) {
      return hal::Status::timeout;
    }
    (void)clock_.sleep_until_ns(
        std::min(deadline_ns, now_ns + seconds_to_ns(config_.receive_poll_interval_s)));
  }
}

hal::Status HandSetup::get(std::uint8_t node, Property property, std::int32_t& value) {
  const auto wire_id = table_for(node).id(property);
  if (!wire_id) {
    return hal::Status::not_supported;
  }
  return get_raw(node, *wire_id, value, config_.get_timeout_s);
}

hal::Status HandSetup::set(std::uint8_t node, Property property, std::int32_t value) {
  const auto wire_id = table_for(node).id(property);
  if (!wire_id) {
    return hal::Status::not_supported;
  }
  return send(encode_set(id_to_node(node), *wire_id, value,
                         is_32_bit(property) ? ValueWidth::bits32 : ValueWidth::bits16));
}

hal::Status HandSetup::set_group(std::uint8_t group, Property property, std::int32_t value) {
  const auto wire_id = hand_table_.id(property);
  if (!wire_id) {
    return hal::Status::not_supported;
  }
  return send(encode_set(id_to_group(group), *wire_id, value,
                         is_32_bit(property) ? ValueWidth::bits32 : ValueWidth::bits16));
}

hal::Status HandSetup::wake_up(std::span<const std::uint8_t> nodes) {
  const std::uint8_t stat_id = *monitor_property_table().id(Property::stat);
  if (config_.broadcast_wake) {
    const hal::Status sent =
        send(encode_set(id_to_group(kGroupWholeBus), stat_id, kStatReady, ValueWidth::bits16));
    report(SetupStep::wake, 0, sent, "broadcast STAT=2");
    if (sent != hal::Status::ok) {
      return sent;
    }
  } else {
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      if (i > 0) {
        sleep_s(config_.wake_gap_s);
      }
      const hal::Status sent =
          send(encode_set(id_to_node(nodes[i]), stat_id, kStatReady, ValueWidth::bits16));
      report(SetupStep::wake, nodes[i], sent, "STAT=2");
      if (sent != hal::Status::ok) {
        return sent;
      }
    }
  }
  sleep_s(config_.wake_settle_s);
  hal::Status overall = hal::Status::ok;
  for (std::uint8_t node : nodes) {
    std::int32_t stat = -1;
    hal::Status status = get_raw(node, stat_id, stat, config_.stat_timeout_s);
    if (status == hal::Status::ok && stat != kStatReady) {
      status = hal::Status::io_error;
    }
    report(
        SetupStep::wake, node, status,
        status == hal::Status::ok ? "ready" : (stat >= 0 ? "answered but not READY" : "no answer"));
    if (status != hal::Status::ok && overall == hal::Status::ok) {
      overall = status;
    }
  }
  return overall;
}

hal::Status HandSetup::enumerate(std::vector<NodeInfo>& found) {
  found.clear();
  const PropertyTable monitor = monitor_property_table();
  for (std::uint8_t node = 1; node <= kMaxNode; ++node) {
    std::int32_t stat = -1;
    if (get_raw(node, *monitor.id(Property::stat), stat, config_.enumerate_timeout_s) !=
        hal::Status::ok) {
      continue;
    }
    NodeInfo info;
    info.node = node;
    info.stat = stat;
    (void)get_raw(node, *monitor.id(Property::vers), info.vers, config_.get_timeout_s);
    (void)get_raw(node, *monitor.id(Property::role), info.role, config_.get_timeout_s);
    if (info.vers >= 0) {
      node_tables_[node] = property_table_for_version(info.vers);
    }
    // CTS and IPNM exist only once the main firmware runs (STAT READY).
    if (stat == kStatReady) {
      (void)get(node, Property::cts, info.cts);
      (void)get(node, Property::ipnm, info.ipnm);
    }
    report(SetupStep::enumerate, node, hal::Status::ok, "answered");
    found.push_back(info);
  }
  report(SetupStep::enumerate, 0, found.empty() ? hal::Status::timeout : hal::Status::ok,
         found.empty() ? "no node answered" : "done");
  return found.empty() ? hal::Status::timeout : hal::Status::ok;
}

bool HandSetup::hand_complete(const std::vector<NodeInfo>& found, std::string& problem) {
  problem.clear();
  std::int32_t first_version = -1;
  for (Puck puck : kAllPucks) {
    const std::uint8_t node = node_of(puck);
    const auto it = std::find_if(found.begin(), found.end(),
                                 [node](const NodeInfo& info) { return info.node == node; });
    const std::string name = "node " + std::to_string(node);
    if (it == found.end()) {
      problem += name + " missing; ";
    } else if (!it->is_bhand()) {
      problem += name + " has ROLE " + std::to_string(it->role) + ", not BHAND (5); ";
    } else if (it->stat != kStatReady) {
      problem += name + " STAT " + std::to_string(it->stat) + ", not READY (2); ";
    } else if (first_version >= 0 && it->vers != first_version) {
      problem += name + " VERS " + std::to_string(it->vers) + " differs from F1's " +
                 std::to_string(first_version) + "; ";
    }
    if (it != found.end() && first_version < 0) {
      first_version = it->vers;
    }
  }
  return problem.empty();
}

hal::Status HandSetup::bring_up(std::vector<NodeInfo>& found, std::string& problem) {
  std::array<std::uint8_t, kPuckCount> nodes{};
  for (Puck puck : kAllPucks) {
    nodes[index_of(puck)] = node_of(puck);
  }
  const hal::Status woke = wake_up(nodes);
  const hal::Status listed = enumerate(found);
  if (!hand_complete(found, problem)) {
    report(SetupStep::role_check, 0, hal::Status::io_error, problem);
    return woke != hal::Status::ok ? woke
                                   : (listed != hal::Status::ok ? listed : hal::Status::io_error);
  }
  hand_table_ = table_for(kNodeF1);
  report(SetupStep::role_check, 0, hal::Status::ok, "hand complete");
  return hal::Status::ok;
}

hal::Status HandSetup::wait_for_modes(std::span<const Puck> pucks, bool accept_pid,
                                      double timeout_s, SetupStep step) {
  const hal::TimeNs deadline_ns = clock_.now_ns() + seconds_to_ns(timeout_s);
  while (true) {
    bool all_done = true;
    for (Puck puck : pucks) {
      std::int32_t mode = -1;
      const hal::Status status = get(node_of(puck), Property::mode, mode);
      const bool done = status == hal::Status::ok &&
                        (mode == static_cast<std::int32_t>(Mode::idle) ||
                         (accept_pid && mode == static_cast<std::int32_t>(Mode::pid)));
      all_done = all_done && done;
    }
    if (all_done) {
      report(step, 0, hal::Status::ok, "done");
      return hal::Status::ok;
    }
    if (clock_.now_ns() >= deadline_ns) {
      report(step, 0, hal::Status::timeout, "pucks still moving at the deadline");
      return hal::Status::timeout;
    }
    sleep_s(config_.mode_poll_interval_s);
  }
}

hal::Status HandSetup::initialise_hand() {
  const auto hi = static_cast<std::int32_t>(Command::hi);
  for (Puck finger : kFingers) {
    const hal::Status sent = set(node_of(finger), Property::cmd, hi);
    report(SetupStep::hi_fingers, node_of(finger), sent, "CMD=HI");
    if (sent != hal::Status::ok) {
      return sent;
    }
  }
  const hal::Status fingers =
      wait_for_modes(kFingers, false, config_.fingers_hi_timeout_s, SetupStep::hi_fingers);
  if (fingers != hal::Status::ok) {
    return fingers;
  }
  const hal::Status sent = set(kNodeSpread, Property::cmd, hi);
  report(SetupStep::hi_spread, kNodeSpread, sent, "CMD=HI");
  if (sent != hal::Status::ok) {
    return sent;
  }
  return wait_for_modes(kSpread, true, config_.spread_hi_timeout_s, SetupStep::hi_spread);
}

hal::Status HandSetup::wait_until_done(std::span<const Puck> pucks, double timeout_s) {
  const hal::TimeNs deadline_ns = clock_.now_ns() + seconds_to_ns(timeout_s);
  while (true) {
    bool all_done = true;
    for (Puck puck : pucks) {
      std::int32_t mode = -1;
      std::int32_t hold = 0;
      const bool read = get(node_of(puck), Property::mode, mode) == hal::Status::ok;
      if (read && mode == static_cast<std::int32_t>(Mode::pid)) {
        (void)get(node_of(puck), Property::hold, hold);
      }
      all_done = all_done && read &&
                 (mode == static_cast<std::int32_t>(Mode::idle) ||
                  (mode == static_cast<std::int32_t>(Mode::pid) && hold != 0));
    }
    if (all_done) {
      report(SetupStep::move, 0, hal::Status::ok, "done");
      return hal::Status::ok;
    }
    if (clock_.now_ns() >= deadline_ns) {
      report(SetupStep::move, 0, hal::Status::timeout, "still moving at the deadline");
      return hal::Status::timeout;
    }
    sleep_s(config_.mode_poll_interval_s);
  }
}

hal::Status HandSetup::open_hand() {
  const hal::Status sent =
      set_group(kGroupHand, Property::cmd, static_cast<std::int32_t>(Command::open));
  report(SetupStep::move, 0, sent, "CMD=O to the hand");
  return sent == hal::Status::ok ? wait_until_done(kFingers, config_.move_timeout_s) : sent;
}

hal::Status HandSetup::close_hand() {
  const hal::Status sent =
      set_group(kGroupHand, Property::cmd, static_cast<std::int32_t>(Command::close));
  report(SetupStep::move, 0, sent, "CMD=C to the hand");
  return sent == hal::Status::ok ? wait_until_done(kFingers, config_.move_timeout_s) : sent;
}

hal::Status HandSetup::move_to(std::span<const std::pair<Puck, std::int32_t>> targets) {
  std::array<Puck, kPuckCount> moving{};
  std::size_t count = 0;
  for (const auto& [puck, counts] : targets) {
    hal::Status status = set(node_of(puck), Property::e, counts);
    if (status == hal::Status::ok) {
      status = set(node_of(puck), Property::mode, static_cast<std::int32_t>(Mode::trapezoidal));
    }
    report(SetupStep::move, node_of(puck), status, "E, MODE=TRAPEZOIDAL");
    if (status != hal::Status::ok) {
      return status;
    }
    if (count < moving.size()) {
      moving[count++] = puck;
    }
  }
  return wait_until_done(std::span<const Puck>(moving.data(), count), config_.move_timeout_s);
}

hal::Status HandSetup::configure_hand() {
  if (!config_.write_pidx) {
    return hal::Status::ok;
  }
  for (Puck puck : kAllPucks) {
    const hal::Status status = set(node_of(puck), Property::pidx, config_.pidx[index_of(puck)]);
    report(SetupStep::configure, node_of(puck), status, "PIDX");
    if (status != hal::Status::ok) {
      return status;
    }
  }
  return hal::Status::ok;
}

}  // namespace drivers::barrett
