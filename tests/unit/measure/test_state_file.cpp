#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>

#include <unistd.h>

#include "repose/error.hpp"
#include "repose/measure/state_file.hpp"

using namespace repose;
using namespace repose::measure;
namespace fs = std::filesystem;

namespace {

// One folder per process: CTest runs the cases of this file side by side, and the round trip
// checks that its folder holds no temporary name, which another case's write may be using.
fs::path scratch(const std::string& name) {
  struct Folder {  // removed when the process ends
    fs::path path =
        fs::temp_directory_path() / ("repose_state_file_test_" + std::to_string(::getpid()));
    Folder() { fs::create_directories(path); }
    ~Folder() { fs::remove_all(path); }
  };
  static const Folder folder;
  return folder.path / name;
}

StateFileContents two_spheres() {
  auto c = single_sphere_contents({Vec3(0.01, 0.02, 0.003), Vec3(-0.01, 0.0, 0.005)},
                                  {0.003, 0.005}, 1180);
  c.final_state.time = 1.25;
  ParticleState release = c.final_state;
  release.sphere_position[0].z() = 0.05;
  release.position[0].z() = 0.05;
  c.release_state = release;
  return c;
}

void write_without(const fs::path& file, const std::string& name) {
  auto c = two_spheres();
  c.omit = {name};
  write_state_file(file, c);
}

}  // namespace

TEST_CASE("state file: what is written is read back, masses scale with the cube", "[measure]") {
  const auto path = scratch("round_trip.h5");
  write_state_file(path, two_spheres());
  const auto s = read_state(path, "final");
  REQUIRE(s.sphere_count() == 2);
  REQUIRE(s.clump_count() == 2);
  CHECK(s.sphere_position[1].isApprox(Vec3(-0.01, 0.0, 0.005)));
  CHECK(s.sphere_radius[1] == 0.005);
  CHECK(s.sphere_clump[1] == 1);
  CHECK(s.template_id[0] == 0);
  CHECK(s.scale[0] == Approx(0.75));
  CHECK(s.time == 1.25);
  REQUIRE(s.template_mass.size() == 1);
  // A single-sphere clump of radius r weighs rho 4/3 pi r^3 whatever the template's own size.
  CHECK(s.clump_mass(1) == Approx(1180 * 4.0 / 3.0 * M_PI * 0.005 * 0.005 * 0.005).epsilon(1e-12));
  CHECK(s.clump_mass(0) / s.clump_mass(1) == Approx(27.0 / 125.0).epsilon(1e-12));
  const auto r = read_state(path, "release");
  CHECK(r.sphere_position[0].z() == 0.05);
  // No file is left under a temporary name.
  for (auto& e : fs::directory_iterator(path.parent_path()))
    CHECK(e.path().filename().string().find(".tmp.") == std::string::npos);
}

TEST_CASE("state file: a missing dataset or group is named with the file", "[measure]") {
  const auto path = scratch("missing.h5");
  for (const std::string name :
       {"/final/sphere_radius", "/final/sphere_position", "/final/sphere_clump", "/final/position",
        "/final/template", "/final/scale"}) {
    write_without(path, name);
    try {
      read_state(path, "final");
      FAIL("no error for missing " << name);
    } catch (const InputError& e) {
      CHECK(e.field() == name);
      CHECK(e.file() == path.string());
      CHECK(std::string(e.what()).find("missing") != std::string::npos);
    }
  }
  write_without(path, "/release");
  CHECK_THROWS_WITH(read_state(path, "release"), Catch::Contains("'/release'"));
  write_without(path, "/templates/0");
  CHECK_THROWS_WITH(read_state(path, "final"), Catch::Contains("/templates/0"));
  CHECK_THROWS_WITH(read_state(scratch("nonexistent.h5"), "final"),
                    Catch::Contains("does not exist"));
}

TEST_CASE("state file: inconsistent shapes and indices are refused", "[measure]") {
  const auto path = scratch("bad.h5");
  auto c = two_spheres();
  c.final_state.sphere_clump[1] = 5;
  write_state_file(path, c);
  CHECK_THROWS_WITH(read_state(path, "final"),
                    Catch::Contains("'/final/sphere_clump'") && Catch::Contains("out of range"));
  c = two_spheres();
  c.final_state.sphere_radius.push_back(0.004);  // three radii for two positions
  write_state_file(path, c);
  CHECK_THROWS_WITH(read_state(path, "final"),
                    Catch::Contains("'/final/sphere_position'") && Catch::Contains("wrong shape"));
}
