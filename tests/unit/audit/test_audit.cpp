// repose audit: SHA-256 against known digests, the canonical JSON against Python's, and a small
// manifest tree in which one intermediate file is changed, one artefact deleted, one input
// changed and one file untracked; a manifest edited, rewritten with its artefact, malformed or
// older than the hash chain; and the blast radius of each.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "repose/audit/audit.hpp"
#include "repose/error.hpp"

namespace fs = std::filesystem;
using repose::audit::Kind;

namespace {

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

// Writes artefact `rel` under root with `text` and its manifest naming `inputs` (paths relative
// to root), hashed as they are now, as workflow/scripts/repose_workflow/provenance.py does: with
// its digest and each input's manifest hash (schema /2), or neither (/1, before the hash chain).
void make_artefact(const fs::path& root, const std::string& rel, const std::string& text,
                   const std::vector<std::string>& inputs, bool chained = true) {
  write(root / rel, text);
  nlohmann::json in = nlohmann::json::array();
  for (const auto& i : inputs) {
    nlohmann::json e = {{"path", i}, {"sha256", repose::audit::sha256_file(root / i)}};
    if (chained && fs::exists(root / (i + ".manifest.json")))
      e["manifest_sha256"] = repose::audit::sha256_file(root / (i + ".manifest.json"));
    in.push_back(e);
  }
  nlohmann::json m = {{"schema", chained ? "repose.manifest/2" : "repose.manifest/1"},
                      {"artefact", fs::path(rel).filename().string()},
                      {"sha256", repose::audit::sha256_file(root / rel)},
                      {"params", {{"mu_s", 0.3}, {"replicates", 2}}},
                      {"seed", 7},
                      {"engine", {{"sha256", std::string(64, 'e')}}},
                      {"inputs", in}};
  if (chained) m["digest"] = repose::audit::manifest_digest(m);
  write(root / (rel + ".manifest.json"), m.dump(1));
}

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

std::size_t count(const repose::audit::Report& r, Kind k) {
  std::size_t n = 0;
  for (const auto& f : r.findings) n += f.kind == k;
  return n;
}

bool has(const repose::audit::Report& r, Kind k, const std::string& path_part,
         const std::string& detail_part = "") {
  for (const auto& f : r.findings)
    if (f.kind == k && f.path.find(path_part) != std::string::npos &&
        f.detail.find(detail_part) != std::string::npos)
      return true;
  return false;
}

}  // namespace

TEST_CASE("sha256_file gives the FIPS 180-2 digests", "[audit]") {
  const fs::path dir = fs::temp_directory_path() / ("repose_sha_" + std::to_string(::getpid()));
  write(dir / "abc", "abc");
  write(dir / "empty", "");
  CHECK(repose::audit::sha256_file(dir / "abc") ==
        "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  CHECK(repose::audit::sha256_file(dir / "empty") ==
        "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  std::string big(200000, 'a');  // spans several read blocks
  write(dir / "big", big);
  CHECK(repose::audit::sha256_file(dir / "big").size() == 64);
  CHECK_THROWS_AS(repose::audit::sha256_file(dir / "absent"), repose::InputError);
  fs::remove_all(dir);
}

TEST_CASE("canonical_json writes the bytes Python's canonical_json writes", "[audit]") {
  // provenance.canonical_json and provenance.manifest_digest of this manifest, run with
  // Debian's python3: floats on both sides of the exponent thresholds, an integer beyond int64,
  // -0.0, non-ASCII and control characters.
  const std::string python =
      R"({"artefact":"x.csv","inputs":[],"params":{"big":1e+16,"edge":0.0001,"huge":1.5e+300,)"
      R"("mu_s":0.1,"n":-7,"neg":-0.0,"not_big":1000000000000000.0,"t":true,)"
      R"("third":0.3333333333333333,"tiny":1e-05,"u":18446744073709551615,"z":null},)"
      R"("schema":"repose.manifest/2","sha256":"ab","text":"μ \"q\" \\ \n\t\u0001 é/"})";
  const auto m = nlohmann::json::parse(python);
  CHECK(repose::audit::canonical_json(m) == python);
  const auto d = repose::audit::manifest_digest(m);
  CHECK(d["sha256"] == "1d180427d1db886ad32d79b1624d5996d7d4e97db6155d6104ed231c3b15b176");
  CHECK(d["fields"]["params"] == "27966d2f59d588d0");
  CHECK(d["fields"]["text"] == "975f55e4d41ae96b");
  CHECK(repose::audit::canonical_json(nlohmann::json::parse("[1.5e-7, 123.456, 2e22, -1e-4]")) ==
        "[1.5e-07,123.456,2e+22,-0.0001]");
}

