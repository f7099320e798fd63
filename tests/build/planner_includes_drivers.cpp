// Must not compile: planner/ may not depend on drivers/.
#include "drivers/linux/posix_clock.hpp"
int main() {
  return 0;
}
