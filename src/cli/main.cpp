// springopt: command-line entry. Exit codes: 0 success, 2 bad input, 1 internal failure.
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "commands.hpp"
#include "springopt/types.hpp"

namespace {

// --help or -h anywhere after the command name.
bool wants_help(int argc, char** argv) {
  for (int i = 2; i < argc; ++i)
    if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) return true;
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace springopt::cli;
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") ||
      !std::strcmp(argv[1], "help")) {
    std::fputs(kUsage, argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  if (!std::strcmp(argv[1], "--version")) {
    std::puts(SPRINGOPT_VERSION);
    return 0;
  }
  const std::string cmd = argv[1];
  try {
    for (const Command& c : commands())
      if (cmd == c.name) return wants_help(argc, argv) ? (std::fputs(c.help, stdout), 0) : c.run(argc, argv);
    throw springopt::InputError("unknown command \"" + cmd +
                                "\" (commands: evaluate, pose, map, optimise, report, merge, check; see springopt --help)");
  } catch (const springopt::InputError& e) {
    std::fprintf(stderr, "springopt %s: error: %s\n", cmd.c_str(), e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "springopt %s: internal error: %s\n", cmd.c_str(), e.what());
    return 1;
  }
}
