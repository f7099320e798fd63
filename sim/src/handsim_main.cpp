// handsim: runs the real firmware against simulated devices (composition root
// for simulation).
#include <cstdio>
#include <span>
#include <string_view>

namespace {

void print_usage(std::FILE* stream) {
  std::fputs(
      "usage: handsim <command> [options]\n"
      "\n"
      "Simulated interactive grasping sessions.\n"
      "\n"
      "commands (not implemented yet):\n"
      "  run [SCENARIO.yaml] [--object PATH] [--approach-from x,y,z] [--report FILE.json] "
      "[--realtime]\n",
      stream);
}

}  // namespace

int main(int argc, char** argv) {
  std::span<char*> arguments(argv, static_cast<std::size_t>(argc));
  if (arguments.size() >= 2) {
    const std::string_view name = arguments[1];
    if (name == "--help" || name == "-h" || name == "help") {
      print_usage(stdout);
      return 0;
    }
    std::fprintf(stderr, "handsim: command '%.*s' is not available in this build\n\n",
                 static_cast<int>(name.size()), name.data());
  }
  print_usage(stderr);
  return 2;
}
