// repose prepare --variety DIR --container FILE --static-friction X --rolling-friction Y --seed N
//                [--materials FILE] [--engine FILE] [--name NAME] [--effect NAME=VALUE ...]
//                [--set PATH=VALUE ...] --out RUN.json
#include <cmath>
#include <string>

#include <fmt/core.h>

#include "command.hpp"
#include "command_line.hpp"
#include "repose/io/atomic_file.hpp"
#include "repose/error.hpp"
#include "repose/scenario/effects.hpp"
#include "repose/scenario/prepare.hpp"

namespace {

constexpr const char* kUsage =
    "Assembles one fully resolved run file (docs/scenarios.md): the variety's templates (with\n"
    "its volume_scale), mix and size distribution; the container's walls, generation, lift,\n"
    "stop rule; materials and interactions (corn-corn restitution from the materials file,\n"
    "static and rolling friction from X and Y); time step and stiffness scale from the engine\n"
    "defaults; the seed. --effect applies one candidate model effect (listed below) with\n"
    "parameter VALUE, a number; 0 is always the base model; each effect at most once; recorded\n"
    "in source.effects; applied before --set. --set replaces one field of the assembled file\n"
    "(dotted path, array indices as numbers, VALUE as JSON: --set time.stiffness_scale=0.001,\n"
    "--set insertions.0.count=200); a path that is not in the file is an error. The result is\n"
    "validated as a run file and written atomically.\n"
    "Exit 0 on success, 2 on bad input (the message names the file and the field).\n\n"
    "Effects (--effect NAME=VALUE):\n";

int prepare(const std::vector<std::string>& args) {
  repose::app::CommandLine opt("repose prepare", kUsage + repose::scenario::effects_help());
  opt.option("variety", "DIR", "the variety folder (variety.json)", true);
  opt.option("container", "FILE", "the container file", true);
  opt.option("static-friction", "X", "corn-corn static friction", true);
  opt.option("rolling-friction", "Y", "corn-corn rolling friction", true);
  opt.option("seed", "N", "random seed of the insertion, an integer >= 0", true);
  opt.option("out", "RUN.json", "where the run file is written", true);
  opt.option("materials", "FILE", "default CONTAINER/../../materials.json (data/materials.json)");
  opt.option("engine", "FILE",
             "default CONTAINER/../../engine_defaults.json (data/engine_defaults.json)");
  opt.option("name", "NAME", "the run's name");
  opt.repeatable("effect", "NAME=VALUE", "apply one candidate model effect (listed below)");
  opt.repeatable("set", "PATH=VALUE", "replace one field of the assembled file");
  if (const auto rc = opt.parse(args)) return *rc;
  repose::scenario::PrepareInputs in;
  in.variety_dir = opt.required("variety");
  in.container_file = opt.required("container");
  const auto data_dir = in.container_file.parent_path().parent_path();
  in.materials_file = opt.get_or("materials", (data_dir / "materials.json").string());
  in.engine_defaults_file = opt.get_or("engine", (data_dir / "engine_defaults.json").string());
  in.name = opt.get_or("name", "");
  in.static_friction =
      repose::app::parse_number(opt.required("static-friction"), "--static-friction");
  in.rolling_friction =
      repose::app::parse_number(opt.required("rolling-friction"), "--rolling-friction");
  const double seed = repose::app::parse_number(opt.required("seed"), "--seed");
  if (seed < 0 || seed != std::floor(seed) || seed > 9.0e15)
    throw repose::InputError("command line", "--seed", "must be an integer >= 0");
  in.seed = static_cast<std::uint64_t>(seed);
  for (const auto& text : opt.all("effect")) {
    const auto [name, value] = repose::app::split_assignment(text, "--effect");
    in.effects.emplace_back(name, repose::scenario::parse_effect_value(name, value));
  }
  for (const auto& text : opt.all("set"))
    in.overrides.push_back(repose::app::split_assignment(text, "--set"));
  const std::string out = opt.required("out");
  const auto run = repose::scenario::prepare_run(in);
  repose::write_text_atomically(out, run.dump(1) + "\n");
  return 0;
}

const repose::app::CommandRegistration reg{
    "prepare", "assemble a run file from a variety, a container and the friction factors",
    &prepare};

}  // namespace
