// repose bench RUN.json [--threads N] [--dump FILE] [--state FILE]: steps a run file's particles
// (explicit ones and its insertions) with no output at all and times only the stepping, for
// comparisons against other engines (tests/bench/vs_liggghts.sh, vs_liggghts_cylinder.sh). Prints
// one "key value" per line.
#include <fmt/core.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "command.hpp"
#include "command_line.hpp"
#include "insertion/inserter.hpp"
#include "repose/error.hpp"
#include "repose/input_limits.hpp"
#include "repose/io/run_file.hpp"
#include "repose/solver/solver.hpp"

namespace {

constexpr const char* kAbout =
    "Runs the particles listed in RUN.json and its insertions (stop rules other than max_time\n"
    "are ignored) for round(max_time / step) steps, without writing anything, and prints the\n"
    "wall time of the stepping (insertions included) alone, sphere-steps per second (spheres at\n"
    "the end), and the final state's mean sphere centre height, sphere-sphere contacts,\n"
    "neighbour-list rebuilds and a position checksum. --dump FILE writes the final spheres as\n"
    "'x y z r' lines; --state FILE the final clumps as a run file's \"particles\" array (all\n"
    "digits), to start another run from this state.\n";

int bench(const std::vector<std::string>& args) {
  repose::app::CommandLine opt("repose bench", kAbout);
  opt.positional("RUN.json", "the run file");
  opt.option("threads", "N", "OpenMP threads (default: the run file's)");
  opt.option("dump", "FILE", "write the final spheres as 'x y z r' lines");
  opt.option("state", "FILE", "write the final clumps as a run file's \"particles\" array");
  if (const auto rc = opt.parse(args)) return *rc;
  const auto threads = opt.get("threads");
  const long long thread_count =
      threads ? repose::app::parse_integer(*threads, "--threads", 1, repose::kMaxThreads) : 0;
  repose::SimulationSpec spec = repose::load_run_file(opt.required("RUN.json"));
  if (threads) spec.threads = static_cast<int>(thread_count);
  repose::Solver solver(spec);
  // Insertions as `repose simulate` makes them (same seed, same times), when the file has any.
  std::unique_ptr<repose::Inserter> inserter;
  if (!spec.insertions.empty()) inserter = std::make_unique<repose::Inserter>(spec, spec.seed);
  const long steps = std::lround(spec.stop.max_time / spec.time_step);
  const auto t0 = std::chrono::steady_clock::now();
  if (inserter) inserter->insert_due(solver, 0.0);
  for (long k = 0; k < steps; ++k) {
    solver.step();
    if (inserter) inserter->insert_due(solver, solver.time());
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const int ns = solver.sphere_count();
  double zsum = 0, xyz_sum = 0;
  for (int k = 0; k < ns; ++k) {
    zsum += solver.sphere_position(k).z();
    xyz_sum += solver.sphere_position(k).sum();
  }
  const auto c = solver.contacts();
  long wall_contacts = 0;
  for (long w : c.per_wall) wall_contacts += w;
  fmt::print("spheres {}\nthreads {}\nsteps {}\nwall_s {:.6f}\nsphere_steps_per_s {:.6g}\n", ns,
             spec.threads, steps, wall, steps * double(ns) / wall);
  fmt::print("mean_z {:.9g}\npair_contacts {}\nwall_contacts {}\nrebuilds {}\n",
             ns > 0 ? zsum / ns : 0.0, c.particle, wall_contacts, solver.neighbor_rebuilds());
  // All digits of a sum over the final positions: tells whether a change to the engine kept the
  // trajectory bit for bit.
  fmt::print("position_sum {:.17g}\n", xyz_sum);
  if (const auto path = opt.get("dump")) {
    std::FILE* f = std::fopen(path->c_str(), "w");
    if (!f) throw repose::InputError(*path, "--dump", "cannot be written");
    for (int k = 0; k < ns; ++k) {
      const auto p = solver.sphere_position(k);
      fmt::print(f, "{:.9g} {:.9g} {:.9g} {:.9g}\n", p.x(), p.y(), p.z(), solver.sphere_radius(k));
    }
    std::fclose(f);
  }
  if (const auto path = opt.get("state")) {
    std::FILE* f = std::fopen(path->c_str(), "w");
    if (!f) throw repose::InputError(*path, "--state", "cannot be written");
    auto v3 = [](const repose::Vec3& v) {
      return fmt::format("[{:.17g}, {:.17g}, {:.17g}]", v.x(), v.y(), v.z());
    };
    fmt::print(f, "[\n");
    for (int i = 0; i < solver.clump_count(); ++i) {
      const auto q = solver.orientation(i);
      fmt::print(f,
                 "{{\"template\": \"{}\", \"scale\": {:.17g}, \"position\": {}, "
                 "\"orientation\": [{:.17g}, {:.17g}, {:.17g}, {:.17g}], \"velocity\": {}, "
                 "\"angular_velocity\": {}}}{}\n",
                 spec.templates[solver.template_id(i)].name, solver.scale(i),
                 v3(solver.position(i)), q.w(), q.x(), q.y(), q.z(), v3(solver.velocity(i)),
                 v3(solver.angular_velocity(i)), i + 1 < solver.clump_count() ? "," : "");
    }
    fmt::print(f, "]\n");
    std::fclose(f);
  }
  return 0;
}

const repose::app::CommandRegistration reg{"bench", "time the stepping of a run file's particles",
                                           &bench};

}  // namespace
