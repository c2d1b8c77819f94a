#include "repose/shapes/kernel_shapes.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

namespace repose::shapes {
namespace {

// Composite Simpson on [0, 1]; the integrands below have square-root ends, which this resolves
// to ~1e-8 relative at n = 20000.
template <class F>
double integrate01(F f, int n = 20000) {
  const double h = 1.0 / n;
  double s = f(0.0) + f(1.0);
  for (int i = 1; i < n; ++i) s += f(i * h) * (i % 2 ? 4.0 : 2.0);
  return s * h / 3.0;
}

// Near-round kernel: the ellipsoid with semi-axes L/2, W/2, T/2.
class Spheroid final : public Solid {
 public:
  explicit Spheroid(const Vec3& size) : a_(size / 2) {}
  bool contains(const Vec3& p) const override { return p.cwiseQuotient(a_).squaredNorm() <= 1; }
  Box bounds() const override { return {-a_, a_}; }
  std::optional<double> exact_volume() const override { return 4.0 / 3.0 * M_PI * a_.prod(); }

 private:
  Vec3 a_;
};

// Flat kernel: elliptic outline in x-y, and through the thickness the superellipse
// rho^n + |z/c|^n <= 1 with n = 3, i.e. nearly flat faces and a rounded rim. An ellipsoid would
// make the faces domed and the kernel too thin at its rim.
class Oblate final : public Solid {
 public:
  static constexpr double n = 3.0;
  explicit Oblate(const Vec3& size) : a_(size / 2) {}
  bool contains(const Vec3& p) const override {
    const Vec3 q = p.cwiseQuotient(a_).cwiseAbs();
    const double rho2 = q.x() * q.x() + q.y() * q.y();
    return std::pow(rho2, n / 2) + std::pow(q.z(), n) <= 1;
  }
  Box bounds() const override { return {-a_, a_}; }
  // V = 2 pi a b c int_0^1 (1 - t^n)^(2/n) dt = 2 pi a b c B(1/n, 2/n + 1) / n.
  std::optional<double> exact_volume() const override {
    return 2 * M_PI * a_.prod() * std::beta(1 / n, 2 / n + 1) / n;
  }

 private:
  Vec3 a_;
};

// Dent ("horse tooth") kernel: a wedge. Along the length u = (x + L/2)/L runs from the tip
// (u = 0, where the kernel sat on the cob) to the crown (u = 1). Width and thickness grow
// linearly from the tip (45 % and 70 % of their maxima) to the crown, and both ends are rounded
// by elliptic caps (the crown over its last 25 % of length, the tip over its first 20 %). Each
// cross-section is the superellipse |y/w|^m + |z/t|^m <= 1, m = 2.5: flat faces, rounded edges.
// The dent in the crown (~0.5 mm deep) is below what 10-40 spheres resolve and is left out.
class HorseTooth final : public Solid {
 public:
  static constexpr double tip_width = 0.45, tip_thickness = 0.70;
  static constexpr double crown_cap = 0.25, tip_cap = 0.20, m = 2.5;

  explicit HorseTooth(const Vec3& size) : size_(size) {
    double gw = 0, gt = 0;
    for (int i = 0; i <= 200000; ++i) {
      const double u = i / 200000.0;
      gw = std::max(gw, width_profile(u));
      gt = std::max(gt, thickness_profile(u));
    }
    w_scale_ = size.y() / 2 / gw;
    t_scale_ = size.z() / 2 / gt;
  }
  bool contains(const Vec3& p) const override {
    const double u = p.x() / size_.x() + 0.5;
    if (u <= 0 || u >= 1) return false;
    const double w = w_scale_ * width_profile(u), t = t_scale_ * thickness_profile(u);
    return std::pow(std::abs(p.y()) / w, m) + std::pow(std::abs(p.z()) / t, m) <= 1;
  }
  Box bounds() const override { return {-size_ / 2, size_ / 2}; }
  // Section area of the superellipse: 4 w t Gamma(1 + 1/m)^2 / Gamma(1 + 2/m).
  std::optional<double> exact_volume() const override {
    const double k = 4 * std::pow(std::tgamma(1 + 1 / m), 2) / std::tgamma(1 + 2 / m);
    const double s = integrate01([&](double u) {
      return k * w_scale_ * width_profile(u) * t_scale_ * thickness_profile(u);
    });
    return s * size_.x();
  }

