#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <ctime>

#include "insertion/inserter.hpp"
#include "io/result_writer.hpp"
#include "repose/io/atomic_file.hpp"
#include "repose/run/run.hpp"
#include "repose/solver/solver.hpp"
#include "run/stop_criterion.hpp"

namespace repose {

namespace {

volatile std::sig_atomic_t g_interrupt = 0;

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

std::string duration_text(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const long n = std::lround(s);
  if (n >= 3600) return fmt::format("{}h{:02d}m", n / 3600, (n % 3600) / 60);
  if (n >= 60) return fmt::format("{}m{:02d}s", n / 60, n % 60);
  return fmt::format("{}s", n);
}

// The moment the first moving wall starts: the state then is the fill before release.
double release_time(const SimulationSpec& spec) {
  double t = std::numeric_limits<double>::infinity();
  for (const auto& w : spec.walls)
    if (w.motion.moves()) t = std::min(t, w.motion.start);
  return t;
}

}  // namespace

void request_interrupt() {
  g_interrupt = 1;
}

RunSummary run_simulation(const SimulationSpec& spec, const std::filesystem::path& out_dir,
                          const RunOptions& options) {
  make_output_folder(out_dir);
  RunSummary sum;
  sum.result_file = out_dir / "result.h5";
  const std::string start_utc = utc_now();
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };

  // A run of this folder killed with SIGKILL left its temporaries; they would stay for ever.
  for (const auto& name : {"result.h5", "snapshots.xdmf", "final.xdmf"})
    for (const auto& p : remove_stale_temporaries(out_dir / name))
      spdlog::info("removed {}, left by a run that is no longer running", p.string());

  Solver solver(spec);
  Inserter inserter(spec, spec.seed);
  StopCriterion stop(spec.stop);
  io::ResultWriter writer(sum.result_file, spec);
  io::TimeSeries series;
  sum.requested = inserter.requested() + static_cast<int>(spec.particles.size());

  spdlog::info(
      "run '{}': {} templates, {} walls, {} particles to place, dt = {:.3g} s "
      "({:.2f} of the Rayleigh time, stiffness scale {}), up to {} s",
      spec.name, spec.templates.size(), spec.walls.size(), sum.requested, spec.time_step,
      spec.step_fraction, spec.stiffness_scale, spec.stop.max_time);

  const double t_release = release_time(spec);
  bool released = false;
  double next_sample = 0, next_snapshot = 0;
  double last_progress = 0;
  long steps_at_progress = 0;
  std::string reason;
  inserter.insert_due(solver, 0.0);
  for (;;) {
    if (!released && solver.time() >= t_release) {
      writer.write_state("/release", solver);
      released = true;
      spdlog::info("t = {:.3f} s: walls start moving; fill state recorded", solver.time());
    }
    if (solver.time() >= next_sample - 1e-12) {
      series.sample(solver);
      next_sample += spec.output.timeseries_interval;
      reason = stop.check(solver, inserter.done());
      if (!reason.empty()) break;
    }
    if (spec.output.snapshot_interval > 0 && solver.time() >= next_snapshot - 1e-12) {
      writer.write_snapshot(solver);
      next_snapshot += spec.output.snapshot_interval;
    }
    solver.step();
    inserter.insert_due(solver, solver.time());
    if (g_interrupt) throw RunInterrupted();  // the writer's destructor removes the temporary

    const double wall = elapsed();
    if (wall - last_progress >= spec.output.progress_interval) {
      const double rate = (solver.steps() - steps_at_progress) / (wall - last_progress);
      const auto c = solver.contacts();
      const auto e = solver.energies();
      const double mean_ke = (e.translational + e.rotational) / std::max(1, solver.clump_count());
      const double wall_per_sim_s = 1.0 / (rate * spec.time_step);
      const auto p = estimate_progress(solver.time(), spec.stop.max_time, options.expected_end,
                                       wall_per_sim_s);
      spdlog::info(
          "t = {:.3f} s ({:4.1f}% {}) | {:.3g} steps/s, {:.3g} sphere-steps/s | "
          "{} clumps, {} contacts | elapsed {}, {}{} left | {}",
          solver.time(), p.percent, p.basis, rate, rate * solver.sphere_count(),
          solver.clump_count(), c.particle, duration_text(wall), p.at_most ? "at most " : "about ",
          duration_text(p.wall_left),
          rest_outlook(spec.stop, stop.phase(), solver.time(), stop.rest_since(), mean_ke,
                       wall_per_sim_s));
      last_progress = wall;
      steps_at_progress = solver.steps();
    }
  }
  if (!released) writer.write_state("/release", solver);
  if (spec.output.snapshot_interval > 0) writer.write_snapshot(solver);

  sum.stop_reason = reason;
  sum.end_time = solver.time();
  sum.steps = solver.steps();
  sum.inserted = inserter.inserted() + static_cast<int>(spec.particles.size());
  sum.neighbor_rebuilds = solver.neighbor_rebuilds();
  sum.wall_time = elapsed();
  if (sum.inserted < sum.requested)
    spdlog::warn("only {} of {} particles found room", sum.inserted, sum.requested);
  writer.finish(solver, series, sum, start_utc, utc_now());
  // Every run's heap opens in ParaView, snapshots or not: the final state's index.
  std::vector<Vec3> walls_now;
  for (int k = 0; k < static_cast<int>(spec.walls.size()); ++k)
    walls_now.push_back(solver.wall_displacement(k));
  io::write_xdmf(
      out_dir / "final.xdmf", sum.result_file.filename().string(), spec,
      std::vector<io::XdmfFrame>{{"/final", sum.end_time, solver.sphere_count(), walls_now}});
  if (writer.snapshot_count() > 0)
    io::write_xdmf(out_dir / "snapshots.xdmf", sum.result_file.filename().string(), spec,
                   writer.snapshot_times(), writer.snapshot_spheres(),
                   writer.snapshot_wall_displacements());
  spdlog::info(
      "done (100%): {} at t = {:.3f} s (max_time {:.3f} s) after {} steps in {} "
      "({:.3g} sphere-steps/s)",
      sum.stop_reason, sum.end_time, spec.stop.max_time, sum.steps, duration_text(sum.wall_time),
      sum.steps > 0 ? sum.steps * double(solver.sphere_count()) / sum.wall_time : 0.0);
  return sum;
}

}  // namespace repose
