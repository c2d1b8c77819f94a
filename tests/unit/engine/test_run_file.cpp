// The run file: a valid file resolves, and every kind of bad input is an InputError that names
// the file and the field.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "repose/error.hpp"
#include "repose/io/run_file.hpp"
#include "support/scratch_path.hpp"

using namespace repose;
using nlohmann::json;

namespace {

json base_run() {
  std::ifstream in(std::string(REPOSE_TEST_DATA) + "/runs/small_cylinder.json");
  std::stringstream ss;
  ss << in.rdbuf();
  return json::parse(ss.str());
}

// Parses j and returns the InputError's field ("" if it parsed).
std::string error_field(const json& j, std::string* message = nullptr) {
  try {
    parse_run(j, "bad.json");
  } catch (const InputError& e) {
    CHECK(e.file() == "bad.json");
    if (message) *message = e.what();
    return e.field();
  }
  return "";
}

}  // namespace

TEST_CASE("a valid run file resolves materials, templates, walls and the step", "[engine][input]") {
  const SimulationSpec s = parse_run(base_run(), "ok.json");
  CHECK(s.templates.size() == 2);
  CHECK(s.walls.size() == 2);
  CHECK(s.walls[1].motion.velocity.z() == 0.1);
  CHECK(s.insertions[0].count == 300);
  // Rayleigh time of the smallest sphere (3 mm) at G * 0.01.
  const double tr = M_PI * 0.003 * std::sqrt(1180 / (1.37e8 * 0.01)) / (0.1631 * 0.4 + 0.8766);
  CHECK(s.rayleigh_time == Approx(tr).epsilon(1e-12));
  CHECK(s.time_step == Approx(0.2 * tr).epsilon(1e-12));
  CHECK(s.stop.clear_walls == std::vector<int>{1});
  // The pair template's mass is that of the union of its two spheres, not their sum.
  const double r = 0.003, d = 0.004;
  const double lens = M_PI * (4 * r + d) * (2 * r - d) * (2 * r - d) / 12;
  CHECK(s.templates[0].mass ==
        Approx(1180 * (2 * 4.0 / 3.0 * M_PI * r * r * r - lens)).epsilon(1e-3));
}

TEST_CASE("bad run files name the file and the field", "[engine][input]") {
  json j;
  std::string msg;

  j = base_run();
  j["templates"][0]["spheres"][1][3] = 0.0;
  CHECK(error_field(j, &msg) == "templates[0].spheres[1]");
  CHECK_THAT(msg, Catch::Contains("radius must be > 0"));

  j = base_run();
  j["materials"]["corn"]["poisson_ratio"] = 0.5;
  CHECK(error_field(j) == "materials.corn.poisson_ratio");

  j = base_run();
  j["interactions"][1]["restitution"] = 1.2;
  CHECK(error_field(j) == "interactions[1].restitution");

  j = base_run();
  j["interactions"][0]["restitution"] = 0.0;
  CHECK(error_field(j) == "interactions[0].restitution");

  j = base_run();
  j["time"] = {{"step_fraction", 0.8}};
  CHECK(error_field(j, &msg) == "time.step_fraction");
  CHECK_THAT(msg, Catch::Contains("Rayleigh"));

  j = base_run();
  j["time"] = {{"step", 1e-3}};
  CHECK(error_field(j) == "time.step");

  j = base_run();
  j["walls"][0]["raduis"] = 1;  // misspelt keys are errors, not ignored
  CHECK(error_field(j, &msg) == "walls[0].raduis");
  CHECK_THAT(msg, Catch::Contains("unknown key"));

  j = base_run();
  j["stop"].erase("max_time");
  CHECK(error_field(j) == "stop.max_time");

  j = base_run();
  j["walls"][1]["radius"] = "wide";
  CHECK(error_field(j) == "walls[1].radius");

  j = base_run();
  j["insertions"][0]["mix"] = {{"kernel", 1}};
  CHECK(error_field(j) == "insertions[0].mix.kernel");

  j = base_run();
  j["walls"][0]["material"] = "steel";
  CHECK(error_field(j) == "walls[0].material");

  j = base_run();
  j["rolling_model"] = "type_b";
  CHECK(error_field(j) == "rolling_model");

  j = base_run();
  j["stop"]["clear_walls"] = {"bottom"};
  CHECK(error_field(j, &msg) == "stop.clear_walls[0]");
  CHECK_THAT(msg, Catch::Contains("never moves"));

  // Walls that leave no room: a second floor above the insertion region.
  j = base_run();
  j["walls"].push_back({{"name", "lid"},
                        {"type", "plane"},
                        {"material", "aluminium"},
                        {"point", {0, 0, 0.005}},
                        {"normal", {0, 0, -1}}});
  CHECK(error_field(j, &msg) == "insertions[0].region");
  CHECK_THAT(msg, Catch::Contains("no room"));

  j = base_run();
  j["insertions"][0]["region"]["radius"] = 0.002;  // smaller than one clump
  CHECK(error_field(j) == "insertions[0].region");

  j = base_run();
  j.erase("insertions");
  CHECK(error_field(j) == "particles");
}

