#include "repose/analysis/anova.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/core.h>
#include <gsl/gsl_cdf.h>
#include <Eigen/QR>

namespace repose::analysis {
namespace {

std::vector<double> distinct_levels(const std::vector<Observation>& data, double Observation::*x) {
  std::vector<double> levels;
  for (const auto& o : data) levels.push_back(o.*x);
  std::sort(levels.begin(), levels.end());
  levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
  return levels;
}

int level_index(const std::vector<double>& levels, double v) {
  return static_cast<int>(std::lower_bound(levels.begin(), levels.end(), v) - levels.begin());
}

// Residual SS of a least-squares fit on indicator columns (treatment coding: level 0 is the
// reference, so the columns stay independent when an intercept is present).
double residual_ss(const Eigen::MatrixXd& X, const Eigen::VectorXd& y) {
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(X);
  const Eigen::VectorXd beta = qr.solve(y);
  return (y - X * beta).squaredNorm();
}

AnovaRow make_row(std::string source, int df, double ss) {
  AnovaRow r;
  r.source = std::move(source);
  r.df = df;
  r.ss = std::max(0.0, ss);
  if (df > 0) r.ms = r.ss / df;
  return r;
}

void add_test(AnovaRow& row, const AnovaRow& error) {
  if (!row.ms || !error.ms || *error.ms <= 0) return;
  row.f = *row.ms / *error.ms;
  row.p = gsl_cdf_fdist_Q(*row.f, row.df, error.df);
}

}  // namespace

TwoWayAnova two_way_anova(const std::vector<Observation>& data) {
  const auto a_levels = distinct_levels(data, &Observation::x1);
  const auto b_levels = distinct_levels(data, &Observation::x2);
  const int a = static_cast<int>(a_levels.size());
  const int b = static_cast<int>(b_levels.size());
  const int n = static_cast<int>(data.size());
  if (a < 2 || b < 2) {
    throw std::invalid_argument(
        fmt::format("two-way ANOVA needs two or more levels of each factor; got {} x {}", a, b));
  }
  std::vector<int> cell_count(static_cast<std::size_t>(a * b), 0);
  Eigen::VectorXd y(n);
  std::vector<int> ia(n), ib(n);
  for (int i = 0; i < n; ++i) {
    ia[i] = level_index(a_levels, data[i].x1);
    ib[i] = level_index(b_levels, data[i].x2);
    ++cell_count[static_cast<std::size_t>(ia[i] * b + ib[i])];
    y[i] = data[i].y;
  }
  for (int i = 0; i < a; ++i) {
    for (int j = 0; j < b; ++j) {
      if (cell_count[static_cast<std::size_t>(i * b + j)] == 0) {
        throw std::invalid_argument(
            fmt::format("two-way ANOVA with interaction needs every cell; none at x1 = {}, x2 = {}",
                        a_levels[i], b_levels[j]));
      }
    }
  }

  // Columns: intercept | A (a-1) | B (b-1) | AB ((a-1)(b-1)).
  const int cols = 1 + (a - 1) + (b - 1) + (a - 1) * (b - 1);
  Eigen::MatrixXd X = Eigen::MatrixXd::Zero(n, cols);
  for (int r = 0; r < n; ++r) {
    X(r, 0) = 1;
    if (ia[r] > 0) X(r, ia[r]) = 1;
    if (ib[r] > 0) X(r, (a - 1) + ib[r]) = 1;
    if (ia[r] > 0 && ib[r] > 0) X(r, a + (b - 1) + (ia[r] - 1) * (b - 1) + (ib[r] - 1)) = 1;
  }
  const auto columns = [&](std::initializer_list<std::pair<int, int>> blocks) {
    int width = 0;
    for (auto [start, count] : blocks) width += count;
    Eigen::MatrixXd M(n, width);
    int at = 0;
    for (auto [start, count] : blocks) {
      M.middleCols(at, count) = X.middleCols(start, count);
      at += count;
    }
    return M;
  };
  const std::pair<int, int> intercept{0, 1}, block_a{1, a - 1}, block_b{a, b - 1},
      block_ab{a + b - 1, (a - 1) * (b - 1)};
  const double sse_a = residual_ss(columns({intercept, block_a}), y);
  const double sse_b = residual_ss(columns({intercept, block_b}), y);
  const double sse_additive = residual_ss(columns({intercept, block_a, block_b}), y);
  const double sse_full = residual_ss(columns({intercept, block_a, block_b, block_ab}), y);
  const double sst = (y.array() - y.mean()).square().sum();

  TwoWayAnova t;
  t.levels_a = a;
  t.levels_b = b;
  t.observations = n;
  t.factor_a = make_row("A (x1)", a - 1, sse_b - sse_additive);
  t.factor_b = make_row("B (x2)", b - 1, sse_a - sse_additive);
  t.interaction = make_row("interaction", (a - 1) * (b - 1), sse_additive - sse_full);
  t.model = make_row("model", a * b - 1, sst - sse_full);
  // With one observation per cell the full model interpolates: the error SS is rounding only.
  t.error = make_row("error", n - a * b, n == a * b ? 0.0 : sse_full);
  t.corrected_total = make_row("corrected total", n - 1, sst);
  t.corrected_total.ms.reset();
  for (AnovaRow* row : {&t.factor_a, &t.factor_b, &t.interaction, &t.model}) {
    add_test(*row, t.error);
  }
  return t;
}

}  // namespace repose::analysis
