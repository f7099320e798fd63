// Byte-at-a-time parser for Flock of Birds records. A pure state machine of
// its input: no I/O, no clock, no allocation; resynchronises on the phasing
// bit (bit 7 set only on a record's first byte) after garbage, a dropped byte
// or a stray phasing bit, and counts what it threw away.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "drivers/flock/commands.hpp"

namespace drivers::flock {

struct ParserConfig {
  RecordFormat format = RecordFormat::position_angles;
  // Group mode appends one bird-address byte to every record.
  bool group_mode = false;
};

struct RawRecord {
  RecordFormat format = RecordFormat::position_angles;
  std::size_t word_count = 0;
  std::array<std::int16_t, 12> words{};  // (MS << 9) | ((LS & 0x7F) << 2): 14 significant bits
  std::uint8_t bird_address = 0;         // group mode only
};

struct ParserCounters {
  std::uint64_t records = 0;
  std::uint64_t resyncs = 0;        // times sync was lost and regained on a phasing bit
  std::uint64_t bytes_dropped = 0;  // bytes that ended up in no record
};

class RecordParser {
 public:
  explicit RecordParser(const ParserConfig& config = {}) noexcept;

  // Takes one byte; returns true when it completed a record (see record()).
  // \note real-time safe
  bool push(std::uint8_t byte) noexcept;

  // The last completed record; valid until the next push() completes another.
  const RawRecord& record() const noexcept { return record_; }
  const ParserCounters& counters() const noexcept { return counters_; }
  std::size_t record_size_bytes() const noexcept { return record_size_; }

  // Forgets a partial record (e.g. after reconfiguring the unit).
  void reset() noexcept;

 private:
  void start_record(std::uint8_t byte) noexcept;
  void complete_record() noexcept;

  ParserConfig config_;
  std::size_t record_size_;
  std::array<std::uint8_t, 25> buffer_{};
  std::size_t filled_ = 0;
  bool out_of_sync_ = false;  // garbage seen since the last record
  RawRecord record_{};
  ParserCounters counters_{};
};

// Feeds bytes until they run out or out is full; returns the records written
// and sets consumed to the bytes taken (the rest stays for the next call).
// \note real-time safe
std::size_t parse_bytes(RecordParser& parser, std::span<const std::uint8_t> bytes,
                        std::span<RawRecord> out, std::size_t& consumed) noexcept;

}  // namespace drivers::flock
