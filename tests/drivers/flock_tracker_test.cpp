// FlockTracker over a fake serial port on a stepped clock: the start-up
// bytes and RTS timing, stream polling, and an allocation-free poll.
#include "drivers/flock/flock_tracker.hpp"

#include <gtest/gtest.h>

#include <deque>
#include <vector>

#include "fake_devices.hpp"
#include "flock_test_records.hpp"
#include "test_support/allocation_counter.hpp"

namespace flock_driver = drivers::flock;

namespace {

class FakeSerialPort final : public hal::SerialPort {
 public:
  explicit FakeSerialPort(const hal::Clock& clock) : clock_(clock) {}
  hal::Status configure(const hal::SerialConfig& config) noexcept override {
    config_ = config;
    return hal::Status::ok;
  }
  hal::Status read(std::span<std::uint8_t> buffer, std::size_t& bytes_read) noexcept override {
    bytes_read = 0;
    while (bytes_read < buffer.size() && !input_.empty()) {
      buffer[bytes_read++] = input_.front();
      input_.pop_front();
    }
    return bytes_read > 0 ? hal::Status::ok : hal::Status::would_block;
  }
  hal::Status write(std::span<const std::uint8_t> bytes,
                    std::size_t& bytes_written) noexcept override {
    written_.insert(written_.end(), bytes.begin(), bytes.end());
    bytes_written = bytes.size();
    return hal::Status::ok;
  }
  hal::Status flush() noexcept override {
    input_.clear();
    return hal::Status::ok;
  }
  hal::Status set_modem_lines(bool rts, bool) noexcept override {
    if (!modem_lines_) {
      return hal::Status::not_supported;
    }
    rts_changes_.push_back({rts, clock_.now_ns()});
    return hal::Status::ok;
  }

  void feed(const std::vector<std::uint8_t>& bytes) {
    input_.insert(input_.end(), bytes.begin(), bytes.end());
  }
  bool modem_lines_ = true;
  hal::SerialConfig config_{};
  std::vector<std::uint8_t> written_;
  std::vector<std::pair<bool, hal::TimeNs>> rts_changes_;

 private:
  const hal::Clock& clock_;
  std::deque<std::uint8_t> input_;
};

}  // namespace

TEST(FlockTracker, StartResetsThroughRtsThenSetsScalingFormatAndStream) {
  test_fakes::SteppedClock clock;
  FakeSerialPort port(clock);
  flock_driver::TrackerConfig config;
  config.conversion.range_in = 72.0;
  config.format = flock_driver::RecordFormat::position_matrix;
  config.auto_configure_birds = 1;
  flock_driver::FlockTracker tracker(port, clock, config);
  const hal::TimeNs start_ns = clock.now_ns();
  ASSERT_EQ(tracker.start(), hal::Status::ok);
  EXPECT_EQ(port.config_.baud, 38400u);
  EXPECT_EQ(port.config_.stop_bits, 2);
  ASSERT_EQ(port.rts_changes_.size(), 2u);
  EXPECT_TRUE(port.rts_changes_[0].first);
  EXPECT_FALSE(port.rts_changes_[1].first);
  EXPECT_EQ(port.rts_changes_[1].second - port.rts_changes_[0].second, 1'000'000'000);
  const std::vector<std::uint8_t> expected{'P', 50, 1, 'P', 3, 1, 0, 'Z', '@'};
  EXPECT_EQ(port.written_, expected);
  EXPECT_GE(clock.now_ns() - start_ns, 3'600'000'000) << "1 s + 2 s reset, 2 x 0.3 s pauses";
}

TEST(FlockTracker, ARangeOf144SendsNoScalingCommand) {
  test_fakes::SteppedClock clock;
  FakeSerialPort port(clock);
  port.modem_lines_ = false;
  flock_driver::TrackerConfig config;
  config.conversion.range_in = 144.0;
  flock_driver::FlockTracker tracker(port, clock, config);
  std::vector<std::string> steps;
  ASSERT_EQ(tracker.start([&steps](std::string_view step, hal::Status status) {
    if (status == hal::Status::not_supported) {
      steps.emplace_back(step);
    }
  }),
            hal::Status::ok);
  const std::vector<std::uint8_t> expected{'Y', '@'};
  EXPECT_EQ(port.written_, expected);
  ASSERT_EQ(steps.size(), 1u);
  EXPECT_EQ(steps[0], "reset: RTS high");
}

TEST(FlockTracker, PollReturnsTheNewestSampleInSiWithoutAllocating) {
  test_fakes::SteppedClock clock;
  FakeSerialPort port(clock);
  flock_driver::TrackerConfig config;
  flock_driver::FlockTracker tracker(port, clock, config);
  ASSERT_EQ(tracker.start_listen_only(), hal::Status::ok);
  port.feed(test_flock::record_bytes(test_flock::position_angles_words(1, 2, 3, 0, 0, 0, 36)));
  port.feed(test_flock::record_bytes(test_flock::position_angles_words(10, -5, 2, 90, 0, 0, 36)));
  hal::WristSample sample;
  flock_driver::TrackerPose pose;
  hal::Status status = hal::Status::io_error;
  {
    test_support::AllocationScope scope;
    status = tracker.poll(sample, &pose);
    EXPECT_EQ(scope.allocations(), 0u);
  }
  ASSERT_EQ(status, hal::Status::ok);
  EXPECT_NEAR(sample.position_m[0], 10 * 0.0254, 2e-4);
  EXPECT_NEAR(sample.position_m[1], -5 * 0.0254, 2e-4);
  EXPECT_NEAR(pose.zyx_angles_rad[0], 1.5708, 1e-3);
  EXPECT_EQ(sample.time_ns, clock.now_ns());
  EXPECT_EQ(tracker.counters().parser.records, 2u);
  EXPECT_EQ(tracker.poll(sample), hal::Status::would_block);
}
