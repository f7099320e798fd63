// handctl: the controller for the real hand (composition root for hardware).
#include <cstdio>
#include <span>
#include <string_view>

namespace {

void print_usage(std::FILE* stream) {
  std::fputs(
      "usage: handctl <command> [options]\n"
      "\n"
      "The interactive grasping controller for the Barrett hand.\n"
      "\n"
      "commands (not implemented yet):\n"
      "  run           --config FILE.yaml [--best-effort]   the real controller\n"
      "  tracker-echo  --port DEVICE ...                   print Flock of Birds records\n"
      "  can-probe     --can IFACE                         wake and list the pucks\n"
      "  hand          --can IFACE init|open|close|move     one-off hand commands\n",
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
    std::fprintf(stderr, "handctl: command '%.*s' is not available in this build\n\n",
                 static_cast<int>(name.size()), name.data());
  }
  print_usage(stderr);
  return 2;
}
