// repose solve: every (x1, x2) at which two fitted surfaces equal their containers' targets.
#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <stdexcept>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "command_line.hpp"
#include "json_input.hpp"
#include "repose/analysis/bounded_calibration.hpp"
#include "repose/analysis/fit_json.hpp"
#include "repose/analysis/measured_target.hpp"
#include "repose/analysis/root_solver.hpp"
#include "repose/io/atomic_file.hpp"
#include "repose/error.hpp"
#include "repose/version.hpp"

namespace {

using namespace repose::analysis;
using nlohmann::json;

constexpr const char* kUsage =
    R"(Solves f1(x1, x2) = y1, f2(x1, x2) = y2 for the two surfaces written by `repose fit`, through
the resultant quartic in x1, and lists every real root group by x1 descending, each with the
flags admissible (x1min < x1 < x1max, x2 >= x2min) and inside_design_box, the Jacobian and its
condition number, and the covariance of (x1, x2) propagated from the fits' prediction variances
and the measured targets' sd^2/n. A container's target is the mean of its rows in measured.csv
for the observable, or a fixed --target NAME=VALUE (sd 0), which takes precedence. When no
group is both admissible and inside the design box, one more entry of kind "closest admissible
point" is appended: where the surfaces come nearest both targets in the admissible part of the
design box.

`calibration` is the bounded least-squares calibration: the point of the admissible region cut
to --window (default: the design box, where the surfaces were fitted) that minimises the sum
of ((f_i - y_i) / s_i)^2, which bounds hold it, and, when it solves neither target exactly,
its test: chi^2 on the degrees of freedom the active bounds leave, p from the chi^2 tail and
from --draws parametric bootstrap draws of the whole bounded fit. See docs/analysis.md.
)";

struct Input {
  std::string container;
  std::string file;
  QuadraticSurface surface;
  Target target;
  std::string target_source;
  std::string unit;
};

using repose::app::read_json_file;

std::string string_field(const json& doc, const std::string& field) {
  return doc.contains(field) && doc[field].is_string() ? doc[field].get<std::string>() : "";
}

json matrix_json(const std::optional<Eigen::Matrix2d>& m) {
  if (!m) return nullptr;
  return {{(*m)(0, 0), (*m)(0, 1)}, {(*m)(1, 0), (*m)(1, 1)}};
}

json optional_number(const std::optional<double>& v) {
  return v ? json(*v) : json(nullptr);
}

// `names`: the factors as the fits name them (static_friction, rolling_friction).
std::string verdict(const BoundedCalibration& c, double alpha,
                    const std::array<std::string, 2>& names) {
  std::string held;
  for (int k = 0; k < 2; ++k) {
    if (c.at_bound[k] == BoundSide::none) continue;
    held += fmt::format("{}{} = {:.4g} ({} bound, {})", held.empty() ? "" : " and ", names[k],
                        c.x[k], to_string(c.at_bound[k]),
                        c.bound_admissible[k] ? "the admissible region's" : "the window's");
  }
  const auto p = c.p_bootstrap ? c.p_bootstrap : c.p_chi_square;
  const std::string test =
      p ? fmt::format("chi^2 = {:.3g} on {} dof, p {}", c.chi_square, c.dof,
                      *p < 0.001 ? std::string("< 0.001") : fmt::format("= {:.3f}", *p))
        : std::string();
  if (c.exact)
    return "an admissible point reproduces both targets exactly: two targets and two "
           "parameters leave no degree of freedom to test";
  if (c.held_by_window())
    return fmt::format(
        "the best point is held at {}: the answer may lie beyond the surfaces' "
        "window, so runs beyond it are needed ({})",
        held, test);
  if (c.rejected(alpha))
    return fmt::format("no admissible pair reproduces both targets: {}{}", test,
                       held.empty() ? "" : fmt::format(", held at {}", held));
  return fmt::format("the best admissible point misses the targets within noise: {}{}", test,
                     held.empty() ? "" : fmt::format(", held at {}", held));
}

