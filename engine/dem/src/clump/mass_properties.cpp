#include "repose/clump/mass_properties.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Eigenvalues>

namespace repose {

MassProperties union_mass_properties(const std::vector<Sphere>& spheres, double density,
                                     int cells_per_radius) {
  if (spheres.empty()) throw std::invalid_argument("union_mass_properties: no spheres");
  double rmin = spheres.front().radius;
  Vec3 lo = spheres.front().center, hi = lo;
  for (const auto& s : spheres) {
    if (!(s.radius > 0)) throw std::invalid_argument("union_mass_properties: radius <= 0");
    rmin = std::min(rmin, s.radius);
    lo = lo.cwiseMin(s.center - Vec3::Constant(s.radius));
    hi = hi.cwiseMax(s.center + Vec3::Constant(s.radius));
  }
  const double h = rmin / cells_per_radius;
  const int nx = static_cast<int>(std::ceil((hi.x() - lo.x()) / h));
  const int ny = static_cast<int>(std::ceil((hi.y() - lo.y()) / h));
  const double a = h * h;  // column cross-section

  // Moments of the indicator function: 1, x, y, z, xx, yy, zz, xy, xz, yz.
  double m0 = 0, mx = 0, my = 0, mz = 0, mxx = 0, myy = 0, mzz = 0, mxy = 0, mxz = 0, myz = 0;
  std::vector<std::pair<double, double>> chords;
  for (int i = 0; i < nx; ++i) {
    const double x = lo.x() + (i + 0.5) * h;
    for (int j = 0; j < ny; ++j) {
      const double y = lo.y() + (j + 0.5) * h;
      chords.clear();
      for (const auto& s : spheres) {
        const double d2 =
            (x - s.center.x()) * (x - s.center.x()) + (y - s.center.y()) * (y - s.center.y());
        const double r2 = s.radius * s.radius;
        if (d2 >= r2) continue;
        const double half = std::sqrt(r2 - d2);
        chords.emplace_back(s.center.z() - half, s.center.z() + half);
      }
      if (chords.empty()) continue;
      std::sort(chords.begin(), chords.end());
      double l0 = 0, l1 = 0, l2 = 0;  // integrals of 1, z, z^2 along the merged chords
      double z0 = chords[0].first, z1 = chords[0].second;
      auto flush = [&](double u, double v) {
        l0 += v - u;
        l1 += 0.5 * (v * v - u * u);
        l2 += (v * v * v - u * u * u) / 3.0;
      };
      for (size_t k = 1; k < chords.size(); ++k) {
        if (chords[k].first <= z1) {
          z1 = std::max(z1, chords[k].second);
        } else {
          flush(z0, z1);
          z0 = chords[k].first;
          z1 = chords[k].second;
        }
      }
      flush(z0, z1);
      // Midpoint rule in x-y; x^2 and y^2 carry the cell's own second moment h^2/12.
      m0 += a * l0;
      mx += a * x * l0;
      my += a * y * l0;
      mz += a * l1;
      mxx += a * (x * x + h * h / 12.0) * l0;
      myy += a * (y * y + h * h / 12.0) * l0;
      mzz += a * l2;
      mxy += a * x * y * l0;
      mxz += a * x * l1;
      myz += a * y * l1;
    }
  }
  MassProperties p;
  p.volume = m0;
  p.mass = density * m0;
  const Vec3 c(mx / m0, my / m0, mz / m0);
  p.center_of_mass = c;
  // Second moments about the centre of mass.
  const double cxx = mxx - m0 * c.x() * c.x(), cyy = myy - m0 * c.y() * c.y(),
               czz = mzz - m0 * c.z() * c.z();
  const double cxy = mxy - m0 * c.x() * c.y(), cxz = mxz - m0 * c.x() * c.z(),
               cyz = myz - m0 * c.y() * c.z();
  Mat3 I;
  I << cyy + czz, -cxy, -cxz,  //
      -cxy, cxx + czz, -cyz,   //
      -cxz, -cyz, cxx + cyy;
  p.inertia = density * I;
  return p;
}

PrincipalAxes principal_axes(const Mat3& inertia) {
  Eigen::SelfAdjointEigenSolver<Mat3> es(inertia);
  PrincipalAxes pa;
  pa.moments = es.eigenvalues();
  pa.rotation = es.eigenvectors();
  if (pa.rotation.determinant() < 0) pa.rotation.col(2) *= -1.0;
  return pa;
}

}  // namespace repose
