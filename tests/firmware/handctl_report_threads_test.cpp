// handctl run's HTML session report on real threads: the control thread
// samples the RT loop's telemetry and the loop's copies of the planner's
// snapshots while the loop runs (ControllerSession over port doubles and
// planner/online's pipeline over scripted stages, as in
// controller_session_threads_test), then writes the page for the Barrett
// model. Checks what the page's data holds, not its drawing (the browser
// tests draw the same page from handsim). Runs under ThreadSanitizer
// (label threads): the sampler reads only the boxes, never RT state.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <thread>

#include "doubles.hpp"
#include "drivers/linux/posix_clock.hpp"
#include "firmware/controller_session.hpp"
#include "firmware/handctl_report.hpp"
#include "firmware/wrist_frame.hpp"
#include "planner/models/hand_loader.hpp"
#include "planner/models/object_set.hpp"
#include "planner/report/report_page.hpp"
#include "session_doubles.hpp"

namespace {

using namespace std::chrono_literals;
using firmware_test::sample_at;
using firmware_test::ScriptedPlanner;
using firmware_test::StillWristTracker;

TEST(HandctlReportThreads, SamplesTheRunningLoopAndWritesThePage) {
  auto rig = std::make_unique<firmware_test::SessionOnDoubles>(sample_at(0.2, 0.0, 0.05));
  auto& [config, clock, log, lifecycle, tracker, commands, actuator, planner, session] = *rig;
  firmware::HandctlReport report;  // a run of unknown length
  firmware::RtSetupReport setup;
  ASSERT_TRUE(session.arm(/*best_effort=*/true, setup));

  // As handctl's control thread: a frame every period until the pre-shape
  // has been under way for half a second (30 s at most: TSan is slow).
  const auto started = std::chrono::steady_clock::now();
  std::optional<std::chrono::steady_clock::time_point> preshape_seen;
  while (std::chrono::steady_clock::now() - started < 30s &&
         (!preshape_seen || std::chrono::steady_clock::now() - *preshape_seen < 500ms)) {
    std::this_thread::sleep_for(std::chrono::duration<double>(report.period_s()));
    const double t_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    report.sample(t_s, session, planner.pipeline().counters().stage2_closings);
    const auto& samples = report.recording().samples();
    if (!preshape_seen && !samples.empty() &&
        samples.back().state == firmware::TimelineState::preshape) {
      preshape_seen = std::chrono::steady_clock::now();
    }
  }
  session.stop();
  report.finish(session.cycle_stats());

  ASSERT_TRUE(preshape_seen) << "no pre-shape within 30 s";
  const auto samples = report.recording().samples();
  ASSERT_GE(samples.size(), 10U);
  const planner::Pose X_expected =
      firmware::WristFrame(config.mounting).object_hand(sample_at(0.2, 0.0, 0.05));
  bool setpoint_seen = false;
  bool ghost_seen = false;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const firmware::RecordedSample& s = samples[i];
    if (i > 0) {
      ASSERT_GT(s.t_s, samples[i - 1].t_s) << "frame " << i;
    }
    ASSERT_EQ(s.hand.dof_count, 4U);
    // The still wrist, in the object frame (single precision).
    ASSERT_LT((s.hand.pose().translation() - X_expected.translation()).norm(), 1e-6) << i;
    setpoint_seen = setpoint_seen || std::isfinite(s.setpoints_rad[0]);
    ghost_seen = ghost_seen || s.ghosts[0] >= 0;
  }
  EXPECT_TRUE(setpoint_seen);
  EXPECT_TRUE(ghost_seen);
  EXPECT_GT(report.recording().solutions().size(), 0U);
  EXPECT_GT(report.recording().wake_latency().summary().count, 10U);

  if (planner::report::report_page_template().empty()) {
    GTEST_SKIP() << "built with HAND_HTML_REPORT=OFF: no page to write";
  }
  const planner::models::HandModel hand = planner::models::load_hand("barrett");
  const planner::models::ObjectModel object = planner::models::load_object_by_name_or_path("mug");
  const nlohmann::json run_report = {{"config", "test.yaml"},
                                     {"duration_s", 1.0},
                                     {"best_effort", true},
                                     {"rt",
                                      {{"cycles", 500},
                                       {"rate_hz", 500.0},
                                       {"overruns", 0},
                                       {"wake_latency_ns", {{"p99", 40000}}},
                                       {"compute_ns", {{"p99_9", 9000}}}}},
                                     {"controller",
                                      {{"lifecycle", "armed"},
                                       {"interaction", "preshape"},
                                       {"ended_in_fault", false},
                                       {"close_commands", 0}}},
                                     {"planner",
                                      {{"hand", "barrett"},
                                       {"object", "mug"},
                                       {"stage1_evals", 10},
                                       {"stage2_closings", 5},
                                       {"stage2_accepted", 2}}}};
  // HAND_HANDCTL_HTML: where to keep the page (the browser tests open it).
  const char* keep = std::getenv("HAND_HANDCTL_HTML");
  const std::string path = keep != nullptr ? std::string(keep)
                                           : testing::TempDir() + "handctl_report_threads_test_" +
                                                 std::to_string(::getpid()) + ".html";
  report.write(path, hand, object, "test.yaml", run_report);
  std::stringstream page;
  page << std::ifstream(path).rdbuf();
  if (keep == nullptr) {
    std::filesystem::remove(path);
  }
  // (Not std::regex: libstdc++'s recursion overflows the stack on a page.)
  const std::string text = page.str();
  const std::string open = R"(<script id="session-data" type="application/json">)";
  const std::size_t begin = text.find(open);
  ASSERT_NE(begin, std::string::npos);
  const std::size_t end = text.find("</script>", begin);
  ASSERT_NE(end, std::string::npos);
  const nlohmann::json data =
      nlohmann::json::parse(text.substr(begin + open.size(), end - begin - open.size()));
  EXPECT_EQ(data["kind"], "session");
  EXPECT_EQ(data["session"]["program"], "handctl");
  EXPECT_EQ(data["session"]["mode"], "hardware, best effort");
  EXPECT_EQ(data["summary"]["report"], run_report);
  EXPECT_NE(data["summary"]["text"].get<std::string>().find("500 cycles at 500 Hz"),
            std::string::npos);
  EXPECT_EQ(data["replay"]["t"].size(), samples.size());
  // xyz + quaternion per link per frame.
  EXPECT_EQ(data["replay"]["links"].size(), samples.size() * 7 * hand.link_count());
  // No CAN model on this side: the bus load is all gaps.
  for (const auto& load : data["plots"]["can_load"]) {
    ASSERT_TRUE(load.is_null());
  }
}

}  // namespace
