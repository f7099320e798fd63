// Must not compile: drivers/ may depend on hal/ only.
#include "planner/core/pose.hpp"
int main() {
  return 0;
}
