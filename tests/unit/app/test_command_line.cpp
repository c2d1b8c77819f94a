// The `repose` command line as a user types it: --opt=value, options before or after the
// positionals, generated help on stdout, usage errors on stderr with exit 2, a suggestion for
// a misspelt option, and the same exit codes for every command.
#include <catch2/catch.hpp>

#include <filesystem>

#include "support/cli_workdir.hpp"

namespace fs = std::filesystem;

namespace {
const std::string kVariety = std::string(REPOSE_SOURCE_DIR) + "/data/varieties/longdan5";
const std::string kBox = std::string(REPOSE_SOURCE_DIR) + "/data/containers/acrylic_box.json";
}  // namespace

TEST_CASE("options take --opt=value and come before or after the positionals", "[cli]") {
  cli::Workdir w("cli_forms");
  const std::string common = "--variety " + kVariety + " --container=" + kBox +
                             " --static-friction=0.3 --rolling-friction 0.05 --seed=1";
  const auto a = w.repose("prepare " + common + " --out=" + w.path("a.json"));
  REQUIRE(a.exit_code == 0);
  const auto b = w.repose("prepare --out " + w.path("b.json") +
                          " --seed 1 --rolling-friction=0.05 "
                          "--static-friction 0.3 --container " +
                          kBox + " --variety=" + kVariety);
  REQUIRE(b.exit_code == 0);
  CHECK(w.read("a.json") == w.read("b.json"));

  // A positional after its options: `repose audit --root . DIR`.
  fs::create_directories(w.path("tree"));
  const auto audit = w.repose("audit --root " + w.path(".") + " " + w.path("tree"));
  CHECK(audit.exit_code == 0);
  CHECK(audit.out.find("0 manifests") != std::string::npos);
  const auto audit2 = w.repose("audit " + w.path("tree") + " --root=" + w.path("."));
  CHECK(audit2.exit_code == 0);
}

TEST_CASE("a misspelt option is refused by name, with the closest one suggested", "[cli]") {
  cli::Workdir w("cli_typo");
  const auto r = w.repose("simulate run.json --outt X");
  CHECK(r.exit_code == 2);
  CHECK(r.out.empty());
  CHECK(r.err.find("'--outt': unknown option (did you mean '--out'?)") != std::string::npos);
  CHECK(r.err.find("usage: repose simulate") != std::string::npos);
  // Nothing close: no suggestion.
  const auto far = w.repose("audit DIR --zzzzzz 1");
  CHECK(far.exit_code == 2);
  CHECK(far.err.find("'--zzzzzz': unknown option") != std::string::npos);
  CHECK(far.err.find("did you mean") == std::string::npos);
}

TEST_CASE("an unknown command is refused on stderr with the closest one suggested", "[cli]") {
  cli::Workdir w("cli_command");
  const auto r = w.repose("simmulate run.json");
  CHECK(r.exit_code == 2);
  CHECK(r.out.empty());
  CHECK(r.err.find("unknown command 'simmulate' (did you mean 'simulate'?)") != std::string::npos);
  CHECK(r.err.find("usage: repose COMMAND") != std::string::npos);
  const auto none = w.repose("");
  CHECK(none.exit_code == 2);
  CHECK(none.out.empty());
  const auto help = w.repose("--help");
  CHECK(help.exit_code == 0);
  CHECK(help.out.find("usage: repose COMMAND") != std::string::npos);
}

// No ";" in a test name: CTest splits the name there and then runs no test at all.
TEST_CASE("usage errors go to stderr with exit 2, help to stdout with exit 0", "[cli]") {
  cli::Workdir w("cli_usage");
  for (const char* cmd : {"simulate", "bench", "prepare", "measure", "fit", "solve", "discrepancy",
                          "shapes", "audit", "effects", "contact-models", "variety check",
                          "variety new"}) {
    INFO(cmd);
    const auto help = w.repose(std::string(cmd) + " --help");
    CHECK(help.exit_code == 0);
    CHECK(help.out.find(std::string("usage: repose ") + cmd) != std::string::npos);
    CHECK(help.err.empty());
  }
  // No arguments at all, a required option or positional missing, a value missing, a single
  // option given twice, an unexpected extra word, a value given to a switch: each names what is
  // wrong (no arguments: the whole help), on stderr, exit 2, nothing on stdout.
  const struct {
    const char* args;
    const char* says;
  } rows[] = {
      {"simulate", "usage: repose simulate"},
      {"simulate run.json", "--out is required"},
      {"simulate run.json --out", "--out"},
      {"simulate run.json --out A --out B", "--out"},
      {"simulate run.json other.json --out A", "other.json"},
      {"measure r.h5 --partial=1 --config c.json", "field '--partial': takes no value"},
      {"prepare --variety V", "is required"},
      {"variety", "a subcommand is needed"},
      {"variety chek DIR", "'chek': unknown subcommand"},
  };
  for (const auto& row : rows) {
    INFO(row.args);
    const auto r = w.repose(row.args);
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    CHECK(r.err.find(row.says) != std::string::npos);
  }
}

TEST_CASE("numbers on the command line are whole and finite, integers within range", "[cli]") {
  cli::Workdir w("cli_numbers");
  const std::string base = "prepare --variety " + kVariety + " --container " + kBox +
                           " --rolling-friction 0.05 --seed 1 --out " + w.path("r.json");
  for (const char* bad : {"1e999", "nan", "0.3x", ""}) {
    INFO(bad);
    const auto r = w.repose(base + " --static-friction '" + bad + "'");
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("--static-friction") != std::string::npos);
    CHECK(!fs::exists(w.path("r.json")));
  }
  const auto wrap = w.repose("bench run.json --threads 4294967297");
  CHECK(wrap.exit_code == 2);
  CHECK(wrap.err.find("--threads") != std::string::npos);
}
