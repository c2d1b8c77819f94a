#include "repose/discrepancy/surface_refit.hpp"

#include <stdexcept>

#include <Eigen/Dense>

namespace repose::discrepancy {
namespace {

constexpr int kGridPoints = 101;  // per factor: 1 % of the box, well inside one basin
constexpr int kMaxIterations = 100;

struct Objective {
  const Eigen::VectorXd& r;
  const Eigen::MatrixXd& w;
  const std::vector<analysis::QuadraticSurface>& surfaces;
  Eigen::VectorXd at_root;

  Eigen::VectorXd residual(const Eigen::Vector2d& x) const {
    Eigen::VectorXd out(r.size());
    for (Eigen::Index i = 0; i < r.size(); ++i)
      out[i] = r[i] - (surfaces[i].value(x[0], x[1]) - at_root[i]);
    return out;
  }
  double chi_square(const Eigen::Vector2d& x) const {
    const Eigen::VectorXd e = residual(x);
    return e.dot(w * e);
  }
  // d r(x) / d x = -grad f(x), one row per observable
  Eigen::MatrixXd jacobian(const Eigen::Vector2d& x) const {
    Eigen::MatrixXd j(r.size(), 2);
    for (Eigen::Index i = 0; i < r.size(); ++i) j.row(i) = -surfaces[i].gradient(x[0], x[1]);
    return j;
  }
};

Eigen::Vector2d clamp(const Eigen::Vector2d& x, const FactorBox& box) {
  return x.cwiseMax(box.lower).cwiseMin(box.upper);
}

}  // namespace

SurfaceRefit refit_on_surfaces(const Eigen::VectorXd& r, const Eigen::MatrixXd& weights,
                               const std::vector<analysis::QuadraticSurface>& surfaces,
                               const Eigen::Vector2d& root, const FactorBox& box) {
  const Eigen::Index n = r.size();
  if (static_cast<Eigen::Index>(surfaces.size()) != n || weights.rows() != n || weights.cols() != n)
    throw std::invalid_argument("surface refit: sizes of r, W and the surfaces differ");
  if (!(box.lower.array() < box.upper.array()).all())
    throw std::invalid_argument("surface refit: the box is empty");
  if ((root.array() < box.lower.array()).any() || (root.array() > box.upper.array()).any())
    throw std::invalid_argument("surface refit: the root lies outside the box");
  Objective f{r, weights, surfaces, Eigen::VectorXd(n)};
  for (Eigen::Index i = 0; i < n; ++i) f.at_root[i] = surfaces[i].value(root[0], root[1]);

  Eigen::Vector2d x = root;
  double best = f.chi_square(root);
  const Eigen::Vector2d span = box.upper - box.lower;
  for (int a = 0; a < kGridPoints; ++a) {
    for (int b = 0; b < kGridPoints; ++b) {
      const Eigen::Vector2d y =
          box.lower + Eigen::Vector2d(span[0] * a, span[1] * b) / (kGridPoints - 1);
      const double c = f.chi_square(y);
      if (c < best) {
        best = c;
        x = y;
      }
    }
  }

  // Projected Gauss-Newton: a factor at a bound whose descent direction points out of the box
  // is held there, the step is solved for the others, and halved until chi^2 decreases.
  SurfaceRefit out;
  for (; out.iterations < kMaxIterations; ++out.iterations) {
    const Eigen::VectorXd e = f.residual(x);
    const Eigen::MatrixXd j = f.jacobian(x);
    const Eigen::Vector2d descent = -(j.transpose() * (weights * e));  // -grad of chi^2 / 2
    Eigen::Array2i free = Eigen::Array2i::Ones();
    for (int k = 0; k < 2; ++k) {
      const double room = 1e-12 * span[k];
      if ((x[k] <= box.lower[k] + room && descent[k] <= 0) ||
          (x[k] >= box.upper[k] - room && descent[k] >= 0))
        free[k] = 0;
    }
    if (free.sum() == 0) break;
    Eigen::Matrix2d h = j.transpose() * weights * j;
    Eigen::Vector2d g = descent;
    for (int k = 0; k < 2; ++k) {
      if (free[k]) continue;
      h.row(k).setZero();
      h.col(k).setZero();
      h(k, k) = 1;
      g[k] = 0;
    }
    const Eigen::Vector2d step = h.ldlt().solve(g);
    double t = 1;
    Eigen::Vector2d next = clamp(x + step, box);
    double c = f.chi_square(next);
    while (c > best && t > 1e-10) {
      t /= 2;
      next = clamp(x + t * step, box);
      c = f.chi_square(next);
    }
    if (c > best) break;
    const bool converged = (next - x).cwiseAbs().maxCoeff() <= 1e-12 * span.maxCoeff();
    x = next;
    best = c;
    if (converged) break;
  }
  out.point = x;
  out.residual = f.residual(x);
  out.chi_square = best;
  for (int k = 0; k < 2; ++k)
    out.on_boundary = out.on_boundary || x[k] <= box.lower[k] || x[k] >= box.upper[k];
  return out;
}

}  // namespace repose::discrepancy
