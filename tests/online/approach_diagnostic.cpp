// Where the benchmark's approaches start: for every built-in object and
// bench approach direction, the user-holdable reference pose
// (planner::online::user_approach) as "elevation_deg/distance_cm", with a
// '*' where the direction was raised because the palm's path ran into the
// table or stand, and '!' where no clear pose was
// found. Not a test: a tool for the issue-6 work.
#include <cstdio>
#include <string>

#include "planner/models/hand_loader.hpp"
#include "planner/models/object_set.hpp"
#include "planner/models/ode_thread.hpp"
#include "planner/online/stage2_bench.hpp"

int main() {
  using namespace planner;
  const models::OdeThreadScope ode;
  const models::HandModel hand = models::load_hand("barrett");
  for (const models::BuiltinObjectInfo& info : models::builtin_objects()) {
    const models::ObjectModel object = models::make_builtin_object(info.name);
    std::printf("%-9s", std::string(info.name).c_str());
    for (const Vector3& from : online::bench_approach_directions()) {
      const online::UserApproach approach = online::user_approach(hand, object, from);
      std::printf(" %5.0f/%2.0f%c", approach.elevation_deg, 100.0 * approach.distance_m,
                  !approach.clear ? '!' : (approach.raised ? '*' : ' '));
    }
    std::printf("\n");
  }
  return 0;
}
