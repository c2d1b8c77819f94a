// Candidate model effects of `repose prepare --effect NAME=VALUE` (docs/scenarios.md, "Effects"):
// each is one real parameter theta of something the base model lacks, applied to the assembled
// run file. theta = 0 leaves the file exactly as it was, because the closing-the-loop stage
// (docs/discrepancy.md) takes finite differences in theta from the base model.
#pragma once
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace repose::scenario {

// The theta an effect accepts: an interval, or for a switch only 0 and 1. The bounds are data,
// so that the workflow can clamp a fitted theta to them (`repose effects`) without a copy.
struct ThetaRange {
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  bool lower_inclusive = true;
  bool upper_inclusive = true;
  bool switch_only = false;  // theta = 0 or 1
  bool contains(double theta) const;
};

struct Effect {
  std::string name;
  std::string meaning;  // one line: what theta is
  std::string range;    // the valid theta, as written in messages and the help text
  ThetaRange bounds;
  std::function<void(nlohmann::json& run, double theta)> apply;
};

// Every known effect; adding an effect is adding an entry in effects.cpp. Every contact model
// that is not its kind's default is a switch effect of its own, "<kind>_model_<name>" (cohesion
// aside: its effect is the continuous `cohesion`), taken from the registry.
const std::vector<Effect>& effects();

// The effect called `name`; otherwise an InputError for "--effect NAME" listing the known ones.
const Effect& find_effect(const std::string& name);

// theta from VALUE of "--effect NAME=VALUE": a finite number in the effect's range.
double parse_effect_value(const std::string& name, const std::string& text);

// Every effect known, in its range and given once; InputError naming "--effect NAME" otherwise.
void check_effects(const std::vector<std::pair<std::string, double>>& list);

// Checks `list`, then applies it in order to an assembled run file.
void apply_effects(nlohmann::json& run, const std::vector<std::pair<std::string, double>>& list);

// One line per effect for `repose prepare --help`.
std::string effects_help();

// Every effect as JSON: name, meaning, range and its bounds (null where unbounded).
nlohmann::json effects_json();

}  // namespace repose::scenario
