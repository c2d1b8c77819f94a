// `repose simulate` as a user runs it: output files, reproducibility, bad input, interruption.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include <H5Cpp.h>

#include "repose/measure/state_file.hpp"
#include "support/mini_xml.hpp"
#include "support/scratch_path.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json small_run(double max_time) {
  std::ifstream in(std::string(REPOSE_TEST_DATA) + "/runs/small_cylinder.json");
  std::stringstream ss;
  ss << in.rdbuf();
  json j = json::parse(ss.str());
  j["stop"]["max_time"] = max_time;
  j["insertions"][0]["count"] = 120;
  return j;
}

fs::path write_run(const fs::path& dir, const json& j) {
  fs::create_directories(dir);
  const fs::path p = dir / "run.json";
  std::ofstream(p) << j.dump(2);
  return p;
}

int run_cli(const std::string& args, std::string* err = nullptr) {
  const std::string log = support::scratch_path("cli_test.log").string();
  const int rc =
      std::system((std::string(REPOSE_BINARY) + " simulate " + args + " 2>" + log).c_str());
  if (err) {
    std::ifstream in(log);
    std::stringstream ss;
    ss << in.rdbuf();
    *err = ss.str();
  }
  return WEXITSTATUS(rc);
}

}  // namespace

TEST_CASE("simulate writes a result file, the same seed gives the same heap", "[engine][cli]") {
  const fs::path dir = support::scratch_path("sim_cli");
  fs::remove_all(dir);
  const auto run = write_run(dir, small_run(0.4));
  REQUIRE(run_cli(run.string() + " --out " + (dir / "a").string()) == 0);
  REQUIRE(run_cli(run.string() + " --out " + (dir / "b").string()) == 0);
  CHECK(fs::exists(dir / "a" / "snapshots.xdmf"));
  CHECK(fs::exists(dir / "a" / "final.xdmf"));
  const auto a = repose::measure::read_state(dir / "a" / "result.h5", "final");
  const auto b = repose::measure::read_state(dir / "b" / "result.h5", "final");
  REQUIRE(a.clump_count() == 120);
  CHECK(a.sphere_position == b.sphere_position);
  // Another seed gives another heap.
  json other = small_run(0.4);
  other["seed"] = 43;
  const auto run2 = write_run(dir / "seed43", other);
  REQUIRE(run_cli(run2.string() + " --out " + (dir / "c").string()) == 0);
  const auto c = repose::measure::read_state(dir / "c" / "result.h5", "final");
  CHECK(c.sphere_position != a.sphere_position);
  fs::remove_all(dir);
}

