// Runs one simulation from its spec to the end criterion and writes its result file
// (docs/hdf5-layout.md) into an output folder.
#pragma once
#include <filesystem>
#include <stdexcept>
#include <string>

#include "repose/run/simulation_spec.hpp"

namespace repose {

struct RunSummary {
  std::string stop_reason;  // "max_time" or "at_rest"
  double end_time = 0;
  long steps = 0;
  double wall_time = 0;  // s
  int inserted = 0, requested = 0;
  long neighbor_rebuilds = 0;
  std::filesystem::path result_file;
};

// What a run is told besides its spec; none of it changes the result.
struct RunOptions {
  // Simulated time at which runs like this one usually stop (at rest), for the progress line's
  // percentage and time left; 0: not known, and the line counts against max_time.
  double expected_end = 0;
};

RunSummary run_simulation(const SimulationSpec& spec, const std::filesystem::path& out_dir,
                          const RunOptions& options = {});

// Asks a running simulation to stop (safe to call from a signal handler): run_simulation then
// throws RunInterrupted and leaves no result file behind.
void request_interrupt();
struct RunInterrupted : std::runtime_error {
  RunInterrupted() : std::runtime_error("interrupted; no result written") {}
};

}  // namespace repose
