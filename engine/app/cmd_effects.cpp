// repose effects: the candidate model effects of `repose prepare --effect`, with the bounds of
// their parameter, as JSON. The workflow clamps a recalibrated theta to these bounds, so the
// engine stays the one place that knows them.
#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "command_line.hpp"
#include "repose/scenario/effects.hpp"

namespace {

constexpr const char* kAbout =
    R"(Prints every candidate effect of `repose prepare --effect NAME=VALUE` as a JSON list: name,
meaning, range (as the messages write it), lower and upper bound of theta (null: unbounded),
whether each bound is inclusive, and whether the effect is a switch (theta 0 or 1 only).
)";

int run_effects(const std::vector<std::string>& args) {
  repose::app::CommandLine opts("repose effects", kAbout);
  if (const auto rc = opts.parse(args)) return *rc;
  fmt::print("{}\n", repose::scenario::effects_json().dump(2));
  return 0;
}

const repose::app::CommandRegistration reg{
    "effects", "the candidate model effects and the bounds of their parameter", &run_effects};

}  // namespace
