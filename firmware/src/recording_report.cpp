// The session reports' common data; see firmware/recording_report.hpp.
#include "firmware/recording_report.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <vector>

#include "planner/closing/grasp_contacts.hpp"
#include "planner/models/collision_world.hpp"
#include "planner/models/ode_thread.hpp"
#include "planner/report/report_data.hpp"

namespace firmware {

namespace report = planner::report;

namespace {

using nlohmann::json;
using planner::Pose;
using planner::Vector3;

using report::LinkPoser;
using report::rounded;

// NaN is a gap in a plot.
json number_or_gap(double value, double step = 1e-4) {
  return std::isfinite(value) ? json(rounded(value, step)) : json(nullptr);
}

bool append_hand(LinkPoser& poser, const CompactHand& hand, json& out) {
  const HandPosture posture = hand.posture();
  return poser.append(hand.pose(), posture.dofs(), posture.breakaway(), out);
}

// The hand-object contacts of the executed grasp, as the planner's quality
// model sees them (its default contact model: friction from the materials).
json grasp_json(const planner::models::HandModel& hand, const planner::models::ObjectModel& object,
                const CompactHand& executed) {
  LinkPoser poser(hand);
  json contacts = json::array();
  const HandPosture posture = executed.posture();
  if (!poser.pose(executed.pose(), posture.dofs(), posture.breakaway())) {
    return {{"contacts", contacts}};
  }
  // Its own ODE set-up (they nest): handctl's control thread has none.
  const planner::models::OdeThreadScope ode;
  planner::models::CollisionWorld world(hand, object);
  std::array<planner::models::CollisionContact, 64> raw{};
  const std::size_t raw_count = world.contacts(poser.link_poses(), planner::models::kAllLinks, raw);
  const planner::closing::GraspContactModel model(hand, planner::closing::ContactModelConfig{});
  std::array<planner::quality::Contact, 64> quality{};
  std::array<planner::closing::ContactRecord, 64> records{};
  const std::size_t count =
      model.convert(std::span(raw.data(), raw_count), poser.link_poses(), quality, records);
  for (std::size_t i = 0; i < count; ++i) {
    const auto& r = records[i];
    const bool on_link = r.link >= 0 && static_cast<std::size_t>(r.link) < hand.link_count();
    contacts.push_back(
        report::contact_json(r.position_m, r.normal, r.friction,
                             on_link ? hand.links()[static_cast<std::size_t>(r.link)].name : ""));
  }
  return {{"contacts", std::move(contacts)}};
}

json histogram_json(const DurationHistogram& histogram) {
  json bins = json::array();
  json counts = json::array();
  const double width_us = static_cast<double>(histogram.bin_width_ns()) * 1e-3;
  for (std::size_t i = 0; i < DurationHistogram::kBinCount; ++i) {
    if (const std::uint64_t n = histogram.bin_count(i); n > 0) {
      bins.push_back(rounded(static_cast<double>(i) * width_us, 1e-3));
      counts.push_back(n);
    }
  }
  const DurationSummary summary = histogram.summary();
  return {{"bins_us", std::move(bins)},
          {"counts", std::move(counts)},
          {"bin_width_us", width_us},
          {"overflow", histogram.overflow_count()},
          {"count", summary.count},
          {"p99_us", static_cast<double>(summary.p99_ns) * 1e-3},
          {"p999_us", static_cast<double>(summary.p999_ns) * 1e-3},
          {"max_us", static_cast<double>(summary.max_ns) * 1e-3}};
}

}  // namespace

json recording_report_json(const SessionRecording& recording,
                           const planner::models::HandModel& hand,
                           const planner::models::ObjectModel& object, bool has_can) {
  // Every sample is a frame: the recording already samples long sessions
  // sparsely enough for kMaxReportFrames.
  const std::span<const RecordedSample> samples = recording.samples();
  if (samples.empty()) {
    throw std::runtime_error("the session recorded no frame");
  }
  LinkPoser poser(hand);
  json t = json::array(), wrist = json::array(), links = json::array(), state = json::array(),
       ghosts = json::array(), distance = json::array(), solution_counts = json::array(),
       best_epsilon = json::array(), closings_per_s = json::array(), can_load = json::array();
  const std::size_t dof_count = hand.dof_count();
  std::vector<json> measured(dof_count, json::array()), setpoints(dof_count, json::array());
  std::size_t window_start = 0;  // the first sample at most 1 s before this one
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const RecordedSample& s = samples[i];
    if (!append_hand(poser, s.hand, links)) {
      throw std::runtime_error("a recorded posture does not fit the hand model");
    }
    t.push_back(rounded(s.t_s, 1e-3));
    for (const float v : s.hand.position_m) {
      wrist.push_back(rounded(v));
    }
    state.push_back(static_cast<int>(s.state));
    json shown = json::array();
    for (const std::int32_t g : s.ghosts) {
      if (g >= 0) {
        shown.push_back(g);
      }
    }
    ghosts.push_back(std::move(shown));
    distance.push_back(number_or_gap(s.distance_to_grasp_m));
    solution_counts.push_back(s.solution_count);
    best_epsilon.push_back(number_or_gap(s.best_epsilon));
    for (std::size_t dof = 0; dof < dof_count; ++dof) {
      const bool known = dof < s.hand.dof_count;
      measured[dof].push_back(number_or_gap(known ? s.hand.dofs_rad[dof] : NAN));
      setpoints[dof].push_back(number_or_gap(known ? s.setpoints_rad[dof] : NAN));
    }
    // Closings come in slices (lockstep: every 0.2 s), so their rate is
    // taken over the last whole second (at least one sampling period): from
    // the newest sample at least that long ago, within half a period (the
    // times are single precision); none until the session is that old.
    const double window_s = std::max(1.0, recording.period_s());
    const double tolerance_s = 0.5 * recording.period_s();
    while (window_start + 1 < i &&
           static_cast<double>(s.t_s - samples[window_start + 1].t_s) >= window_s - tolerance_s) {
      ++window_start;
    }
    if (const double span_s = static_cast<double>(s.t_s - samples[window_start].t_s);
        span_s >= window_s - tolerance_s) {
      closings_per_s.push_back(rounded(
          static_cast<double>(s.stage2_closings - samples[window_start].stage2_closings) / span_s,
          0.1));
    } else {
      closings_per_s.push_back(nullptr);
    }
    // The bus load between frames; a gap for hands without a CAN model.
    if (has_can && i > 0 && s.t_s > samples[i - 1].t_s) {
      const RecordedSample& before = samples[i - 1];
      const double dt_s = static_cast<double>(s.t_s - before.t_s);
      can_load.push_back(
          rounded(static_cast<double>(s.can_bits - before.can_bits) / dt_s / 1e6, 1e-4));
    } else {
      can_load.push_back(nullptr);
    }
  }
  json solutions = json::array();
  for (const RecordedSolution& solution : recording.solutions()) {
    json poses = json::array();
    if (!append_hand(poser, solution.pregrasp, poses)) {
      throw std::runtime_error("a planner solution does not fit the hand model");
    }
    solutions.push_back({{"id", solution.id},
                         {"epsilon", rounded(solution.epsilon, 1e-5)},
                         {"links", std::move(poses)}});
  }
  json dof_names = json::array();
  for (const auto& dof : hand.dofs()) {
    dof_names.push_back(dof.name);
  }
  json data = {{"format", report::kFormat},
               {"version", report::kVersion},
               {"scene", report::scene_json(hand, object)},
               {"states", kTimelineStateNames},
               {"dof_names", std::move(dof_names)},
               {"replay",
                {{"t", t},
                 {"wrist", std::move(wrist)},
                 {"links", std::move(links)},
                 {"state", state},
                 {"ghosts", std::move(ghosts)}}},
               {"solutions", std::move(solutions)},
               {"solutions_not_kept", recording.solutions_not_kept()},
               {"plots",
                {{"t", t},
                 {"state", state},
                 {"distance_m", std::move(distance)},
                 {"dofs_measured_rad", std::move(measured)},
                 {"dofs_setpoint_rad", std::move(setpoints)},
                 {"solutions", std::move(solution_counts)},
                 {"best_epsilon", std::move(best_epsilon)},
                 {"closings_per_s", std::move(closings_per_s)},
                 {"can_load", std::move(can_load)}}},
               {"histograms",
                {{"wake_latency", histogram_json(recording.wake_latency())},
                 {"compute", histogram_json(recording.compute())}}}};
  if (recording.executed()) {
    data["grasp"] = grasp_json(hand, object, *recording.executed());
  }
  return data;
}

}  // namespace firmware
