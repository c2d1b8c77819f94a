#include <algorithm>
#include <cstdio>
#include <exception>

#include <fmt/core.h>

#include "command.hpp"
#include "command_line.hpp"
#include "repose/error.hpp"
#include "repose/version.hpp"

namespace repose::app {
std::vector<Command>& command_registry() {
  static std::vector<Command> commands;
  return commands;
}
}  // namespace repose::app

namespace {
// On stdout for --help, on stderr after a usage error.
void print_usage(std::FILE* to = stdout) {
  auto cmds = repose::app::command_registry();
  std::sort(cmds.begin(), cmds.end(), [](auto& a, auto& b) { return a.name < b.name; });
  fmt::print(to, "repose {} — DEM calibration of corn kernels from angle-of-repose tests\n\n",
             repose::engine_version());
  fmt::print(
      to, "usage: repose COMMAND [ARGS...]   (repose COMMAND --help for details)\n\ncommands:\n");
  for (const auto& c : cmds) fmt::print(to, "  {:<12} {}\n", c.name, c.summary);
  fmt::print(to, "  {:<12} {}\n", "version", "print engine version and git commit");
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    print_usage(argc < 2 ? stderr : stdout);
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
  std::vector<std::string> names = {"version"};
  for (const auto& c : repose::app::command_registry()) names.push_back(c.name);
  const auto near = repose::app::closest_name(name, names);
  fmt::print(stderr, "repose: unknown command '{}'{}\n\n", name,
             near ? fmt::format(" (did you mean '{}'?)", *near) : std::string());
  print_usage(stderr);
  return 2;
}
