// LatestValueBox under a concurrent writer and reader: every value read is
// whole (never torn between two writes) and sequences never go backwards.
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <thread>

#include "planner/core/latest_value_box.hpp"

namespace {

// Large enough that a torn copy would show: every word derives from sequence.
struct Payload {
  std::uint64_t sequence = 0;
  std::array<std::uint64_t, 61> words{};
};

Payload make_payload(std::uint64_t sequence) {
  Payload payload;
  payload.sequence = sequence;
  for (std::size_t index = 0; index < payload.words.size(); ++index) {
    payload.words[index] = sequence * 1'000'003U + index;
  }
  return payload;
}

TEST(LatestValueBoxThreads, ReaderNeverSeesATornOrOlderValue) {
  constexpr std::uint64_t kWrites = 300'000;
  planner::LatestValueBox<Payload> box;
  std::atomic<bool> writer_done{false};

  std::thread writer([&] {
    for (std::uint64_t sequence = 1; sequence <= kWrites; ++sequence) {
      Payload& slot = box.writer_slot();
      slot = make_payload(sequence);
      box.publish();
    }
    writer_done.store(true, std::memory_order_release);
  });

  std::uint64_t last_sequence = 0;
  std::uint64_t torn = 0;
  std::uint64_t backwards = 0;
  std::uint64_t distinct = 0;
  bool finished = false;
  while (!finished) {
    finished = writer_done.load(std::memory_order_acquire);
    const Payload* value = box.read();
    if (value == nullptr) {
      continue;
    }
    if (value->sequence < last_sequence) {
      ++backwards;
    }
    if (value->sequence != last_sequence) {
      ++distinct;
    }
    for (std::size_t index = 0; index < value->words.size(); ++index) {
      if (value->words[index] != value->sequence * 1'000'003U + index) {
        ++torn;
        break;
      }
    }
    last_sequence = value->sequence;
  }
  writer.join();

  EXPECT_EQ(torn, 0U);
  EXPECT_EQ(backwards, 0U);
  EXPECT_GT(distinct, 1U);  // the reader did see the writer progress
  const Payload* last = box.read();
  ASSERT_NE(last, nullptr);
  EXPECT_EQ(last->sequence, kWrites);  // the last write is never lost
}

}  // namespace
