// Shared helpers of the scenario tests: run the built `repose` and capture its stderr.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "support/cli_workdir.hpp"
#include "support/scratch_path.hpp"

namespace scenario_test {

namespace fs = std::filesystem;

inline const fs::path kData = fs::path(REPOSE_SOURCE_DIR) / "data";
inline const fs::path kLongdan = kData / "varieties" / "longdan5";
inline const fs::path kTiny = fs::path(REPOSE_TEST_DATA) / "varieties" / "tiny";
inline const fs::path kBox = kData / "containers" / "acrylic_box.json";
inline const fs::path kCylinder = kData / "containers" / "aluminium_cylinder.json";

inline fs::path scratch(const std::string& tag) {
  const fs::path d = support::scratch_path("scenario") / tag;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

inline cli::Run repose_cli(const std::string& args, const fs::path& dir) {
  return cli::run_repose(args, dir);
}

// "prepare" with the centre design point and seed 7, plus `extra` arguments.
inline std::string prepare_args(const fs::path& variety, const fs::path& container,
                                const fs::path& out, const std::string& extra = "") {
  return "prepare --variety " + variety.string() + " --container " + container.string() +
         " --static-friction 0.3 --rolling-friction 0.05 --seed 7 --out " + out.string() + " " +
         extra;
}

inline nlohmann::json load_json(const fs::path& p) {
  return nlohmann::json::parse(std::ifstream(p));
}

}  // namespace scenario_test
