// Must not compile: the YAML reader is planner/ (firmware/ and sim/ use it), so
// it may not depend on firmware/.
#include "firmware/config_parser.hpp"
int main() {
  return 0;
}
