// The candidate effects of `repose prepare --effect NAME=VALUE` (docs/scenarios.md, docs/discrepancy.md).
// Every effect must leave the assembled file byte for byte unchanged at theta = 0: values are
// only written where they change (set_number), so a field the base file spells "0" is not
// rewritten as "0.0", and a field the base file leaves out is not added.
#include "repose/scenario/effects.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <set>

#include <fmt/core.h>
#include <Eigen/Dense>

#include "repose/contact/contact_choice.hpp"
#include "repose/error.hpp"

namespace repose::scenario {

namespace {

using nlohmann::json;

constexpr const char* kCommandLine = "command line";

std::string field_of(const std::string& name) {
  return "--effect " + name;
}

void set_number(json& node, double value) {
  if (node.is_number() && node.get<double>() == value) return;
  node = value;
}

// repose prepare gives every template the variety's material.
std::string kernel_material(const json& run) {
  return run.at("templates").at(0).at("material").get<std::string>();
}

// Pairs (kernel, m) with m another material: the walls and the floor.
void scale_wall_interactions(json& run, const char* key, double factor) {
  const std::string kernel = kernel_material(run);
  for (auto& it : run.at("interactions")) {
    const bool a = it.at("pair").at(0) == kernel, b = it.at("pair").at(1) == kernel;
    // An absent rolling friction is 0 and stays 0; an absent static friction is for parse_run
    // to report.
    if (a != b && it.contains(key)) set_number(it[key], it[key].get<double>() * factor);
  }
}

void size_std(json& run, double theta) {
  // theta replaces a size distribution the variety may have enabled: it is the whole relative
  // sd, not an addition to the variety's. For such a variety theta = 0 is not the base model
  // but the single-size one (the project's varieties have it disabled, docs/scenarios.md).
  json& scale = run.at("insertions").at(0).at("scale");
  set_number(scale.at("std"), theta * scale.at("mean").get<double>());
}

void wall_static_friction(json& run, double theta) {
  scale_wall_interactions(run, "static_friction", 1 + theta);
}

void wall_rolling_friction(json& run, double theta) {
  scale_wall_interactions(run, "rolling_friction", 1 + theta);
}

// The assembled file names every kind's model (prepare writes the whole contact block).
json& contact_entry(json& run, ContactKind kind) {
  return run.at("contact").at(to_string(kind));
}

void cohesion(json& run, double theta) {
  const std::string kernel = kernel_material(run);
  for (auto& it : run.at("interactions")) {
    if (it.at("pair").at(0) != kernel || it.at("pair").at(1) != kernel) continue;
    if (it.contains("cohesion_energy_density"))
      set_number(it["cohesion_energy_density"], theta);
    else if (theta != 0)  // absent means 0 to the engine
      it["cohesion_energy_density"] = theta;
  }
  // An energy density needs a model that reads it.
  json& model = contact_entry(run, ContactKind::kCohesion);
  if (theta != 0 && model == "none") model = "linear";
}


// The long axis is that of the second moment of the sphere centres about their centroid (not
// of the clump's inertia): it needs no volume integration and is what the stretch acts on.
void stretch_template(json& t, double theta) {
  json& spheres = t.at("spheres");
  const size_t n = spheres.size();
  std::vector<Eigen::Vector3d> p;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& s : spheres) {
    p.emplace_back(s.at(0).get<double>(), s.at(1).get<double>(), s.at(2).get<double>());
    c += p.back();
  }
  c /= static_cast<double>(n);
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  for (const auto& x : p) m += (x - c) * (x - c).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(m);
  const Eigen::Vector3d lambda = eig.eigenvalues();  // ascending
  if (lambda[2] <= 0) return;                        // all centres in one point: nothing to stretch
  if (lambda[1] > (1 - 1e-6) * lambda[2])
    throw InputError(kCommandLine, field_of("aspect_scale"),
                     "template '" + t.at("name").get<std::string>() +
                         "' has no single long axis (its centres' two largest second moments "
                         "are equal)");
  const Eigen::Vector3d axis = eig.eigenvectors().col(2);
  const double along = 1 + theta, across = 1 / std::sqrt(1 + theta);
  for (size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d d = p[k] - c;
    const double s = axis.dot(d);
    const Eigen::Vector3d q = c + along * s * axis + across * (d - s * axis);
    for (int i = 0; i < 3; ++i) spheres[k][i] = q[i];
  }
  t["source"] = t.value("source", std::string()) +
                fmt::format(
                    "; sphere centres stretched by --effect aspect_scale={} about their centroid: "
                    "x{} along the long axis of their second moment, x{:.6g} across, radii "
                    "unchanged (volume_error is that of the unstretched fill)",
                    theta, along, across);
}

void aspect_scale(json& run, double theta) {
  if (theta == 0) return;  // the stretch would still round the centres
  for (auto& t : run.at("templates")) stretch_template(t, theta);
}

void stiffness_scale(json& run, double theta) {
  json& k = run.at("time").at("stiffness_scale");
  set_number(k, k.get<double>() * std::pow(10.0, theta));
}

constexpr double kInf = std::numeric_limits<double>::infinity();

const std::vector<Effect> kFixedEffects{
    {"size_std",
     "relative sd of the kernel size factor (normal); replaces the variety's",
     "0 <= theta < 1/3",
     {0.0, 1.0 / 3, true, false},
     &size_std},
    {"wall_static_friction",
     "kernel-wall and kernel-floor static friction x (1 + theta)",
     "theta > -1",
     {-1.0, kInf, false, true},
     &wall_static_friction},
    {"wall_rolling_friction",
     "kernel-wall and kernel-floor rolling friction x (1 + theta)",
     "theta > -1",
     {-1.0, kInf, false, true},
     &wall_rolling_friction},
    {"cohesion",
     "kernel-kernel cohesion energy density k_c, J/m^3 (linear cohesion)",
     "theta >= 0",
     {0.0, kInf, true, true},
     &cohesion},
    {"aspect_scale",
     "sphere centres x(1+theta) along the long axis, x(1+theta)^-1/2 across",
     "theta > -0.5",
     {-0.5, kInf, false, true},
     &aspect_scale},
    {"stiffness_scale",
     "time.stiffness_scale x 10^theta (-1: ten times softer)",
     "-3 <= theta <= 1",
     {-3.0, 1.0, true, true},
     &stiffness_scale},
};

// A switch to every registered contact model but its kind's default; after the fixed effect
// `cohesion`, whose continuous strength switches the cohesion model on.
std::vector<Effect> all_effects() {
  std::vector<Effect> list;
  for (const Effect& e : kFixedEffects) {
    list.push_back(e);
    if (e.name != "cohesion") continue;
    for (const ContactKind kind : kContactKinds) {
      if (kind == ContactKind::kCohesion) continue;
      for (const ContactModelInfo& m : contact_models(kind)) {
        if (m.is_default) continue;
        const json entry = to_json(default_selection(kind, m.name));
        list.push_back({fmt::format("{}_model_{}", to_string(kind), m.name),
                        fmt::format("1: {} model '{}' ({})", to_string(kind), m.name, m.summary),
                        "theta = 0 or 1",
                        {0.0, 1.0, true, true, true},
                        [kind, entry](json& run, double theta) {
                          if (theta == 1) contact_entry(run, kind) = entry;
                        }});
      }
    }
  }
  return list;
}

const std::vector<Effect> kEffects = all_effects();

std::string known_names() {
  std::string s;
  for (const auto& e : kEffects) s += (s.empty() ? "" : ", ") + e.name;
  return s;
}

void check_range(const Effect& e, double theta) {
  if (!std::isfinite(theta) || !e.bounds.contains(theta))
    throw InputError(
        kCommandLine, field_of(e.name),
        fmt::format("theta = {} is out of range: {} needs {}", theta, e.name, e.range));
}

json bound(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

}  // namespace

bool ThetaRange::contains(double theta) const {
  if (switch_only) return theta == 0 || theta == 1;
  const bool above = lower_inclusive ? theta >= lower : theta > lower;
  const bool below = upper_inclusive ? theta <= upper : theta < upper;
  return above && below;
}

json effects_json() {
  json list = json::array();
  for (const auto& e : kEffects) {
    list.push_back({{"name", e.name},
                    {"meaning", e.meaning},
                    {"range", e.range},
                    {"lower", bound(e.bounds.lower)},
                    {"upper", bound(e.bounds.upper)},
                    {"lower_inclusive", e.bounds.lower_inclusive},
                    {"upper_inclusive", e.bounds.upper_inclusive},
                    {"switch", e.bounds.switch_only}});
  }
  return list;
}

const std::vector<Effect>& effects() {
  return kEffects;
}

const Effect& find_effect(const std::string& name) {
  for (const auto& e : kEffects)
    if (e.name == name) return e;
  throw InputError(kCommandLine, field_of(name),
                   "unknown effect '" + name + "' (known: " + known_names() + ")");
}

double parse_effect_value(const std::string& name, const std::string& text) {
  const Effect& e = find_effect(name);
  double v = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(v))
    throw InputError(kCommandLine, field_of(name),
                     "'" + text + "' is not a finite number: " + name + " needs " + e.range);
  check_range(e, v);
  return v;
}

void check_effects(const std::vector<std::pair<std::string, double>>& list) {
  std::set<std::string> seen;
  for (const auto& [name, theta] : list) {
    check_range(find_effect(name), theta);
    if (!seen.insert(name).second)
      throw InputError(kCommandLine, field_of(name), "given more than once");
  }
}

void apply_effects(json& run, const std::vector<std::pair<std::string, double>>& list) {
  check_effects(list);
  for (const auto& [name, theta] : list) find_effect(name).apply(run, theta == 0 ? 0.0 : theta);
}

std::string effects_help() {
  std::string s;
  for (const auto& e : kEffects)
    s += fmt::format("  {:<22} {}\n  {:<22} ({}, base model: 0)\n", e.name, e.meaning, "", e.range);
  return s;
}

}  // namespace repose::scenario