json calibration_json(const BoundedCalibration& c, const CalibrationRegion& region, double alpha,
                      const std::array<std::string, 2>& names) {
  const auto bound = [](const CalibrationBound& b) {
    return json{{"value", b.value}, {"admissible", b.admissible}};
  };
  json j = {{"method", "bounded least squares"},
            {"region",
             {{"x1", {bound(region.lower[0]), bound(region.upper[0])}},
              {"x2", {bound(region.lower[1]), bound(region.upper[1])}}}},
            {"x1", c.x[0]},
            {"x2", c.x[1]},
            {"residual", {c.residual[0], c.residual[1]}},
            {"scale", {c.scale[0], c.scale[1]}},
            {"chi_square", c.chi_square},
            {"exact", c.exact},
            {"free_parameters", c.free_parameters},
            {"dof", c.dof},
            {"at_bound", {to_string(c.at_bound[0]), to_string(c.at_bound[1])}},
            {"bound_admissible", {c.bound_admissible[0], c.bound_admissible[1]}},
            {"held_by_window", c.held_by_window()},
            {"p_chi_square", optional_number(c.p_chi_square)},
            {"p_bootstrap", optional_number(c.p_bootstrap)},
            {"draws", c.draws},
            {"alpha", alpha},
            {"rejected", c.rejected(alpha)},
            {"jacobian", matrix_json(c.jacobian)},
            {"covariance", matrix_json(c.covariance)},
            {"standard_errors", nullptr},
            {"verdict", verdict(c, alpha, names)}};
  if (c.covariance)
    j["standard_errors"] = {std::sqrt((*c.covariance)(0, 0)), std::sqrt((*c.covariance)(1, 1))};
  return j;
}

json root_json(const RootGroup& g) {
  json j = {{"kind", g.exact ? "root" : "closest admissible point"},
            {"x1", g.x[0]},
            {"x2", g.x[1]},
            {"residual", {g.residual[0], g.residual[1]}},
            {"admissible", g.admissible},
            {"inside_design_box", g.inside_design_box},
            {"jacobian", matrix_json(g.jacobian)},
            {"condition_number",
             std::isfinite(g.condition_number) ? json(g.condition_number) : json(nullptr)},
            {"fit_prediction_variance",
             g.fit_prediction_variance
                 ? json{(*g.fit_prediction_variance)[0], (*g.fit_prediction_variance)[1]}
                 : json(nullptr)},
            {"covariance_fit", matrix_json(g.covariance_fit)},
            {"covariance_measurement", matrix_json(g.covariance_measurement)},
            {"covariance", matrix_json(g.covariance)},
            {"standard_errors", nullptr},
            {"correlation", nullptr}};
  if (g.covariance) {
    const auto& c = *g.covariance;
    const double s1 = std::sqrt(c(0, 0)), s2 = std::sqrt(c(1, 1));
    j["standard_errors"] = {s1, s2};
    if (s1 > 0 && s2 > 0) j["correlation"] = c(0, 1) / (s1 * s2);
  }
  return j;
}

DesignBox parse_design_box(const std::optional<std::string>& text,
                           const std::string& option = "--design-box", DesignBox box = {}) {
  if (!text) return box;
  std::vector<double> v;
  std::size_t start = 0;
  while (start <= text->size()) {
    auto comma = text->find(',', start);
    if (comma == std::string::npos) comma = text->size();
    v.push_back(repose::app::parse_number(text->substr(start, comma - start), option));
    start = comma + 1;
  }
  if (v.size() != 4 || !(v[0] < v[1]) || !(v[2] < v[3])) {
    throw repose::InputError("command line", option,
                             "expected x1min,x1max,x2min,x2max with min < max");
  }
  return {v[0], v[1], v[2], v[3]};
}

