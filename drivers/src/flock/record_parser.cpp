// Record layout from devices.md §D "Records".
#include "drivers/flock/record_parser.hpp"

namespace drivers::flock {
namespace {

constexpr std::uint8_t kPhasingBit = 0x80;

std::size_t record_size_for(const ParserConfig& config) noexcept {
  return 2 * words_per_record(config.format) + (config.group_mode ? 1 : 0);
}

}  // namespace

RecordParser::RecordParser(const ParserConfig& config) noexcept
    : config_(config), record_size_(record_size_for(config)) {}

void RecordParser::reset() noexcept {
  filled_ = 0;
  out_of_sync_ = false;
}

void RecordParser::start_record(std::uint8_t byte) noexcept {
  if (filled_ > 0 || out_of_sync_) {
    // A partial record cut short, or garbage before this phasing byte.
    counters_.bytes_dropped += filled_;
    ++counters_.resyncs;
  }
  out_of_sync_ = false;
  buffer_[0] = byte;
  filled_ = 1;
}

void RecordParser::complete_record() noexcept {
  record_.format = config_.format;
  record_.word_count = words_per_record(config_.format);
  for (std::size_t word = 0; word < record_.word_count; ++word) {
    const auto ls = static_cast<unsigned>(buffer_[2 * word] & 0x7F);
    const auto ms = static_cast<unsigned>(buffer_[2 * word + 1]);
    record_.words[word] =
        static_cast<std::int16_t>(static_cast<std::uint16_t>((ms << 9) | (ls << 2)));
  }
  record_.bird_address = config_.group_mode ? buffer_[record_size_ - 1] : 0;
  filled_ = 0;
  ++counters_.records;
}

bool RecordParser::push(std::uint8_t byte) noexcept {
  if ((byte & kPhasingBit) != 0) {
    start_record(byte);
    return false;  // a record is never a single byte
  }
  if (filled_ == 0) {
    out_of_sync_ = true;
    ++counters_.bytes_dropped;
    return false;
  }
  buffer_[filled_++] = byte;
  if (filled_ == record_size_) {
    complete_record();
    return true;
  }
  return false;
}

std::size_t parse_bytes(RecordParser& parser, std::span<const std::uint8_t> bytes,
                        std::span<RawRecord> out, std::size_t& consumed) noexcept {
  std::size_t written = 0;
  consumed = 0;
  while (consumed < bytes.size() && written < out.size()) {
    if (parser.push(bytes[consumed++])) {
      out[written++] = parser.record();
    }
  }
  return written;
}

}  // namespace drivers::flock
