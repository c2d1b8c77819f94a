#include "analysis/polynomial.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/core.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_poly.h>

namespace repose::analysis {
namespace {

// GSL's default handler aborts the process; a failed eigenvalue iteration must become an
// exception instead. Restores whatever handler was installed before.
class GslErrorsReturned {
 public:
  GslErrorsReturned() : previous_(gsl_set_error_handler_off()) {}
  ~GslErrorsReturned() { gsl_set_error_handler(previous_); }
  GslErrorsReturned(const GslErrorsReturned&) = delete;
  GslErrorsReturned& operator=(const GslErrorsReturned&) = delete;

 private:
  gsl_error_handler_t* previous_;
};

}  // namespace

Polynomial operator+(const Polynomial& p, const Polynomial& q) {
  Polynomial r(std::max(p.size(), q.size()), 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) r[i] += p[i];
  for (std::size_t i = 0; i < q.size(); ++i) r[i] += q[i];
  return r;
}

Polynomial operator-(const Polynomial& p, const Polynomial& q) {
  return p + (-1.0) * q;
}

Polynomial operator*(const Polynomial& p, const Polynomial& q) {
  if (p.empty() || q.empty()) return {};
  Polynomial r(p.size() + q.size() - 1, 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = 0; j < q.size(); ++j) r[i + j] += p[i] * q[j];
  }
  return r;
}

Polynomial operator*(double s, const Polynomial& p) {
  Polynomial r = p;
  for (double& c : r) c *= s;
  return r;
}

double evaluate(const Polynomial& p, double x) {
  double v = 0;
  for (auto it = p.rbegin(); it != p.rend(); ++it) v = v * x + *it;
  return v;
}

double max_abs_coefficient(const Polynomial& p) {
  double m = 0;
  for (double c : p) m = std::max(m, std::abs(c));
  return m;
}

Polynomial trimmed(Polynomial p, double scale, double relative_tolerance) {
  while (!p.empty() && std::abs(p.back()) <= relative_tolerance * scale) p.pop_back();
  return p;
}

std::vector<double> real_roots(const Polynomial& p, double imaginary_tolerance) {
  if (p.empty()) throw std::invalid_argument("real_roots: the zero polynomial has every root");
  if (p.back() == 0.0) throw std::invalid_argument("real_roots: leading coefficient is zero");
  const std::size_t degree = p.size() - 1;
  std::vector<double> roots;
  if (degree == 0) return roots;
  if (degree == 1) return {-p[0] / p[1]};
  std::vector<double> z(2 * degree);
  {
    GslErrorsReturned guard;
    gsl_poly_complex_workspace* w = gsl_poly_complex_workspace_alloc(p.size());
    const int status = gsl_poly_complex_solve(p.data(), p.size(), w, z.data());
    gsl_poly_complex_workspace_free(w);
    if (status != GSL_SUCCESS) {
      throw std::runtime_error(
          fmt::format("polynomial root finding failed: {}", gsl_strerror(status)));
    }
  }
  for (std::size_t i = 0; i < degree; ++i) {
    const double re = z[2 * i];
    const double im = z[2 * i + 1];
    if (std::abs(im) <= imaginary_tolerance * std::max(1.0, std::hypot(re, im))) {
      roots.push_back(re);
    }
  }
  std::sort(roots.begin(), roots.end());
  return roots;
}

}  // namespace repose::analysis
