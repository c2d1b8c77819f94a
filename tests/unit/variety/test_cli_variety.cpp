// `repose variety new` and the volume-scale warning of `repose variety check`, as a user runs
// them on a copy of Longdan No. 5.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "repose/audit/audit.hpp"
#include "support/cli_workdir.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const fs::path kData = fs::path(REPOSE_SOURCE_DIR) / "data";

// data/ with Longdan No. 5 as its only variety, so that materials.json sits where a variety
// folder expects it (DIR/../../materials.json).
fs::path copy_data(const cli::Workdir& w) {
  const fs::path root = w.path("data");
  fs::create_directories(root / "varieties");
  fs::copy_file(kData / "materials.json", root / "materials.json");
  fs::copy(kData / "varieties" / "longdan5", root / "varieties" / "longdan5",
           fs::copy_options::recursive);
  return root;
}

json read_json(const fs::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

void write_json(const fs::path& p, const json& j) {
  std::ofstream(p) << j.dump(2) << "\n";
}

}  // namespace

TEST_CASE("repose variety new copies what can be kept and leaves out what cannot",
          "[variety][cli]") {
  cli::Workdir w("variety_new");
  const fs::path root = copy_data(w);
  const fs::path src = root / "varieties" / "longdan5", dst = root / "varieties" / "zhengdan958";
  const auto r = w.repose("variety new " + dst.string() + " --from " + src.string());
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("TODO measured.csv") != std::string::npos);
  CHECK(r.out.find("TODO volume_scale") != std::string::npos);

  const json v = read_json(dst / "variety.json");
  CHECK(v["name"] == "zhengdan958");
  CHECK(!v.contains("volume_scale"));
  CHECK(v["shapes"] == "shapes_10.json");
  CHECK(v["mix"] == read_json(src / "variety.json")["mix"]);
  // The shapes the runs use and the specs they were built from, byte for byte.
  CHECK(repose::audit::sha256_file(dst / "shapes_10.json") ==
        repose::audit::sha256_file(src / "shapes_10.json"));
  CHECK(fs::exists(dst / "shape_spec_10.json"));
  // No measurement of Longdan No. 5 is carried over: the new variety fails its check until
  // its own data are in.
  std::ifstream m(dst / "measured.csv");
  std::string header, row;
  std::getline(m, header);
  CHECK(header == "container,observable,replicate,value,unit");
  CHECK(!std::getline(m, row));
  const auto check = w.repose("variety check " + dst.string());
  CHECK(check.exit_code == 2);
  CHECK(check.err.find("measured.csv") != std::string::npos);
  // No temporary folder is left beside it.
  for (const auto& e : fs::directory_iterator(root / "varieties"))
    CHECK(e.path().filename().string().front() != '.');

  // It refuses to overwrite, and a name the workflow could not use.
  const auto again = w.repose("variety new " + dst.string() + " --from " + src.string());
  CHECK(again.exit_code == 2);
  CHECK(again.err.find("already exists") != std::string::npos);
  const auto bad = w.repose("variety new '" + (root / "varieties" / "a b").string() + "' --from " +
                            src.string());
  CHECK(bad.exit_code == 2);
  CHECK(!fs::exists(root / "varieties" / "a b"));
  const auto nosrc = w.repose("variety new " + (root / "varieties" / "x").string() + " --from " +
                              (root / "varieties" / "none").string());
  CHECK(nosrc.exit_code == 2);
  CHECK(!fs::exists(root / "varieties" / "x"));
}

TEST_CASE("repose variety check warns when volume_scale belongs to another shapes file",
          "[variety][cli]") {
  cli::Workdir w("variety_scale");
  const fs::path root = copy_data(w);
  const fs::path dir = root / "varieties" / "longdan5";
  const std::string check = "variety check " + dir.string();

  // As shipped: the scales name the SHA-256 of shapes_10.json, no warning.
  auto r = w.repose(check);
  REQUIRE(r.exit_code == 0);
  CHECK(r.err.find("warning") == std::string::npos);

  // The shapes rebuilt (here: one sphere's radius changed): warned, naming the field.
  json shapes = read_json(dir / "shapes_10.json");
  auto& radius = shapes["templates"][0]["spheres"][0][3];  // spheres are [x, y, z, r]
  radius = radius.get<double>() * 1.05;
  write_json(dir / "shapes_10.json", shapes);
  r = w.repose(check);
  CHECK(r.exit_code == 0);
  CHECK(r.err.find("warning") != std::string::npos);
  CHECK(r.err.find("volume_scale.shapes_sha256") != std::string::npos);
  CHECK(r.err.find("redo the fill-height calibration") != std::string::npos);

  // Scales that name no shapes file at all: warned too.
  json v = read_json(dir / "variety.json");
  v["volume_scale"].erase("shapes_sha256");
  write_json(dir / "variety.json", v);
  r = w.repose(check);
  CHECK(r.exit_code == 0);
  CHECK(r.err.find("'volume_scale.shapes_sha256' missing") != std::string::npos);

  // No volume_scale: nothing to warn about.
  v.erase("volume_scale");
  write_json(dir / "variety.json", v);
  r = w.repose(check);
  CHECK(r.exit_code == 0);
  CHECK(r.err.find("warning") == std::string::npos);
}