TEST_CASE("integers that would wrap, and counts that make no sense, name the field",
          "[engine][input]") {
  struct Case {
    const char* key;
    json value;
    std::string field;
  };
  const std::vector<Case> cases{
      // 2^32 + 1 was read as 1 clump, batch, thread.
      {"count", 4294967297LL, "insertions[0].count"},
      {"batches", 4294967297LL, "insertions[0].batches"},
      {"batches", 301, "insertions[0].batches"},  // more batches than clumps
      {"attempts_per_particle", -5, "insertions[0].attempts_per_particle"},
      {"attempts_per_particle", 0, "insertions[0].attempts_per_particle"},
      {"count", 18446744073709551615ULL, "insertions[0].count"},  // read as -1 by get<long>
      {"count", 20000000, "insertions[0].count"},                 // beyond kMaxClumpCount
  };
  for (const auto& c : cases) {
    INFO(c.key << " = " << c.value.dump());
    json j = base_run();
    j["insertions"][0][c.key] = c.value;
    std::string msg;
    CHECK(error_field(j, &msg) == c.field);
    CHECK_THAT(msg, Catch::Contains("must be an integer in"));
  }
  for (const json& threads : {json(4294967297LL), json(0), json(-3), json(257)}) {
    INFO("threads = " << threads.dump());
    json j = base_run();
    j["threads"] = threads;
    CHECK(error_field(j) == "threads");
  }
  json j = base_run();
  j["seed"] = 18446744073709551615ULL;
  CHECK(error_field(j) == "seed");
}

TEST_CASE("a number beyond a double names its field, a directory is refused as one",
          "[engine][input]") {
  std::stringstream ss;
  ss << std::ifstream(std::string(REPOSE_TEST_DATA) + "/runs/small_cylinder.json").rdbuf();
  const std::string text = ss.str();
  struct Case {
    std::string from, to, field;
  };
  for (const Case& c : {Case{"\"max_time\": 3.0", "\"max_time\": 1e999", "stop.max_time"},
                        Case{"\"velocity\": [0, 0, -0.5]", "\"velocity\": [0, 0, -1e999]",
                             "insertions[0].velocity[2]"},
                        Case{"\"count\": 300", "\"count\": 1e400", "insertions[0].count"}}) {
    INFO(c.to);
    std::string t = text;
    REQUIRE(t.find(c.from) != std::string::npos);
    t.replace(t.find(c.from), c.from.size(), c.to);
    const std::string path = support::scratch_path("run_1e999.json").string();
    std::ofstream(path) << t;
    try {
      load_run_file(path);
      FAIL("accepted");
    } catch (const InputError& e) {
      CHECK(e.file() == path);
      CHECK(e.field() == c.field);
      CHECK_THAT(std::string(e.what()), Catch::Contains("out of range"));
    }
  }
  const auto dir = support::scratch_path("run_dir");
  std::filesystem::create_directories(dir);
  try {
    load_run_file(dir);
    FAIL("accepted");
  } catch (const InputError& e) {
    CHECK(e.file() == dir.string());
    CHECK_THAT(std::string(e.what()), Catch::Contains("is a directory"));
  }
}

TEST_CASE("malformed JSON and missing files name the file", "[engine][input]") {
  const std::string path = support::scratch_path("malformed_run.json").string();
  {
    std::ofstream out(path);
    out << "{\"name\": \"x\", \"seed\": }";
  }
  try {
    load_run_file(path);
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.file() == path);
    CHECK_THAT(std::string(e.what()), Catch::Contains("malformed JSON"));
  }
  CHECK_THROWS_AS(load_run_file("/nonexistent/run.json"), InputError);
}
