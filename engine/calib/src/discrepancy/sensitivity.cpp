#include "repose/discrepancy/sensitivity.hpp"

#include <cmath>
#include <map>
#include <utility>

#include <fmt/core.h>

#include "repose/error.hpp"

namespace repose::discrepancy {
namespace {

using Replicate = std::pair<std::string, long>;  // (container, replicate)

std::map<Replicate, const RunRow*> index_base_rows(const RunTable& runs) {
  std::map<Replicate, const RunRow*> base;
  for (const auto& row : runs.rows) {
    if (row.parameter != kBaseParameter) continue;
    if (row.delta != 0.0) {
      throw InputError(
          runs.source, "delta",
          fmt::format("line {}: a base row must have delta 0, not {}", row.line, row.delta));
    }
    const auto [it, fresh] = base.emplace(Replicate{row.container, row.replicate}, &row);
    if (!fresh) {
      throw InputError(runs.source, "replicate",
                       fmt::format("line {}: base replicate {} of '{}' already on line {}",
                                   row.line, row.replicate, row.container, it->second->line));
    }
  }
  return base;
}

// Checks every perturbed row against its base row and returns the parameter's step.
double checked_delta(const RunTable& runs, const std::string& parameter,
                     const std::map<Replicate, const RunRow*>& base) {
  const RunRow* first = nullptr;
  for (const auto& row : runs.rows) {
    if (row.parameter != parameter) continue;
    if (!first) first = &row;
    if (row.delta == 0.0) {
      throw InputError(runs.source, "delta",
                       fmt::format("line {}: parameter '{}' has delta 0", row.line, parameter));
    }
    if (row.delta != first->delta) {
      throw InputError(runs.source, "delta",
                       fmt::format("line {}: parameter '{}' has delta {}, line {} has {}", row.line,
                                   parameter, row.delta, first->line, first->delta));
    }
    const auto b = base.find({row.container, row.replicate});
    if (b == base.end()) {
      throw InputError(runs.source, "parameter",
                       fmt::format("line {}: '{}' replicate {} of '{}' has no 'base' row with "
                                   "the same container and replicate to pair with",
                                   row.line, parameter, row.replicate, row.container));
    }
    if (b->second->seed != row.seed) {
      throw InputError(runs.source, "seed",
                       fmt::format("line {}: '{}' replicate {} of '{}' has seed {}, its base "
                                   "row on line {} has seed {}; finite differences need "
                                   "common seeds",
                                   row.line, parameter, row.replicate, row.container, row.seed,
                                   b->second->line, b->second->seed));
    }
  }
  return first->delta;
}

}  // namespace

bool Sensitivity::resolved(int i) const {
  return std::abs(change[i]) >= 2 * standard_error[i];
}

bool Sensitivity::any_resolved() const {
  for (int i = 0; i < change.size(); ++i) {
    if (resolved(i)) return true;
  }
  return false;
}

std::vector<Sensitivity> finite_difference_sensitivities(const RunTable& runs,
                                                         const std::vector<ObservableKey>& keys) {
  const auto base = index_base_rows(runs);
  std::vector<std::string> parameters;
  for (const auto& row : runs.rows) {
    if (row.parameter == kBaseParameter) continue;
    bool seen = false;
    for (const auto& p : parameters) seen = seen || p == row.parameter;
    if (!seen) parameters.push_back(row.parameter);
  }
  if (base.empty() && !parameters.empty()) {
    throw InputError(runs.source, "parameter",
                     "no 'base' rows: every perturbed run needs a common-seed base run");
  }
  std::vector<Sensitivity> out;
  const int n = static_cast<int>(keys.size());
  for (const auto& p : parameters) {
    Sensitivity s{p,
                  checked_delta(runs, p, base),
                  Eigen::VectorXd::Zero(n),
                  Eigen::VectorXd::Zero(n),
                  Eigen::VectorXi::Zero(n),
                  kFiniteDifferenceMethod,
                  std::nullopt};
    for (int i = 0; i < n; ++i) {
      std::vector<double> diffs;
      for (const auto& row : runs.rows) {
        if (row.parameter != p || row.container != keys[i].container) continue;
        const RunRow& b = *base.at({row.container, row.replicate});
        const auto v = row.values.find(keys[i].observable);
        const auto v0 = b.values.find(keys[i].observable);
        if (v != row.values.end() && v0 != b.values.end()) diffs.push_back(v->second - v0->second);
      }
      if (diffs.size() < 2) {
        if (!s.too_few_pairs) {
          s.too_few_pairs = InputError(
              runs.source, keys[i].observable,
              fmt::format("parameter '{}', container '{}': {} common-seed pair(s) with this "
                          "observable; at least two are needed for the sensitivity's standard "
                          "error",
                          p, keys[i].container, diffs.size()));
        }
        s.pairs[i] = static_cast<int>(diffs.size());
        continue;
      }
      const auto st = sample_stats(diffs);
      s.change[i] = st.mean;
      s.standard_error[i] = st.standard_error();
      s.pairs[i] = st.n;
    }
    out.push_back(std::move(s));
  }
  return out;
}

SensitivitySplit split_calibration(const std::vector<Sensitivity>& all,
                                   const std::vector<std::string>& calibration_names,
                                   const std::string& source) {
  SensitivitySplit split;
  for (const auto& name : calibration_names) {
    const Sensitivity* found = nullptr;
    for (const auto& s : all) found = s.parameter == name ? &s : found;
    if (!found) {
      throw InputError(source, "parameter",
                       fmt::format("no rows for calibration parameter '{}'", name));
    }
    if (found->too_few_pairs) throw *found->too_few_pairs;
    split.calibration.push_back(*found);
  }
  for (const auto& s : all) {
    bool calibration = false;
    for (const auto& name : calibration_names) calibration = calibration || s.parameter == name;
    if (!calibration) split.add_candidate(s);
  }
  return split;
}

void SensitivitySplit::add_candidate(Sensitivity s) {
  (s.too_few_pairs ? unmeasured : candidates).push_back(std::move(s));
}

Eigen::MatrixXd as_matrix(const std::vector<Sensitivity>& columns) {
  const Eigen::Index n = columns.empty() ? 0 : columns.front().change.size();
  Eigen::MatrixXd m(n, static_cast<Eigen::Index>(columns.size()));
  for (std::size_t j = 0; j < columns.size(); ++j)
    m.col(static_cast<Eigen::Index>(j)) = columns[j].change;
  return m;
}

}  // namespace repose::discrepancy
