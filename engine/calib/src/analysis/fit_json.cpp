#include "repose/analysis/fit_json.hpp"

#include <cmath>

#include <fmt/core.h>

#include "repose/error.hpp"

namespace repose::analysis {
namespace {

using nlohmann::json;

json optional_number(const std::optional<double>& v) {
  if (!v || !std::isfinite(*v)) return nullptr;
  return *v;
}

json vector_json(const QuadraticCoefficients& v) {
  json a = json::array();
  for (int i = 0; i < kQuadraticTerms; ++i) a.push_back(v[i]);
  return a;
}

json row_json(const AnovaRow& r) {
  return {{"source", r.source},
          {"df", r.df},
          {"ss", r.ss},
          {"ms", optional_number(r.ms)},
          {"f", optional_number(r.f)},
          {"p", optional_number(r.p)}};
}

double number_at(const json& v, const std::string& file, const std::string& field) {
  if (!v.is_number()) throw InputError(file, field, "expected a number");
  return v.get<double>();
}

}  // namespace

json to_json(const QuadraticFit& fit) {
  json cov = json::array();
  for (int i = 0; i < kQuadraticTerms; ++i) {
    json row = json::array();
    for (int j = 0; j < kQuadraticTerms; ++j) row.push_back((*fit.surface.covariance)(i, j));
    cov.push_back(row);
  }
  json lof = nullptr;
  if (fit.lack_of_fit) {
    const auto& t = *fit.lack_of_fit;
    lof = {{"ss_lack_of_fit", t.ss_lack_of_fit}, {"df_lack_of_fit", t.df_lack_of_fit},
           {"ss_pure_error", t.ss_pure_error},   {"df_pure_error", t.df_pure_error},
           {"f", optional_number(t.f)},          {"p", optional_number(t.p)}};
  }
  return {{"terms", kQuadraticTermNames},
          {"coefficients", vector_json(fit.surface.coefficients)},
          {"standard_errors", vector_json(fit.standard_errors)},
          {"t_values", vector_json(fit.t_values())},
          {"p_values", vector_json(fit.p_values())},
          {"covariance", cov},
          {"residual_ss", fit.residual_ss},
          {"residual_dof", fit.residual_dof},
          {"residual_variance", fit.residual_variance},
          {"total_ss", fit.total_ss},
          {"r_squared", fit.r_squared},
          {"adjusted_r_squared", fit.adjusted_r_squared},
          {"observations", fit.observations},
          {"distinct_points", fit.distinct_points},
          {"lack_of_fit", lof}};
}

json to_json(const TwoWayAnova& a) {
  return {{"levels_a", a.levels_a},
          {"levels_b", a.levels_b},
          {"observations", a.observations},
          {"sums_of_squares", "type II"},
          {"factor_a", row_json(a.factor_a)},
          {"factor_b", row_json(a.factor_b)},
          {"interaction", row_json(a.interaction)},
          {"model", row_json(a.model)},
          {"error", row_json(a.error)},
          {"corrected_total", row_json(a.corrected_total)}};
}

QuadraticSurface surface_from_fit_json(const json& doc, const std::string& file) {
  if (!doc.is_object() || !doc.contains("surface") || !doc["surface"].is_object()) {
    throw InputError(file, "surface", "missing object (is this a `repose fit` output?)");
  }
  const json& s = doc["surface"];
  QuadraticSurface surface;
  if (!s.contains("coefficients") || !s["coefficients"].is_array() ||
      s["coefficients"].size() != kQuadraticTerms) {
    throw InputError(file, "surface.coefficients",
                     fmt::format("expected an array of {} numbers", kQuadraticTerms));
  }
  for (int i = 0; i < kQuadraticTerms; ++i) {
    surface.coefficients[i] =
        number_at(s["coefficients"][i], file, fmt::format("surface.coefficients[{}]", i));
  }
  if (s.contains("covariance") && !s["covariance"].is_null()) {
    const json& c = s["covariance"];
    if (!c.is_array() || c.size() != kQuadraticTerms) {
      throw InputError(file, "surface.covariance", "expected a 6x6 array");
    }
    QuadraticCovariance cov;
    for (int i = 0; i < kQuadraticTerms; ++i) {
      if (!c[i].is_array() || c[i].size() != kQuadraticTerms) {
        throw InputError(file, fmt::format("surface.covariance[{}]", i), "expected 6 numbers");
      }
      for (int j = 0; j < kQuadraticTerms; ++j) {
        cov(i, j) = number_at(c[i][j], file, fmt::format("surface.covariance[{}][{}]", i, j));
      }
    }
    surface.covariance = cov;
  }
  return surface;
}

}  // namespace repose::analysis
