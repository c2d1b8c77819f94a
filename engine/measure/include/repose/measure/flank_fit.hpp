// Straight-line fit to one flank of a surface profile, between the rounded crest and the toe.
//
// Rule: the profile is smoothed by a running median (about one kernel wide) only to locate
// things; the crest is the highest smoothed bin, H its height above the floor. Walking from the
// crest down the flank, the fit starts at the first bin whose smoothed height is below
// band_high * H and ends before the first bin below band_low * H (or at the end of the profile,
// e.g. a wall). All raw bins in that u-range are fitted by least squares. Selecting by u rather
// than keeping bins whose own height lies in the band matters: selecting on the fitted variable
// keeps high outliers at the low end and low ones at the high end and flattens the slope.
//
// A small or steep heap can hold fewer than min_points bins in the band. The band is then widened
// by band_step on each side, up to [band_limit_low, band_limit_high], and the band actually used is
// reported: a flank fitted on a wider band is still a flank, whereas refusing it would stop a whole
// design for one short heap (seen at full scale: a 46 deg cylinder flank of 5 bins).
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "repose/measure/envelope.hpp"

namespace repose::measure {

struct FlankOptions {
  double band_low = 0.25;    // fraction of H where the fit stops (above the toe's foot)
  double band_high = 0.75;   // fraction of H where it starts (below the rounded crest)
  double smoothing = 0.008;  // m, running-median window used to locate crest and crossings
  double min_height = 0;     // m, a heap lower than this is a flat bed, not a heap
  // m; bins lying wholly this close to an end of the profile (a wall) are not fitted
  double edge_margin = 0;
  int min_points = 6;
  double band_step = 0.05;       // widening per side when the band holds too few bins
  double band_limit_low = 0.10;  // widest band the widening may reach
  double band_limit_high = 0.90;
};

struct FlankFit {
  std::string name;
  double angle_deg = 0;     // atan(|slope|)
  double angle_se_deg = 0;  // from slope_se (bins are correlated over a sphere: optimistic)
  double slope = 0, slope_se = 0, intercept = 0;  // z = intercept + slope * u, z above floor
  double r2 = 0, residual_rms = 0;
  int points = 0;
  double crest_u = 0, heap_height = 0;             // smoothed crest, H
  std::pair<double, double> fit_u_range{0, 0};     // centres of the first and last fitted bin
  std::pair<double, double> fit_z_range{0, 0};     // band low * H, band high * H
  std::pair<double, double> fit_band{0, 0};        // the band used, as fractions of H
  bool band_widened = false;                       // true when it is wider than asked for
  std::vector<std::pair<double, double>> profile;  // (u, height) of every bin
};

// direction = +1 when the flank descends toward +u, -1 toward -u. Throws MeasurementError (field
// = name) when there is no heap, no flank or a slope that cannot be told from flat.
FlankFit fit_flank(const Profile& p, int direction, const FlankOptions& o, const std::string& name);

// Running median over an odd window of bins (truncated at the ends).
std::vector<double> running_median(const std::vector<double>& v, int window);

}  // namespace repose::measure
