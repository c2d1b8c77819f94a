#include <algorithm>
#include <cstdio>
#include <exception>

#include <fmt/core.h>

#include "command.hpp"
#include "repose/error.hpp"
#include "repose/version.hpp"

namespace repose::app {
std::vector<Command>& command_registry() {
  static std::vector<Command> commands;
  return commands;
}
}  // namespace repose::app

namespace {
void print_usage() {
  auto cmds = repose::app::command_registry();
  std::sort(cmds.begin(), cmds.end(), [](auto& a, auto& b) { return a.name < b.name; });
  fmt::print("repose {} — DEM calibration of corn kernels from angle-of-repose tests\n\n",
             repose::engine_version());
  fmt::print(
      "usage: repose COMMAND [ARGS...]   (repose COMMAND --help for details)\n\ncommands:\n");
  for (const auto& c : cmds) fmt::print("  {:<12} {}\n", c.name, c.summary);
  fmt::print("  {:<12} {}\n", "version", "print engine version and git commit");
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    print_usage();
    return argc < 2 ? 2 : 0;
  }
  const std::string name = argv[1];
  if (name == "version" || name == "--version") {
    fmt::print("repose {} (git {}) (source {}) (measurement {}) (simulation {})\n",
               repose::engine_version(), repose::git_commit(), repose::engine_source_hash(),
               repose::engine_measurement_hash(), repose::engine_simulation_hash());
    return 0;
  }
  const std::vector<std::string> args(argv + 2, argv + argc);
  for (const auto& c : repose::app::command_registry()) {
    if (c.name != name) continue;
    try {
      return c.run(args);
    } catch (const repose::InputError& e) {
      fmt::print(stderr, "repose {}: error: {}\n", name, e.what());
      return 2;
    } catch (const std::exception& e) {
      fmt::print(stderr, "repose {}: error: {}\n", name, e.what());
      return 1;
    }
  }
  fmt::print(stderr, "repose: unknown command '{}'\n", name);
  print_usage();
  return 2;
}
