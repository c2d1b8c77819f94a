// A whole box and a whole cylinder test at reduced count with two- and three-sphere stand-ins
// (tests/data/varieties/tiny): generation -> settle -> release -> lift -> rest, then measured the
// way the workflow measures. Seconds on one core.
#include <catch2/catch.hpp>

#include <spdlog/spdlog.h>

#include "repose/measure/measurement.hpp"
#include "repose/run/run.hpp"
#include "repose/io/run_file.hpp"
#include "repose/scenario/container.hpp"
#include "scenario_cli.hpp"

using namespace scenario_test;

namespace {

struct RunOutcome {
  repose::RunSummary summary;
  double lifted_wall_bottom = 0;  // lowest z of the lifted wall when the run stopped
};

// Prepares `container` with the tiny variety through the command line, runs it in-process.
RunOutcome run_small(const fs::path& container, const std::string& sets, const fs::path& d,
                     const std::string& lifted) {
  const auto run = d / "run.json";
  const auto r =
      repose_cli(prepare_args(kTiny, container, run,
                              "--materials " + (kData / "materials.json").string() + " " + sets),
                 d);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto spec = repose::load_run_file(run);
  spdlog::set_level(spdlog::level::warn);
  RunOutcome o;
  o.summary = repose::run_simulation(spec, d / "out");
  for (const auto& w : spec.walls)
    if (w.name == lifted)
      o.lifted_wall_bottom = w.lowest_z(w.motion.displacement(o.summary.end_time));
  return o;
}

}  // namespace

TEST_CASE("small box test: the baffle clears the slope, part of the fill is discharged",
          "[scenario][run]") {
  const auto d = scratch("small_box");
  const auto o = run_small(kBox,
                           "--set insertions.0.count=300 --set insertions.0.batches=10 "
                           "--set stop.max_time=5",
                           d, "baffle");
  const auto c = repose::scenario::load_container(kBox);
  const auto h5 = o.summary.result_file;
  CHECK(o.summary.stop_reason == "at_rest");
  CHECK(o.summary.inserted == 300);
  const auto m = repose::measure::measure_file(h5, c.measure_config);
  const double angle = m.at("angle").value, height = m.at("heap_height").value;
  INFO("angle " << angle << " deg, heap " << height << " m, end " << o.summary.end_time << " s");
  CHECK(angle > 10);
  CHECK(angle < 45);
  // The run stopped only once the baffle's lower edge was above every kernel.
  CHECK(o.lifted_wall_bottom > height);
  // Kernels ran out under the baffle: a real slope, not a wall of kernels left standing, and
  // not a bed spread flat over both halves.
  const double discharged = m.at("discharged_fraction").value;
  CHECK(discharged > 0.1);
  CHECK(discharged < 0.5);
  // Before release the kernels stood behind the baffle at a plausible packing.
  const double rho_b = m.at("bulk_density").value;
  CHECK(rho_b > 400);
  CHECK(rho_b < 900);
}

TEST_CASE("small cylinder test: the cylinder rises off a cone", "[scenario][run]") {
  const auto d = scratch("small_cylinder");
  const auto o = run_small(kCylinder,
                           "--set insertions.0.count=250 --set insertions.0.batches=10 "
                           "--set stop.max_time=5",
                           d, "cylinder");
  const auto c = repose::scenario::load_container(kCylinder);
  const auto h5 = o.summary.result_file;
  CHECK(o.summary.stop_reason == "at_rest");
  const auto m = repose::measure::measure_file(h5, c.measure_config);
  const double angle = m.at("angle").value, cone = m.at("cone_angle").value;
  const double height = m.at("heap_height").value, base = m.at("heap_base_radius").value;
  INFO("angle " << angle << ", cone " << cone << " deg, heap " << height << " m, base " << base);
  CHECK(angle > 10);
  CHECK(angle < 45);
  CHECK(cone > 10);
  CHECK(cone < 45);
  CHECK(o.lifted_wall_bottom > height);
  // The kernels spread beyond the cylinder's radius: the heap is a cone, not a standing column.
  CHECK(base > 0.027 * 1.2);
  CHECK(height < m.at("fill_height").value);
}
