// `repose measure RESULT.h5 --config measure.json --out measurement.json`
#include <fmt/core.h>

#include "command.hpp"
#include "repose/atomic_file.hpp"
#include "repose/error.hpp"
#include "repose/measure/measurement.hpp"

namespace {

constexpr const char* usage =
    "usage: repose measure RESULT.h5 --config MEASURE.json [--out MEASUREMENT.json]\n"
    "                      [--group final] [--partial]\n\n"
    "Measures the heap in RESULT.h5 (group /final; /release for fill height and bulk density)\n"
    "the way MEASURE.json says (a measurement block, or a container file with a \"measure\"\n"
    "member; see docs/measurement.md) and writes the observables, the profiles and the fits as\n"
    "JSON to --out, or to standard output. Exit 2 when an input is missing or the heap cannot be\n"
    "measured (empty slice, flat bed). --partial: a flank, slice or averaged profile that cannot\n"
    "be measured leaves out its observables (listed with the reason under \"unmeasured\") "
    "instead;\n"
    "the slice angle needs all its flanks. For sensitivity probes, not for calibration runs.\n";

int run_measure(const std::vector<std::string>& args) {
  std::string result, config, out, group = "final";
  auto unmeasurable = repose::measure::Unmeasurable::stop;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) throw repose::InputError("", a, "needs a value");
      return args[++i];
    };
    if (a == "--help" || a == "-h") {
      fmt::print("{}", usage);
      return 0;
    } else if (a == "--config") {
      config = value();
    } else if (a == "--out") {
      out = value();
    } else if (a == "--group") {
      group = value();
    } else if (a == "--partial") {
      unmeasurable = repose::measure::Unmeasurable::leave_out;
    } else if (!a.empty() && a[0] == '-') {
      throw repose::InputError("", a, "unknown option\n" + std::string(usage));
    } else if (result.empty()) {
      result = a;
    } else {
      throw repose::InputError("", a, "only one result file is measured at a time");
    }
  }
  if (result.empty()) throw repose::InputError("", "RESULT.h5", "missing\n" + std::string(usage));
  if (config.empty()) throw repose::InputError("", "--config", "missing\n" + std::string(usage));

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