 private:
  static double caps(double u) {
    double e = 1;
    if (u > 1 - crown_cap)
      e *= std::sqrt(std::max(0.0, 1 - std::pow((u - 1 + crown_cap) / crown_cap, 2)));
    if (u < tip_cap) e *= std::sqrt(std::max(0.0, 1 - std::pow((tip_cap - u) / tip_cap, 2)));
    return e;
  }
  static double width_profile(double u) { return (tip_width + (1 - tip_width) * u) * caps(u); }
  static double thickness_profile(double u) {
    return (tip_thickness + (1 - tip_thickness) * u) * caps(u);
  }
  Vec3 size_;
  double w_scale_ = 1, t_scale_ = 1;
};

// Round-crowned kernel on a conical body: the convex hull of a crown sphere (radius 1) and a tip
// sphere (radius 0.3) 1.6 apart, so the cone meets both spheres tangentially (half-angle 26 deg),
// then stretched per axis to L x W x T.
class SphericalCone final : public Solid {
 public:
  static constexpr double R = 1.0, r = 0.3, D = 1.6;
  explicit SphericalCone(const Vec3& size)
      : s_(size.x() / (R + D + r), size.y() / (2 * R), size.z() / (2 * R)), size_(size) {}
  bool contains(const Vec3& p) const override {
    // Axial coordinate from the crown-sphere centre toward the tip (-x), radial distance.
    const double x0 = (R - D - r) / 2;  // normalised x of the box centre
    const double axial = -(p.x() / s_.x() + x0);
    const double radial = std::hypot(p.y() / s_.y(), p.z() / s_.z());
    const double b = (R - r) / D, a = std::sqrt(1 - b * b);
    const double k = -b * radial + a * axial;
    if (k < 0) return std::hypot(radial, axial) <= R;
    if (k > a * D) return std::hypot(radial, axial - D) <= r;
    return a * radial + b * axial <= R;
  }
  Box bounds() const override { return {-size_ / 2, size_ / 2}; }
  // Crown-sphere piece + tangent frustum + tip-sphere piece, times the stretch.
  std::optional<double> exact_volume() const override {
    const double b = (R - r) / D, a = std::sqrt(1 - b * b);
    const double v1 = M_PI * (R * R * (R * b + R) - (std::pow(R * b, 3) + std::pow(R, 3)) / 3);
    const double len = D + r * b - R * b, r1 = R * a, r2 = r * a;
    const double v2 = M_PI * len / 3 * (r1 * r1 + r1 * r2 + r2 * r2);
    const double v3 = M_PI * (r * r * (r - r * b) - (std::pow(r, 3) - std::pow(r * b, 3)) / 3);
    return (v1 + v2 + v3) * s_.prod();
  }

 private:
  Vec3 s_, size_;
};

// Misshapen kernel (the crooked ones from the ends of the ear): a main ellipsoid yawed by 12 deg
// fused with a shoulder lobe set off to one side and up, turned 35 deg about z and 20 deg about
// x. No mirror plane survives. The union's box is mapped onto L x W x T per axis.
class Irregular final : public Solid {
 public:
  explicit Irregular(const Vec3& size) : size_(size) {
    using Eigen::AngleAxisd;
    parts_[0] = {Vec3(0, 0, 0), Vec3(1.0, 0.72, 0.42),
                 AngleAxisd(12 * M_PI / 180, Vec3::UnitZ()).toRotationMatrix()};
    parts_[1] = {
        Vec3(0.55, 0.30, 0.12), Vec3(0.55, 0.45, 0.36),
        (AngleAxisd(35 * M_PI / 180, Vec3::UnitZ()) * AngleAxisd(20 * M_PI / 180, Vec3::UnitX()))
            .toRotationMatrix()};
    Vec3 lo = Vec3::Constant(1e300), hi = -lo;
    for (const auto& e : parts_) {
      // Half-extent of a rotated ellipsoid along axis i: sqrt(sum_j (Q_ij s_j)^2).
      const Vec3 half = (e.rot * e.semi.asDiagonal()).rowwise().norm();
      lo = lo.cwiseMin(e.center - half);
      hi = hi.cwiseMax(e.center + half);
    }
    mid_ = (lo + hi) / 2;
    scale_ = size.cwiseQuotient(hi - lo);
  }
  bool contains(const Vec3& p) const override {
    const Vec3 q = p.cwiseQuotient(scale_) + mid_;
    for (const auto& e : parts_)
      if ((e.rot.transpose() * (q - e.center)).cwiseQuotient(e.semi).squaredNorm() <= 1)
        return true;
    return false;
  }
  Box bounds() const override { return {-size_ / 2, size_ / 2}; }

 private:
  struct Ellipsoid {
    Vec3 center, semi;
    Mat3 rot;
  };
  std::array<Ellipsoid, 2> parts_;
  Vec3 size_, mid_, scale_;
};

}  // namespace

const std::vector<std::string>& shape_class_names() {
  static const std::vector<std::string> names{"horse_tooth", "spherical_cone", "spheroid", "oblate",
                                              "irregular"};
  return names;
}

std::optional<ShapeClass> parse_shape_class(std::string_view name) {
  const auto& n = shape_class_names();
  for (size_t i = 0; i < n.size(); ++i)
    if (n[i] == name) return static_cast<ShapeClass>(i);
  return std::nullopt;
}

std::string to_string(ShapeClass c) {
  return shape_class_names()[static_cast<size_t>(c)];
}

std::unique_ptr<Solid> make_kernel_solid(ShapeClass c, const Vec3& size) {
  if (!(size.minCoeff() > 0) || !size.allFinite())
    throw std::invalid_argument("kernel size must be three positive lengths");
  switch (c) {
    case ShapeClass::horse_tooth:
      return std::make_unique<HorseTooth>(size);
    case ShapeClass::spherical_cone:
      return std::make_unique<SphericalCone>(size);
    case ShapeClass::spheroid:
      return std::make_unique<Spheroid>(size);
    case ShapeClass::oblate:
      return std::make_unique<Oblate>(size);
    case ShapeClass::irregular:
      return std::make_unique<Irregular>(size);
  }
  throw std::invalid_argument("unknown shape class");
}

}  // namespace repose::shapes
