// The search's own random number generator: xoshiro256** seeded through
// splitmix64. Small, fast, allocation-free and identical on every platform,
// so a seed fully determines a search (no rand(), no std::random_device).
#pragma once

#include <cstdint>

namespace planner::search {

// SplitMix64's finaliser (Steele, Lea & Flood 2014): mixes any 64-bit value
// into one whose bits all depend on all of its bits. Derived streams (idle
// searches, restarts) take their seeds from it, so that neighbouring seeds
// give unrelated streams.
constexpr std::uint64_t splitmix64_mix(std::uint64_t z) noexcept {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// The SplitMix64 generator: the next value of the stream whose state is
// `state` (advanced).
constexpr std::uint64_t splitmix64_next(std::uint64_t& state) noexcept {
  return splitmix64_mix(state += 0x9E3779B97F4A7C15ULL);
}

class Xoshiro256 {
 public:
  explicit Xoshiro256(std::uint64_t seed) noexcept { reseed(seed); }

  void reseed(std::uint64_t seed) noexcept {
    // splitmix64 spreads any seed (even 0) over the 256-bit state.
    for (std::uint64_t& word : state_) {
      word = splitmix64_next(seed);
    }
  }

  std::uint64_t next() noexcept {
    const std::uint64_t result = rotl(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }

  // Uniform in [0, 1), 53 random bits.
  double uniform01() noexcept { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) noexcept { return (x << k) | (x >> (64 - k)); }

  std::uint64_t state_[4]{};
};

}  // namespace planner::search
