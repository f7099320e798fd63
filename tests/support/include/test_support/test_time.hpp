// Durations the tests write in hal::TimeNs (nanoseconds on the controller's
// clock), in one place so every test's "20 * kMs" means the same.
#pragma once

#include <cstdint>

namespace test_support {

inline constexpr std::int64_t kMs = 1'000'000;  // nanoseconds per millisecond

}  // namespace test_support
