#include "repose/measure/flank_fit.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/core.h>

#include "repose/measure/measurement_error.hpp"

namespace repose::measure {

std::vector<double> running_median(const std::vector<double>& v, int window) {
  const long half = std::max(0, window / 2);
  const long n = static_cast<long>(v.size());
  std::vector<double> out(v.size()), buf;
  for (long i = 0; i < n; ++i) {
    buf.assign(v.begin() + std::max(0L, i - half), v.begin() + std::min(n, i + half + 1));
    auto mid = buf.begin() + static_cast<long>(buf.size() / 2);
    std::nth_element(buf.begin(), mid, buf.end());
    out[static_cast<std::size_t>(i)] = *mid;
  }
  return out;
}

namespace {

struct LineFit {
  double slope, intercept, slope_se, r2, residual_rms;
};

// Ordinary least squares of height on u over the bins idx (at least 3).
LineFit fit_line(const Profile& p, const std::vector<std::size_t>& idx) {
  double su = 0, sz = 0;
  for (auto i : idx) {
    su += p.centre(i);
    sz += p.height[i];
  }
  const double m = static_cast<double>(idx.size());
  const double mu = su / m, mz = sz / m;
  double suu = 0, suz = 0, szz = 0;
  for (auto i : idx) {
    const double du = p.centre(i) - mu, dz = p.height[i] - mz;
    suu += du * du;
    suz += du * dz;
    szz += dz * dz;
  }
  LineFit l;
  l.slope = suz / suu;
  l.intercept = mz - l.slope * mu;
  const double rss = std::max(0.0, szz - l.slope * suz);
  l.slope_se = std::sqrt(rss / (m - 2) / suu);
  l.r2 = szz > 0 ? 1 - rss / szz : 0;
  l.residual_rms = std::sqrt(rss / m);
  return l;
}

// Raised inside fit_in_band when the band holds fewer than min_points bins, so that fit_flank can
// widen the band; any other failure is a MeasurementError and ends the fit.
struct TooFewBins {
  std::string message;
};

FlankFit fit_in_band(const Profile& p, int direction, const FlankOptions& o,
                     const std::string& name, double band_low, double band_high) {
  auto fail = [&](const std::string& why) { throw MeasurementError("", name, why); };
  const long n = static_cast<long>(p.size());
  if (n == 0) fail("empty profile");
  const int window = 2 * static_cast<int>(std::lround(o.smoothing / p.bin_width / 2)) + 1;
  const auto sm = running_median(p.height, window);

  FlankFit f;
  f.name = name;
  for (long i = 0; i < n; ++i)
    f.profile.emplace_back(p.centre(static_cast<std::size_t>(i)),
                           p.height[static_cast<std::size_t>(i)]);
  const long crest = std::max_element(sm.begin(), sm.end()) - sm.begin();
  const double H = sm[static_cast<std::size_t>(crest)];
  f.crest_u = p.centre(static_cast<std::size_t>(crest));
  f.heap_height = H;
  if (H < o.min_height)
    fail(
        fmt::format("heap height {:.4f} m in the slice is below {:.4f} m (two kernel sizes): a "
                    "flat bed, not a heap",
                    H, o.min_height));
  const double z_hi = band_high * H, z_lo = band_low * H;
  f.fit_z_range = {z_lo, z_hi};
  f.fit_band = {band_low, band_high};

  long top = -1, toe = -1;  // first fitted bin, one past the last
  for (long i = crest; i >= 0 && i < n; i += direction) {
    const double h = sm[static_cast<std::size_t>(i)];
    if (top < 0 && h < z_hi) top = i;
    if (top >= 0 && h < z_lo) {
      toe = i;
      break;
    }
  }
  if (top < 0)
    fail(
        fmt::format("no flank: walking {} from the crest at u = {:.4f} m the surface never drops "
                    "below {:.0f} % of the heap height",
                    direction > 0 ? "toward +u" : "toward -u", f.crest_u, 100 * band_high));
  if (toe < 0) toe = direction > 0 ? n : -1;

  const long margin = static_cast<long>(std::floor(o.edge_margin / p.bin_width + 1e-9));
  auto fittable = [&](long i) { return i >= margin && i < n - margin; };
  std::vector<std::size_t> idx;
  for (long i = top; i != toe; i += direction)
    if (fittable(i)) idx.push_back(static_cast<std::size_t>(i));
  auto too_few = [&] {
    throw TooFewBins{
        fmt::format("the flank between {:.0f} % and {:.0f} % of the heap height spans {} bins, "
                    "fewer than {}",
                    100 * band_low, 100 * band_high, idx.size(), o.min_points)};
  };
  if (static_cast<int>(idx.size()) < o.min_points) too_few();
  LineFit line = fit_line(p, idx);

  // The crossings of the smoothed profile sit where its noise happens to dip, which biases the
  // ends of the fit (a dip at the top end flattens the line). The band is therefore re-cut where
  // the fitted line itself crosses band_high * H and band_low * H, and the line refitted until
  // the selection no longer changes.
  for (int iter = 0; iter < 20 && line.slope * direction < 0; ++iter) {
    const double u_a = (z_hi - line.intercept) / line.slope;
    const double u_b = (z_lo - line.intercept) / line.slope;
    std::vector<std::size_t> next;
    for (long i = crest; i >= 0 && i < n; i += direction) {
      const double u = p.centre(static_cast<std::size_t>(i));
      if (direction * (u - u_a) >= 0 && direction * (u - u_b) <= 0 && fittable(i))
        next.push_back(static_cast<std::size_t>(i));
    }
    if (next == idx) break;
    idx = std::move(next);
    if (static_cast<int>(idx.size()) < o.min_points) too_few();
    line = fit_line(p, idx);
  }

  f.slope = line.slope;
  f.intercept = line.intercept;
  f.slope_se = line.slope_se;
  f.r2 = line.r2;
  f.residual_rms = line.residual_rms;
  f.points = static_cast<int>(idx.size());
  f.fit_u_range = {std::min(p.centre(idx.front()), p.centre(idx.back())),
                   std::max(p.centre(idx.front()), p.centre(idx.back()))};
  f.angle_deg = std::atan(std::abs(f.slope)) * 180 / M_PI;
  f.angle_se_deg = f.slope_se / (1 + f.slope * f.slope) * 180 / M_PI;
  if (f.slope * direction >= 0 || std::abs(f.slope) < 2 * f.slope_se)
    fail(
        fmt::format("the fitted slope {:.4f} +- {:.4f} does not descend from the crest beyond "
                    "its uncertainty: indistinguishable from a flat bed",
                    f.slope, f.slope_se));
  return f;
}

}  // namespace

FlankFit fit_flank(const Profile& p, int direction, const FlankOptions& o,
                   const std::string& name) {
  double lo = o.band_low, hi = o.band_high;
  for (;;) {
    try {
      FlankFit f = fit_in_band(p, direction, o, name, lo, hi);
      f.band_widened = lo != o.band_low || hi != o.band_high;
      return f;
    } catch (const TooFewBins& e) {
      // A band asked for beyond the limits is never narrowed, only not widened.
      const double next_lo = std::max(std::min(lo, o.band_limit_low), lo - o.band_step);
      const double next_hi = std::min(std::max(hi, o.band_limit_high), hi + o.band_step);
      if (o.band_step <= 0 || (next_lo == lo && next_hi == hi))
        throw MeasurementError("", name, e.message + " even with the band widened to its limit");
      lo = next_lo;
      hi = next_hi;
    }
  }
}

}  // namespace repose::measure
