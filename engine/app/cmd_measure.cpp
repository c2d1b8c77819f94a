// `repose measure RESULT.h5 --config measure.json --out measurement.json`
#include <fmt/core.h>

#include "command.hpp"
#include "command_line.hpp"
#include "repose/io/atomic_file.hpp"
#include "repose/error.hpp"
#include "repose/measure/measurement.hpp"

namespace {

constexpr const char* kAbout =
    "Measures the heap in RESULT.h5 (group /final; /release for fill height and bulk density)\n"
    "the way MEASURE.json says (a measurement block, or a container file with a \"measure\"\n"
    "member; see docs/measurement.md) and writes the observables, the profiles and the fits as\n"
    "JSON to --out, or to standard output. Exit 2 when an input is missing or the heap cannot be\n"
    "measured (empty slice, flat bed). --partial: a flank, slice or averaged profile that cannot\n"
    "be measured leaves out its observables (listed with the reason under \"unmeasured\") "
    "instead;\n"
    "the slice angle needs all its flanks. For sensitivity probes, not for calibration runs.\n";

int run_measure(const std::vector<std::string>& args) {
  repose::app::CommandLine cl("repose measure", kAbout);
  cl.positional("RESULT.h5", "a result file of repose simulate");
  cl.option("config", "MEASURE.json", "a measurement block or a container file", true);
  cl.option("out", "MEASUREMENT.json", "where the measurement goes (default: standard output)");
  cl.option("group", "NAME", "the state measured (default final)");
  cl.flag("partial", "leave out what cannot be measured instead of refusing the heap");
  if (const auto rc = cl.parse(args)) return *rc;
  const std::string result = cl.required("RESULT.h5"), config = cl.required("config"),
                    out = cl.get_or("out", ""), group = cl.get_or("group", "final");
  const auto unmeasurable = cl.has("partial") ? repose::measure::Unmeasurable::leave_out
                                              : repose::measure::Unmeasurable::stop;

  const auto cfg = repose::measure::read_measure_config(config);
  const auto m = repose::measure::measure_file(result, cfg, group, unmeasurable);
  auto j = repose::measure::to_json(m);
  j["source"] = {{"file", result}, {"group", group}, {"config_file", config}};
  j["config"] = cfg.to_json();
  const std::string text = j.dump(2) + "\n";
  if (out.empty())
    fmt::print("{}", text);
  else
    repose::write_text_atomically(out, text);
  return 0;
}

static repose::app::CommandRegistration reg{
    "measure", "measure repose angles and heap observables of a result file", &run_measure};

}  // namespace
