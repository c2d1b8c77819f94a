// Assembles one fully resolved run file from a variety, a container, the materials, the engine
// defaults and the calibration factors (`repose prepare`, docs/scenarios.md). The result always
// passes load_run_file: it is validated by the run-file parser before it is returned.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace repose::scenario {

struct PrepareInputs {
  std::filesystem::path variety_dir, container_file, materials_file, engine_defaults_file;
  double static_friction = 0, rolling_friction = 0;  // corn–corn: the calibration factors
  std::uint64_t seed = 1;
  std::string name;  // empty: made from container, variety, factors and seed
  // "--set PATH=VALUE" in order: PATH addresses the assembled run file, VALUE is JSON.
  std::vector<std::pair<std::string, std::string>> overrides;
  // "--effect NAME=VALUE" (repose/scenario/effects.hpp), applied before the overrides.
  std::vector<std::pair<std::string, double>> effects;
};

nlohmann::json prepare_run(const PrepareInputs& in);

// Replaces the value at a dotted path ("time.stiffness_scale", "insertions.0.count") of doc by
// the JSON value `text`. The path must exist and the new value must have the old one's JSON
// kind (number, string, bool, array, object); otherwise an InputError naming "--set PATH".
void apply_override(nlohmann::json& doc, const std::string& path, const std::string& text);

}  // namespace repose::scenario