TEST_CASE("simulate: bad input exits 2 naming file and field, and writes nothing",
          "[engine][cli]") {
  const fs::path dir = support::scratch_path("sim_bad");
  fs::remove_all(dir);
  json j = small_run(0.4);
  j["materials"]["corn"]["shear_modulus"] = -1;
  const auto run = write_run(dir, j);
  std::string err;
  CHECK(run_cli(run.string() + " --out " + (dir / "out").string(), &err) == 2);
  CHECK_THAT(err, Catch::Contains(run.string()) && Catch::Contains("materials.corn.shear_modulus"));
  CHECK_FALSE(fs::exists(dir / "out"));
  CHECK(run_cli(run.string() + " --out " + (dir / "out").string() + " --threads 0", &err) == 2);
  CHECK(run_cli(run.string(), &err) == 2);  // no --out
  CHECK_THAT(err, Catch::Contains("--out"));
  // --threads that a cast to int would wrap.
  const auto ok = write_run(dir / "ok", small_run(0.4));
  CHECK(run_cli(ok.string() + " --out " + (dir / "out").string() + " --threads 4294967297", &err) ==
        2);
  CHECK_THAT(err, Catch::Contains("--threads"));
  // A count that would wrap to 1 clump, attempts that would make an empty heap.
  for (const auto& [key, value] :
       {std::pair{"count", json(4294967297LL)}, std::pair{"attempts_per_particle", json(-5)}}) {
    json k = small_run(0.4);
    k["insertions"][0][key] = value;
    const auto bad = write_run(dir / key, k);
    CHECK(run_cli(bad.string() + " --out " + (dir / "out").string(), &err) == 2);
    CHECK_THAT(
        err, Catch::Contains(bad.string()) && Catch::Contains(std::string("insertions[0].") + key));
  }
  // 1e999 cannot be held by json: written as text, it exits 2 naming the field, not nlohmann's
  // raw out_of_range (exit 1).
  std::string text = small_run(0.4).dump(2);
  const std::string from = "\"max_time\": 0.4";
  REQUIRE(text.find(from) != std::string::npos);
  text.replace(text.find(from), from.size(), "\"max_time\": 1e999");
  fs::create_directories(dir / "huge");
  std::ofstream(dir / "huge" / "run.json") << text;
  CHECK(run_cli((dir / "huge" / "run.json").string() + " --out " + (dir / "out").string(), &err) ==
        2);
  CHECK_THAT(err, Catch::Contains((dir / "huge" / "run.json").string()) &&
                      Catch::Contains("field 'stop.max_time'"));
  CHECK_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

TEST_CASE("an interrupted simulation leaves no result file", "[engine][cli]") {
  const fs::path dir = support::scratch_path("sim_kill");
  fs::remove_all(dir);
  json j = small_run(100.0);
  j["stop"]["rest_kinetic_energy"] = 0;  // no rest stop: the run lasts until it is interrupted
  const auto run = write_run(dir, j);
  const fs::path out = dir / "out";
  for (int sig : {SIGTERM, SIGKILL}) {
    INFO("signal " << sig);
    const pid_t pid = fork();
    if (pid == 0) {
      execl(REPOSE_BINARY, REPOSE_BINARY, "simulate", run.c_str(), "--out", out.c_str(), "--log",
            "warn", static_cast<char*>(nullptr));
      _exit(127);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    kill(pid, sig);
    int status = 0;
    waitpid(pid, &status, 0);
    CHECK_FALSE(fs::exists(out / "result.h5"));
    if (sig == SIGTERM) {
      CHECK(WIFEXITED(status));
      CHECK(WEXITSTATUS(status) == 130);
      // A clean interruption also removes the temporary file.
      int left = 0;
      for (auto& e : fs::directory_iterator(out)) left += e.path().filename().string()[0] == '.';
      CHECK(left == 0);
    }
  }
  fs::remove_all(dir);
}

TEST_CASE("a run removes the temporaries a killed run of its folder left, not a live one's",
          "[engine][cli]") {
  const fs::path dir = support::scratch_path("sim_stale");
  fs::remove_all(dir);
  const auto run = write_run(dir, small_run(0.4));
  const fs::path out = dir / "out";
  fs::create_directories(out);
  const std::string live = std::to_string(::getpid());
  for (const std::string& name :
       {std::string(".result.h5.tmp.999999999"), std::string(".snapshots.xdmf.tmp.999999999"),
        ".result.h5.tmp." + live})
    std::ofstream(out / name) << "half";
  std::string err;
  REQUIRE(run_cli(run.string() + " --out " + out.string(), &err) == 0);
  CHECK_FALSE(fs::exists(out / ".result.h5.tmp.999999999"));
  CHECK_FALSE(fs::exists(out / ".snapshots.xdmf.tmp.999999999"));
  CHECK(fs::exists(out / (".result.h5.tmp." + live)));  // this test's own: still running
  CHECK_THAT(err,
             Catch::Contains(".result.h5.tmp.999999999") && Catch::Contains("no longer running"));
  CHECK(fs::exists(out / "result.h5"));
  fs::remove_all(dir);
}

TEST_CASE("the XDMF indexes point at state datasets that exist with their dimensions",
          "[engine][cli]") {
  const fs::path dir = support::scratch_path("sim_xdmf");
  fs::remove_all(dir);
  json j = small_run(0.3);
  j["output"]["snapshot_interval"] = 0.1;
  const auto run = write_run(dir, j);
  REQUIRE(run_cli(run.string() + " --out " + (dir / "out").string()) == 0);
  // Both indexes: of the snapshots, and of the final state that every run writes.
  const auto check_index = [&](const std::string& index) {
    INFO(index);
    std::ifstream in(dir / "out" / index);
    std::stringstream ss;
    ss << in.rdbuf();
    const auto doc = support::parse_xml(ss.str());
    const auto grids = doc->first("Xdmf")->first("Domain")->all("Grid");
    REQUIRE(grids.size() == 2);  // spheres, walls
    H5::Exception::dontPrint();
    H5::H5File h5((dir / "out" / "result.h5").string(), H5F_ACC_RDONLY);
    const std::string key = "result.h5:/";
    int steps = 0, items = 0;
    for (const auto* step : grids[0]->all("Grid")) {
      const auto* topo = step->first("Topology");
      const std::string ref = topo->first("DataItem")->text;  // .../snapshots/<i>/sphere_vertex
      const std::string group = ref.substr(key.size(), ref.rfind('/') - key.size());
      const auto state = repose::measure::read_state(dir / "out" / "result.h5", group);
      const int m = static_cast<int>(state.sphere_count());
      CHECK(std::stoi(topo->get("NumberOfElements")) == m);
      // Every HDF item of the step: the dataset exists with the item's dimensions.
      std::vector<const support::XmlNode*> data{topo->first("DataItem"),
                                                step->first("Geometry")->first("DataItem")};
      for (const auto* a : step->all("Attribute")) data.push_back(a->first("DataItem"));
      for (const auto* d : data) {
        INFO(d->text);
        REQUIRE(d->text.rfind(key, 0) == 0);
        H5::DataSet ds = h5.openDataSet(d->text.substr(key.size() - 1));
        H5::DataSpace space = ds.getSpace();
        std::vector<hsize_t> dims(space.getSimpleExtentNdims());
        space.getSimpleExtentDims(dims.data());
        std::string text;
        for (size_t k = 0; k < dims.size(); ++k) text += (k ? " " : "") + std::to_string(dims[k]);
        if (d == topo->first("DataItem")) {
          CHECK(d->get("Dimensions") == std::to_string(m));  // 0..M-1
          std::vector<int> v(m);
          ds.read(v.data(), H5::PredType::NATIVE_INT);
          for (int k = 0; k < m; ++k) CHECK(v[k] == k);
        }
        CHECK(d->get("Dimensions") == text);
        CHECK(std::stoi(text) == m);
        ++items;
      }
      ++steps;
    }
    CHECK(items == 8 * steps);
    CHECK(grids[1]->all("Grid").size() == static_cast<size_t>(steps));
    return steps;
  };
  CHECK(check_index("snapshots.xdmf") >= 3);  // t = 0, 0.1, 0.2 and the final state
  CHECK(check_index("final.xdmf") == 1);
  fs::remove_all(dir);
}