int run_solve(const std::vector<std::string>& args) {
  repose::app::CommandLine opts("repose solve", kUsage);
  opts.repeatable("fit", "NAME=fit.json", "a container's surface from `repose fit` (twice)");
  opts.option("out", "roots.json", "where the roots and the calibration are written", true);
  opts.option("measured", "measured.csv", "the measured targets");
  opts.repeatable("target", "NAME=VALUE", "a fixed target for container NAME (sd 0)");
  opts.option("observable", "NAME", "the measured observable (default angle)");
  opts.option("admissible-x1-min", "X", "admissible x1 > X (default 0)");
  opts.option("admissible-x1-max", "X", "admissible x1 < X (default 0.5)");
  opts.option("admissible-x2-min", "X", "admissible x2 >= X (default 0)");
  opts.option("design-box", "x1min,x1max,x2min,x2max", "default 0.1,0.5,0.01,0.09");
  opts.option("window", "x1min,x1max,x2min,x2max", "the calibration's window (default: the box)");
  opts.option("alpha", "A", "level of the calibration's test (default 0.05)");
  opts.option("draws", "N", "parametric bootstrap draws (default 2000)");
  if (const auto rc = opts.parse(args)) return *rc;
  const std::string out = opts.required("out");
  const std::string observable = opts.get_or("observable", "angle");
  const auto fit_args = opts.all("fit");
  if (fit_args.size() != 2) {
    throw repose::InputError("command line", "--fit",
                             fmt::format("exactly two are needed, got {}", fit_args.size()));
  }
  std::map<std::string, double> fixed;
  for (const auto& t : opts.all("target")) {
    const auto [name, value] = repose::app::split_assignment(t, "--target");
    fixed[name] = repose::app::parse_number(value, "--target");
  }
  const auto measured_path = opts.get("measured");
  std::optional<CsvTable> measured;
  if (measured_path) measured = CsvTable::read(*measured_path);

  std::vector<Input> inputs;
  std::string x1_name, x2_name;
  for (const auto& f : fit_args) {
    const auto [container, path] = repose::app::split_assignment(f, "--fit");
    Input in{container, path, {}, {}, {}, {}};
    const json doc = read_json_file(path);
    in.surface = surface_from_fit_json(doc, path);
    const std::string response = string_field(doc, "response");
    if (!response.empty() && response != observable) {
      throw repose::InputError(
          path, "response",
          fmt::format("fit is of '{}', but the observable is '{}'", response, observable));
    }
    const std::string x1 = string_field(doc, "x1"), x2 = string_field(doc, "x2");
    if (!inputs.empty() && (x1 != x1_name || x2 != x2_name)) {
      throw repose::InputError(path, "x1, x2",
                               fmt::format("factors ({}, {}) differ from {}'s ({}, {})", x1, x2,
                                           inputs[0].file, x1_name, x2_name));
    }
    x1_name = x1;
    x2_name = x2;
    if (fixed.count(container)) {
      in.target = {fixed[container], 0.0, 1};
      in.target_source = "command line";
    } else if (measured) {
      const auto m = measured_target(*measured, container, observable);
      in.target = m.target;
      in.unit = m.unit;
      in.target_source = *measured_path;
    } else {
      throw repose::InputError("command line", "--target",
                               fmt::format("no target for container '{}': give --measured or "
                                           "--target {}=VALUE",
                                           container, container));
    }
    inputs.push_back(std::move(in));
  }

  for (const auto& [name, value] : fixed) {
    if (name != inputs[0].container && name != inputs[1].container) {
      throw repose::InputError("command line", "--target",
                               fmt::format("container '{}' has no --fit", name));
    }
  }

  SolveOptions options;
  options.admissible.x1_lower = opts.number_or("admissible-x1-min", options.admissible.x1_lower);
  options.admissible.x1_upper = opts.number_or("admissible-x1-max", options.admissible.x1_upper);
  options.admissible.x2_lower = opts.number_or("admissible-x2-min", options.admissible.x2_lower);
  options.design_box = parse_design_box(opts.get("design-box"));
  const DesignBox window = parse_design_box(opts.get("window"), "--window", options.design_box);
  const double alpha = opts.number_or("alpha", 0.05);
  if (!(alpha > 0 && alpha < 1))
    throw repose::InputError("command line", "--alpha", "must lie strictly between 0 and 1");
  CalibrationTestOptions test_options;
  const double draws = opts.number_or("draws", test_options.draws);
  if (draws < 0 || draws != std::floor(draws) || draws > 1e6)
    throw repose::InputError("command line", "--draws", "must be an integer in [0, 1000000]");
  test_options.draws = static_cast<int>(draws);

  const auto& a = inputs[0];
  const auto& b = inputs[1];
  const auto resultant = x2_resultant(a.surface, a.target.mean, b.surface, b.target.mean);
  auto roots = solve_surface_pair(a.surface, a.target, b.surface, b.target, options);
  if (lacks_admissible_root_in_design_box(roots)) {
    if (auto closest = closest_admissible_point(a.surface, a.target, b.surface, b.target, options))
      roots.push_back(*closest);
  }

  CalibrationRegion region;
  try {
    region = calibration_region(options.admissible, window);
  } catch (const std::invalid_argument&) {
    throw repose::InputError("command line", "--window",
                             "the window does not overlap the admissible region");
  }
  const auto calibration =
      bounded_calibration(a.surface, a.target, b.surface, b.target, region, test_options);
  const std::array<std::string, 2> factor_names = {x1_name.empty() ? "x1" : x1_name,
                                                   x2_name.empty() ? "x2" : x2_name};

  json targets = json::array(), root_list = json::array();
  for (const auto& in : inputs) {
    targets.push_back({{"container", in.container},
                       {"fit", in.file},
                       {"mean", in.target.mean},
                       {"sd", in.target.sd},
                       {"n", in.target.n},
                       {"unit", in.unit},
                       {"source", in.target_source},
                       {"fit_covariance_known", in.surface.covariance.has_value()}});
  }
  for (const auto& r : roots) root_list.push_back(root_json(r));
  const json doc = {
      {"schema", "repose.roots/2"},
      {"engine_version", repose::engine_version()},
      {"git_commit", repose::git_commit()},
      {"observable", observable},
      {"x1", x1_name},
      {"x2", x2_name},
      {"targets", targets},
      {"admissible",
       {{"x1_lower_exclusive", options.admissible.x1_lower},
        {"x1_upper_exclusive", options.admissible.x1_upper},
        {"x2_lower_inclusive", options.admissible.x2_lower}}},
      {"design_box",
       {{"x1", {options.design_box.x1_min, options.design_box.x1_max}},
        {"x2", {options.design_box.x2_min, options.design_box.x2_max}}}},
      {"window", {{"x1", {window.x1_min, window.x1_max}}, {"x2", {window.x2_min, window.x2_max}}}},
      {"resultant_x1_coefficients", resultant},
      {"roots", root_list},
      {"calibration", calibration_json(calibration, region, alpha, factor_names)}};
  repose::write_text_atomically(out, doc.dump(2) + "\n");

  fmt::print("{} real root group(s) for {} = {:.4g}, {} = {:.4g}\n", roots.size(), a.container,
             a.target.mean, b.container, b.target.mean);
  for (const auto& r : roots) {
    fmt::print("  x1 = {:.4f}  x2 = {:.4f}  {}{}{}  cond = {:.3g}\n", r.x[0], r.x[1],
               r.exact ? "" : "closest admissible point (no admissible root in the design box), ",
               r.admissible ? "admissible" : "not admissible",
               r.inside_design_box ? ", inside design box" : "", r.condition_number);
  }
  fmt::print("calibration: x1 = {:.4f}  x2 = {:.4f}: {}\n", calibration.x[0], calibration.x[1],
             verdict(calibration, alpha, factor_names));
  return 0;
}

const repose::app::CommandRegistration reg{
    "solve", "all real (x1, x2) at which two fitted surfaces hit their targets", &run_solve};

}  // namespace
