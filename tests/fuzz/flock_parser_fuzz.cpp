// Fuzzes the Flock record parser: any byte stream, any format. Checks that
// every byte is accounted for (records, drops, or the pending partial), that
// words keep 14 significant bits, that chunking does not change the result,
// and that conversion to SI stays finite and in range.
#include <array>
#include <cmath>
#include <cstdlib>
#include <span>

#include "drivers/flock/pose_conversion.hpp"
#include "drivers/flock/record_parser.hpp"
#include "fuzz_entry_points.hpp"
#include "fuzz_support.hpp"

namespace hand_fuzz {
int flock_parser_one_input(const std::uint8_t* data, std::size_t size) {
  if (size < 1) {
    return 0;
  }
  // The first byte picks the configuration; the rest is the stream.
  drivers::flock::ParserConfig config;
  config.format = (data[0] & 1) != 0 ? drivers::flock::RecordFormat::position_matrix
                                     : drivers::flock::RecordFormat::position_angles;
  config.group_mode = (data[0] & 2) != 0;
  drivers::flock::ConversionConfig conversion;
  conversion.range_in = (data[0] & 4) != 0 ? 144.0 : 36.0;
  const std::span<const std::uint8_t> stream(data + 1, size - 1);

  drivers::flock::RecordParser whole(config);
  std::array<drivers::flock::RawRecord, 4> out{};
  std::size_t records = 0;
  std::size_t offset = 0;
  while (offset < stream.size()) {
    std::size_t consumed = 0;
    const std::size_t got =
        drivers::flock::parse_bytes(whole, stream.subspan(offset), out, consumed);
    check(got <= out.size());
    check(consumed > 0 || got == out.size());
    for (std::size_t i = 0; i < got; ++i) {
      check(out[i].word_count == drivers::flock::words_per_record(config.format));
      for (std::size_t w = 0; w < out[i].word_count; ++w) {
        check((out[i].words[w] & 0x3) == 0);
      }
      const drivers::flock::TrackerPose pose = drivers::flock::to_pose(out[i], conversion);
      for (double p : pose.position_m) {
        check(std::isfinite(p) && std::fabs(p) <= conversion.range_in * 0.0254);
      }
      for (double r : pose.rotation) {
        check(std::isfinite(r));
      }
    }
    records += got;
    offset += consumed;
  }
  const drivers::flock::ParserCounters& counters = whole.counters();
  check(counters.records == records);
  const std::size_t accounted = records * whole.record_size_bytes() + counters.bytes_dropped;
  check(accounted <= stream.size());
  check(stream.size() - accounted < whole.record_size_bytes());  // the pending partial

  // Byte at a time gives the same counters.
  drivers::flock::RecordParser bytewise(config);
  for (std::uint8_t byte : stream) {
    (void)bytewise.push(byte);
  }
  check(bytewise.counters().records == counters.records);
  check(bytewise.counters().bytes_dropped == counters.bytes_dropped);
  check(bytewise.counters().resyncs == counters.resyncs);
  return 0;
}

}  // namespace hand_fuzz

#ifndef HAND_FUZZ_NO_ENTRY_POINT
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return hand_fuzz::flock_parser_one_input(data, size);
}
#endif
