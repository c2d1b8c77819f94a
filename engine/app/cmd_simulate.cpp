// repose simulate RUN.json --out DIR [--threads N]
#include <cmath>
#include <csignal>

#include <fmt/core.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "command.hpp"
#include "command_line.hpp"
#include "repose/error.hpp"
#include "repose/input_limits.hpp"
#include "repose/run/run.hpp"
#include "repose/io/run_file.hpp"

namespace {

constexpr const char* kAbout =
    "Runs one DEM simulation described by RUN.json (docs/run-file.md) and writes DIR/result.h5\n"
    "(docs/hdf5-layout.md), DIR/final.xdmf that opens the final heap in ParaView and, if\n"
    "snapshots were asked for, DIR/snapshots.xdmf (docs/paraview.md).\n"
    "Progress goes to stderr. Exit 0 on success, 2 on bad input, 1 on other failures.\n";

int simulate(const std::vector<std::string>& args) {
  repose::app::CommandLine opt("repose simulate", kAbout);
  opt.positional("RUN.json", "the run file");
  opt.option("out", "DIR", "folder for result.h5, final.xdmf (and snapshots.xdmf)", true);
  opt.option("threads", "N", "OpenMP threads (default: the run file's)");
  opt.option("log", "info|warn", "warn: progress lines off (default info)");
  opt.option("expect-end", "T",
             "simulated s at which such runs usually stop, for the progress line (no effect on "
             "the result)");
  if (const auto rc = opt.parse(args)) return *rc;
  const std::string run_file = opt.required("RUN.json");
  const std::string out = opt.required("out");
  const auto threads = opt.get("threads");
  const long long thread_count =
      threads ? repose::app::parse_integer(*threads, "--threads", 1, repose::kMaxThreads) : 0;
  repose::RunOptions run_options;
  run_options.expected_end = opt.number_or("expect-end", 0);
  if (run_options.expected_end < 0)
    throw repose::InputError("command line", "--expect-end", "must be >= 0 (s)");
  const std::string log = opt.get_or("log", "info");
  if (log != "info" && log != "warn")
    throw repose::InputError("command line", "--log", "'" + log + "' is not info or warn");
  auto logger = spdlog::stderr_color_mt("repose");
  spdlog::set_default_logger(logger);
  spdlog::set_pattern("[%H:%M:%S] %v");
  if (log == "warn") spdlog::set_level(spdlog::level::warn);
  repose::SimulationSpec spec = repose::load_run_file(run_file);
  if (threads) {
    spec.threads = static_cast<int>(thread_count);
    spec.input["threads"] = spec.threads;
  }
  std::signal(SIGINT, [](int) { repose::request_interrupt(); });
  std::signal(SIGTERM, [](int) { repose::request_interrupt(); });
  try {
    repose::run_simulation(spec, out, run_options);
  } catch (const repose::RunInterrupted& e) {
    spdlog::error("{}", e.what());
    return 130;
  }
  return 0;
}

const repose::app::CommandRegistration reg{"simulate", "run one DEM simulation from a run file",
                                           &simulate};

}  // namespace
