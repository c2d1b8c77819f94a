// `repose measure` end to end: a synthetic heap written with the state-file writer, measured by
// the built command line, its JSON parsed back.
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "repose/measure/measurement.hpp"
#include "support/scratch_path.hpp"
#include "synthetic_heap.hpp"

using namespace repose::measure;
namespace fs = std::filesystem;

namespace {

fs::path scratch_dir() {
  auto dir = support::scratch_path("cli_measure_test");
  fs::create_directories(dir);
  return dir;
}

int run(const std::string& args, const fs::path& err) {
  const std::string cmd = std::string(REPOSE_BINARY) + " measure " + args + " 2> " + err.string();
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A container file carries its measurement as a "measure" block.
fs::path write_cylinder_config(const fs::path& dir) {
  const nlohmann::json j{{"name", "aluminium cylinder"},
                         {"measure",
                          {{"method", "cone"},
                           {"axis", {0.0, 0.0}},
                           {"slice_thickness", 0.02},
                           {"fill_region", {{"center", {0.0, 0.0}}, {"radius", 0.027}}}}}};
  const auto path = dir / "cylinder.json";
  std::ofstream(path) << j.dump(2);
  return path;
}

StateFileContents cone_file_contents() {
  const auto cone = synthetic::rough_cone(25, 0.045, 0.012, 8000, 7);
  auto c = single_sphere_contents(cone.centres, cone.radii, 1180);
  // Before release the kernels stood 40 mm deep in the cylinder.
  const auto bed = synthetic::cubic_bed(0.0027, -0.027, -0.027, 10, 10, 7);
  synthetic::SphereCloud inside;
  for (std::size_t i = 0; i < bed.radii.size(); ++i)
    if (std::hypot(bed.centres[i].x(), bed.centres[i].y()) <= 0.027) {
      inside.centres.push_back(bed.centres[i]);
      inside.radii.push_back(bed.radii[i]);
    }
  c.release_state = single_sphere_contents(inside.centres, inside.radii, 1180).final_state;
  return c;
}

}  // namespace

TEST_CASE("repose measure: writes the observables and the fits of a synthetic cone",
          "[measure][cli]") {
  const auto dir = scratch_dir();
  const auto h5 = dir / "cone.h5", out = dir / "measurement.json", err = dir / "err.txt";
  write_state_file(h5, cone_file_contents());
  const auto config = write_cylinder_config(dir);
  fs::remove(out);
  REQUIRE(run(h5.string() + " --config " + config.string() + " --out " + out.string(), err) == 0);
  const auto j = nlohmann::json::parse(slurp(out));

  // The command line reports what the library measures, and that is the cone's 25 degrees within
  // the roughness scatter of a 45 mm heap (~0.3 degree for the four-flank mean).
  const auto expected = measure_file(h5, read_measure_config(config));
  const auto& obs = j.at("observables");
  CHECK(obs.at("angle").at("value").get<double>() == Approx(expected.at("angle").value));
  CHECK(obs.at("angle").at("unit") == "deg");
  CHECK(std::abs(obs.at("angle").at("value").get<double>() - 25) < 1.0);
  CHECK(std::abs(obs.at("cone_angle").at("value").get<double>() - 25) < 0.5);
  for (const char* k : {"angle_x1", "angle_x2", "angle_y1", "angle_y2", "heap_height",
                        "heap_base_radius", "fill_height", "bulk_density"})
    CHECK(obs.contains(k));
  // 2 mm cells do not line up with the 5.4 mm lattice: between the tops (37.8 mm) and the
  // lattice's mean cap height, never above the tops.
  const double fill = obs.at("fill_height").at("value").get<double>();
  CHECK(fill == Approx(expected.at("fill_height").value));
  CHECK(fill <= 7 * 2 * 0.0027);
  CHECK(fill > 7 * 2 * 0.0027 - 0.0027);
  CHECK(obs.at("heap_height").at("unit") == "m");

  REQUIRE(j.at("flanks").size() == 4);
  const auto& f = j.at("flanks")[0];
  CHECK(f.at("name") == "x-");
  CHECK(f.at("fitted") == true);
  CHECK(f.at("fit_u_range").size() == 2);
  CHECK(f.at("fit_z_range").size() == 2);
  CHECK(f.at("profile").size() > 50);
  CHECK(f.at("profile")[0].size() == 2);
  CHECK(j.at("averaged").at("name") == "cone");
  CHECK(j.at("config").at("method") == "cone");
  CHECK(j.at("source").at("file") == h5.string());
}

TEST_CASE("repose measure: a missing dataset exits 2 and names it", "[measure][cli]") {
  const auto dir = scratch_dir();
  const auto h5 = dir / "broken.h5", out = dir / "broken.json", err = dir / "err.txt";
  auto c = cone_file_contents();
  c.omit = {"/final/sphere_radius"};
  write_state_file(h5, c);
  fs::remove(out);
  CHECK(run(h5.string() + " --config " + write_cylinder_config(dir).string() + " --out " +
                out.string(),
            err) == 2);
  const auto message = slurp(err);
  CHECK(message.find("/final/sphere_radius") != std::string::npos);
  CHECK(message.find(h5.string()) != std::string::npos);
  CHECK(!fs::exists(out));
}

TEST_CASE("repose measure: a flat bed exits 2 with the reason", "[measure][cli]") {
  const auto dir = scratch_dir();
  const auto h5 = dir / "flat.h5", err = dir / "err.txt";
  const auto bed = synthetic::rough_flat_bed(0.03, -0.1, 0.1, -0.1, 0.1, 4000, 3);
  write_state_file(h5, single_sphere_contents(bed.centres, bed.radii, 1180));
  const auto config = dir / "cone.json";
  std::ofstream(config) << R"({"method": "cone"})";
  CHECK(run(h5.string() + " --config " + config.string(), err) == 2);
  const auto message = slurp(err);
  CHECK(message.find("no flank") != std::string::npos);
  CHECK(message.find(h5.string()) != std::string::npos);
}

TEST_CASE(
    "repose measure --partial: a flat bed leaves out every slice angle, names each flank "
    "and why, and keeps the heights",
    "[measure][cli]") {
  const auto dir = scratch_dir();
  const auto h5 = dir / "flat.h5", out = dir / "partial.json", err = dir / "err.txt";
  const auto bed = synthetic::rough_flat_bed(0.03, -0.1, 0.1, -0.1, 0.1, 4000, 3);
  write_state_file(h5, single_sphere_contents(bed.centres, bed.radii, 1180));
  const auto config = dir / "cone.json";
  std::ofstream(config) << R"({"method": "cone"})";
  REQUIRE(run(h5.string() + " --config " + config.string() + " --partial --out " + out.string(),
              err) == 0);
  const auto j = nlohmann::json::parse(slurp(out));
  // (The azimuth average of this square bed does fall at its corners: it is kept as measured.)
  for (const char* name : {"angle", "angle_x1", "angle_x2", "angle_y1", "angle_y2"})
    CHECK(!j["observables"].contains(name));
  CHECK(j["observables"]["heap_height"]["value"].get<double>() == Approx(0.03).margin(0.006));
  std::vector<std::string> fields;
  for (const auto& u : j["unmeasured"]) {
    fields.push_back(u["field"]);
    CHECK(u["reason"].get<std::string>().find("no flank") != std::string::npos);
  }
  CHECK(fields == std::vector<std::string>{"x-", "x+", "y-", "y+"});
  // The profiles refused are kept for the figure, marked as not fitted.
  REQUIRE(j["flanks"].size() == 4);
  for (const auto& f : j["flanks"]) CHECK(f["fitted"] == false);
}
