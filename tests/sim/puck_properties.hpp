// Puck property numbers as the tests write them, taken from devices.md §A
// (../shared/reference/) and kept apart from the product's own table
// (sim/barrett_puck_protocol.hpp), so the tests check that table too.
#pragma once

#include <cstdint>

namespace sim_test::puck_property {

inline constexpr std::uint8_t kVers = 0, kSg = 25, kStat = 5, kMode = 8, kCmd = 29, kT = 42,
                              kMt = 43, kV = 44, kMv = 45, kP = 48, kDp = 50, kE = 52, kCt = 56,
                              kTstop = 78;

}  // namespace sim_test::puck_property
