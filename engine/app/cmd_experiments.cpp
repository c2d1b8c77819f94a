// repose experiments list|show ID|diff A B --results DIR: the experiment registry of a results
// folder (docs/workflow.md, "Experiments"). The registry is the workflow's (SQLite, written by
// workflow/scripts/repose_workflow/experiments.py), so this forwards to scripts/experiments.py of
// the checkout the engine was built from, under /usr/bin/python3, with the same arguments and
// exit code.
#include <unistd.h>

#include <fmt/core.h>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "command.hpp"

namespace {

constexpr const char* kPython = "/usr/bin/python3";

int experiments(const std::vector<std::string>& args) {
  const std::filesystem::path script =
      std::filesystem::path(REPOSE_SOURCE_DIR) / "scripts" / "experiments.py";
  if (!std::filesystem::is_regular_file(script)) {
    fmt::print(stderr,
               "repose experiments: error: {} not found (the checkout this engine was built "
               "from); run scripts/experiments.py of your checkout instead\n",
               script.string());
    return 2;
  }
  std::vector<std::string> words = {kPython, script.string()};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  std::fflush(stdout);
  ::execv(kPython, argv.data());
  fmt::print(stderr, "repose experiments: error: cannot run {}: {}\n", kPython,
             std::strerror(errno));
  return 2;
}

const repose::app::CommandRegistration reg(
    "experiments", "list, show or diff the experiments of a results folder (the registry)",
    experiments);

}  // namespace
