// Must not compile: hal/ depends on the standard library only.
#include "planner/core/pose.hpp"
int main() {
  return 0;
}
