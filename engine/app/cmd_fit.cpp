// repose fit: the quadratic response surface and two-way ANOVA of one container's runs.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "command_line.hpp"
#include "repose/analysis/anova.hpp"
#include "repose/analysis/csv_table.hpp"
#include "repose/analysis/fit_json.hpp"
#include "repose/analysis/quadratic_surface.hpp"
#include "repose/io/atomic_file.hpp"
#include "repose/error.hpp"
#include "repose/version.hpp"

namespace {

using namespace repose::analysis;
using nlohmann::json;

constexpr const char* kAbout =
    R"(Fits y = b0 + b1 x1 + b2 x2 + b12 x1 x2 + b11 x1^2 + b22 x2^2 by least squares to every row of
runs.csv whose `container` is NAME (replicates included), and writes the coefficients, their
standard errors and covariance, R^2, the lack-of-fit test against pure error, the data used, and
a two-way ANOVA with interaction (levels of x1 and x2 as factors). See docs/analysis.md.
)";

std::string list_containers(const CsvTable& table) {
  std::vector<std::string> names;
  for (std::size_t r = 0; r < table.row_count(); ++r) {
    const auto& c = table.text(r, "container");
    if (std::find(names.begin(), names.end(), c) == names.end()) names.push_back(c);
  }
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "none" : s;
}

int run_fit(const std::vector<std::string>& args) {
  repose::app::CommandLine opts("repose fit", kAbout);
  opts.option("table", "runs.csv", "one row per run: container, x1, x2, response", true);
  opts.option("container", "NAME", "fit the rows of this container", true);
  opts.option("out", "fit.json", "where the fit is written", true);
  opts.option("response", "COLUMN", "the response column (default angle)");
  opts.option("x1", "COLUMN", "first factor (default static_friction)");
  opts.option("x2", "COLUMN", "second factor (default rolling_friction)");
  if (const auto rc = opts.parse(args)) return *rc;
  const std::string table_path = opts.required("table");
  const std::string container = opts.required("container");
  const std::string out = opts.required("out");
  const std::string response = opts.get_or("response", "angle");
  const std::string x1 = opts.get_or("x1", "static_friction");
  const std::string x2 = opts.get_or("x2", "rolling_friction");

  const auto table = CsvTable::read(table_path);
  table.require_columns({"container", x1, x2, response});
  const bool has_run_id = table.has_column("run_id");
  const bool has_replicate = table.has_column("replicate");

  std::vector<Observation> data;
  json points = json::array();
  for (std::size_t r = 0; r < table.row_count(); ++r) {
    if (table.text(r, "container") != container) continue;
    const Observation o{table.number(r, x1), table.number(r, x2), table.number(r, response)};
    data.push_back(o);
    json p = {{"x1", o.x1}, {"x2", o.x2}, {"y", o.y}, {"line", table.line_of(r)}};
    if (has_run_id) p["run_id"] = table.text(r, "run_id");
    if (has_replicate) p["replicate"] = table.text(r, "replicate");
    points.push_back(std::move(p));
  }
  if (data.empty()) {
    throw repose::InputError(table_path, "container",
                             fmt::format("no rows for container '{}' (the table has: {})",
                                         container, list_containers(table)));
  }

  QuadraticFit fit;
  try {
    fit = fit_quadratic_surface(data);
  } catch (const std::invalid_argument& e) {
    throw repose::InputError(table_path, x1 + ", " + x2,
                             fmt::format("rows of container '{}': {}", container, e.what()));
  }
  // The two-way ANOVA needs a full factorial; a refinement round's local table (a grid and
  // whatever earlier runs fall inside its window) need not be one, and a surface is still
  // fitted to it. Then the ANOVA does not exist and says why.
  json anova_json;
  try {
    anova_json = to_json(two_way_anova(data));
  } catch (const std::invalid_argument& e) {
    anova_json = nullptr;
    fmt::print("{} {}: no two-way ANOVA: {}\n", container, response, e.what());
  }

  const json doc = {{"schema", kFitSchema},
                    {"engine_version", repose::engine_version()},
                    {"git_commit", repose::git_commit()},
                    {"table", table_path},
                    {"container", container},
                    {"response", response},
                    {"x1", x1},
                    {"x2", x2},
                    {"surface", to_json(fit)},
                    {"anova", anova_json},
                    {"data", points}};
  repose::write_text_atomically(out, doc.dump(2) + "\n");

  fmt::print("{} {}: {} observations at {} points, R^2 = {:.4f}, residual sd = {:.4g} ({} dof)\n",
             container, response, fit.observations, fit.distinct_points, fit.r_squared,
             std::sqrt(fit.residual_variance), fit.residual_dof);
  for (int i = 0; i < kQuadraticTerms; ++i) {
    fmt::print("  {:<6} {:>12.5g} +- {:.3g}\n", kQuadraticTermNames[i], fit.surface.coefficients[i],
               fit.standard_errors[i]);
  }
  if (fit.lack_of_fit && fit.lack_of_fit->f) {
    fmt::print("  lack of fit: F({}, {}) = {:.4g}, p = {:.4g}\n", fit.lack_of_fit->df_lack_of_fit,
               fit.lack_of_fit->df_pure_error, *fit.lack_of_fit->f, *fit.lack_of_fit->p);
  } else if (fit.lack_of_fit) {
    fmt::print("  lack of fit: no F test (replicates agree exactly: pure error is zero)\n");
  } else {
    fmt::print("  lack of fit: not testable (needs replicated points and more than 6 points)\n");
  }
  return 0;
}

const repose::app::CommandRegistration reg{
    "fit", "quadratic response surface and two-way ANOVA of one container's runs", &run_fit};

}  // namespace
