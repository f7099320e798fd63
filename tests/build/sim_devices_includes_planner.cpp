// Must not compile: sim/devices/ stands in for the devices behind hal/ and
// depends on hal only, as the real drivers do.
#include "planner/core/pose.hpp"
int main() {
  return 0;
}