TEST_CASE("audit names changed, stale, missing and untracked files", "[audit]") {
  const fs::path root = fs::temp_directory_path() / ("repose_audit_" + std::to_string(::getpid()));
  fs::remove_all(root);
  write(root / "data/input.csv", "a,b\n1,2\n");
  make_artefact(root, "res/table.csv", "x\n1\n", {"data/input.csv"});
  make_artefact(root, "res/fit.json", "{}", {"res/table.csv"});
  make_artefact(root, "res/report.html", "<p>", {"res/fit.json", "res/table.csv"});
  write(root / "res/logs/fit.log", "not an artefact");
  // The experiment registry and an earlier experiment's snapshot, whose input has changed since.
  write(root / "res/experiments.sqlite", "SQLite format 3");
  write(root / "res/experiments/e1/table.csv", "x\n0\n");
  write(root / "res/experiments/e1/table.csv.manifest.json",
        R"({"artefact": "table.csv", "sha256": "0", "inputs": [{"path": "data/input.csv", "sha256": "0"}]})");

  SECTION("a clean tree") {
    const auto r = repose::audit::audit_tree(root / "res", root);
    CHECK(r.clean());
    CHECK(r.manifests == 3);
    CHECK(r.inputs_checked == 4);
  }
  SECTION("an intermediate file changed") {
    write(root / "res/table.csv", "x\n2\n");
    const auto r = repose::audit::audit_tree(root / "res", root);
    CHECK(has(r, Kind::changed, "table.csv"));
    CHECK(has(r, Kind::stale, "fit.json", "res/table.csv"));
    CHECK(has(r, Kind::stale, "report.html", "res/table.csv"));
    CHECK_FALSE(has(r, Kind::changed, "fit.json"));
    CHECK(has(r, Kind::downstream, "res/table.csv",
              "2 artefacts below"));
    CHECK(r.findings.size() == 4);
  }
  SECTION("an input outside the tree changed") {
    write(root / "data/input.csv", "a,b\n1,3\n");
    const auto r = repose::audit::audit_tree(root / "res", root);
    CHECK(has(r, Kind::stale, "table.csv", "data/input.csv"));
    // The blast radius is the transitive set, not only the direct consumer table.csv.
    CHECK(has(r, Kind::downstream, "data/input.csv", "3 artefacts below"));
    CHECK(has(r, Kind::downstream, "data/input.csv", ": fit.json, report.html, table.csv"));
    CHECK(r.findings.size() == 2);
  }
  SECTION("a deleted artefact, a stray file, a broken manifest") {
    fs::remove(root / "res/fit.json");
    write(root / "res/.result.h5.tmp.123", "half");
    write(root / "res/other.manifest.json", "{not json");
    const auto r = repose::audit::audit_tree(root / "res", root);
    CHECK(has(r, Kind::missing, "fit.json"));
    CHECK(has(r, Kind::missing, "report.html", "res/fit.json"));
    CHECK(has(r, Kind::temporary, ".result.h5.tmp.123", "a temporary of result.h5"));
    CHECK(has(r, Kind::invalid, "other.manifest.json", "not JSON"));
    CHECK_FALSE(has(r, Kind::untracked, "fit.log"));
    CHECK(has(r, Kind::downstream, "fit.json", "report.html"));
  }
  SECTION("an edited params record is TAMPERED, naming the manifest and the field") {
    auto m = read_json(root / "res/fit.json.manifest.json");
    m["params"]["mu_s"] = 0.31;
    write(root / "res/fit.json.manifest.json", m.dump(1));
    const auto r = repose::audit::audit_tree(root / "res", root);
    CHECK(has(r, Kind::tampered, "res/fit.json.manifest.json", "field 'params' edited"));
    CHECK_FALSE(has(r, Kind::changed, "fit.json"));
    // report.html recorded fit.json's manifest as it was.
    CHECK(has(r, Kind::stale, "report.html", "its input res/fit.json has the bytes it was made from, but not the manifest"));
    CHECK(has(r, Kind::downstream, "fit.json", "report.html"));
    CHECK(r.findings.size() == 3);
  }
  SECTION("an edited seed or engine record, or a removed digest, is TAMPERED") {
    auto m = read_json(root / "res/report.html.manifest.json");
    m["seed"] = 8;
    m["engine"]["sha256"] = std::string(64, 'f');
    write(root / "res/report.html.manifest.json", m.dump(1));
    auto t = read_json(root / "res/table.csv.manifest.json");
    t.erase("digest");
    write(root / "res/table.csv.manifest.json", t.dump(1));
    const auto r = repose::audit::audit_tree(root / "res", root);
    CHECK(has(r, Kind::tampered, "report.html.manifest.json", "'engine', 'seed' edited"));
    CHECK(has(r, Kind::tampered, "table.csv.manifest.json",
              "no digest, which its schema repose.manifest/2 requires"));
    CHECK_FALSE(has(r, Kind::unchained, ""));
  }
  SECTION("an edited sha256 record is the manifest's change, not the artefact's") {
    auto m = read_json(root / "res/table.csv.manifest.json");
    m["sha256"] = std::string(64, '0');
    write(root / "res/table.csv.manifest.json", m.dump(1));
    const auto r = repose::audit::audit_tree(root / "res", root);
    CHECK(has(r, Kind::tampered, "table.csv.manifest.json",
              "field 'sha256' edited; changed after the job wrote it; the artefact still has the "
              "sha256 it was made with"));
    CHECK_FALSE(has(r, Kind::changed, "table.csv"));
  }
  SECTION("a leaf rewritten together with its manifest is caught at its consumers") {
    make_artefact(root, "res/table.csv", "x\n2\n", {"data/input.csv"});
    const auto r = repose::audit::audit_tree(root / "res", root);
    CHECK_FALSE(has(r, Kind::changed, "table.csv"));
    CHECK_FALSE(has(r, Kind::tampered, "table.csv"));
    CHECK(has(r, Kind::stale, "fit.json", "its input res/table.csv changed since it was made"));
    CHECK(has(r, Kind::stale, "fit.json", "; and so did its manifest, sha256 "));
    CHECK(has(r, Kind::downstream, "res/table.csv", "2 artefacts below"));
    CHECK(has(r, Kind::downstream, "res/table.csv", ": fit.json, report.html"));
    // The same bytes with a manifest that says otherwise (remade with other params, or edited
    // and re-digested) are caught too.
    make_artefact(root, "res/table.csv", "x\n1\n", {"data/input.csv"});
    auto m = read_json(root / "res/table.csv.manifest.json");
    m["params"]["mu_s"] = 0.5;
    m["digest"] = repose::audit::manifest_digest(m);
    write(root / "res/table.csv.manifest.json", m.dump(1));
    const auto r2 = repose::audit::audit_tree(root / "res", root);
    CHECK(has(r2, Kind::stale, "fit.json",
              "its input res/table.csv has the bytes it was made from, but not the manifest"));
    CHECK_FALSE(has(r2, Kind::stale, "fit.json", "its input res/table.csv changed since"));
    CHECK_FALSE(r2.clean());
  }
  SECTION("a malformed manifest is one INVALID naming the field; the audit goes on") {
    auto m = read_json(root / "res/fit.json.manifest.json");
    m["inputs"][0].erase("path");
    write(root / "res/fit.json.manifest.json", m.dump(1));
    write(root / "data/input.csv", "a,b\n9,9\n");  // a change the rest of the audit must find
    auto r = repose::audit::audit_tree(root / "res", root);
    CHECK(count(r, Kind::invalid) == 1);
    CHECK(has(r, Kind::invalid, "res/fit.json.manifest.json", "field 'inputs[0].path': missing"));
    CHECK(r.manifests == 3);
    CHECK(has(r, Kind::stale, "table.csv", "data/input.csv"));
    CHECK_FALSE(has(r, Kind::untracked, "fit.json"));
    CHECK(has(r, Kind::downstream, "fit.json", "report.html"));
    m["inputs"][0]["path"] = "res/table.csv";
    m["sha256"] = 5;
    write(root / "res/fit.json.manifest.json", m.dump(1));
    r = repose::audit::audit_tree(root / "res", root);
    CHECK(count(r, Kind::invalid) == 1);
    CHECK(has(r, Kind::invalid, "fit.json.manifest.json", "field 'sha256': a number, not a string"));
    write(root / "res/fit.json.manifest.json", "[1, 2]");
    r = repose::audit::audit_tree(root / "res", root);
    CHECK(has(r, Kind::invalid, "fit.json.manifest.json", "not a JSON object but an array"));
  }
  SECTION("manifests from before the hash chain are one note, not a failure") {
    make_artefact(root, "res/old/a.csv", "1\n", {"data/input.csv"}, false);
    make_artefact(root, "res/old/b.csv", "2\n", {"res/old/a.csv"}, false);
    auto r = repose::audit::audit_tree(root / "res", root);
    CHECK(count(r, Kind::unchained) == 1);
    CHECK(has(r, Kind::unchained, "res", "2 of 5 manifests predate the hash chain"));
    CHECK(r.clean());
    // Their hashes are still checked.
    write(root / "res/old/a.csv", "3\n");
    r = repose::audit::audit_tree(root / "res", root);
    CHECK(has(r, Kind::changed, "old/a.csv"));
    CHECK(has(r, Kind::stale, "old/b.csv", "res/old/a.csv"));
    CHECK(has(r, Kind::downstream, "old/a.csv", "1 artefact below"));
  }
  SECTION("a killed job's temporaries are told from a foreign file, and fail nothing") {
    write(root / "res/.table.csv.999999999.k2j4_x9a.tmp", "half");  // atomic_output
    write(root / "res/.table.csv.abcd1234.tmp", "half");            // the name before the PID
    write(root / "res/.surface.999999999.tmp.png", "half");         // a figure
    write(root / "res/.result.h5.tmp.999999999", "half");           // the engine
    write(root / "res" / (".table.csv." + std::to_string(::getpid()) + ".q1w2e3r4.tmp"), "writing");
    auto r = repose::audit::audit_tree(root / "res", root);
    CHECK(has(r, Kind::temporary, ".table.csv.999999999.k2j4_x9a.tmp",
              "a temporary of table.csv left by a job that was killed (process 999999999 is no "
              "longer running)"));
    CHECK(has(r, Kind::temporary, ".table.csv.abcd1234.tmp", "left by a job that was killed;"));
    CHECK(has(r, Kind::temporary, ".surface.999999999.tmp.png", "a temporary of surface.png"));
    CHECK(has(r, Kind::temporary, ".result.h5.tmp.999999999", "a temporary of result.h5"));
    CHECK(has(r, Kind::temporary, ".q1w2e3r4.tmp",
              "being written by process " + std::to_string(::getpid())));
    CHECK(r.findings.size() == 5);
    CHECK(r.clean());
    // A hidden file that no writer makes is still untracked, and fails the audit.
    write(root / "res/.notes", "mine");
    r = repose::audit::audit_tree(root / "res", root);
    CHECK(has(r, Kind::untracked, ".notes"));
    CHECK_FALSE(r.clean());
  }
  CHECK_THROWS_AS(repose::audit::audit_tree(root / "nope", root), repose::InputError);
  fs::remove_all(root);
}
