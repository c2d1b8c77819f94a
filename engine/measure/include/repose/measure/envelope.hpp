// Upper envelope of the sphere surfaces over horizontal cells: the free surface of a heap as the
// highest point of any sphere above each cell. Surfaces, not centres, so the profile is where a
// camera or a protractor would see the top of the kernels.
#pragma once
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "repose/measure/measure_config.hpp"
#include "repose/measure/state_file.hpp"

namespace repose::measure {


// Height profile sampled on bins of equal width; heights are above the floor, a bin above which
// no sphere lies is the floor (height 0, occupied false).
struct Profile {
  double u0 = 0;  // left edge of bin 0
  double bin_width = 0;
  std::vector<double> height;
  std::vector<bool> occupied;
  double centre(std::size_t i) const { return u0 + (static_cast<double>(i) + 0.5) * bin_width; }
  std::size_t size() const { return height.size(); }
};

// Slab |v| <= thickness/2 around the vertical plane through `origin` along `direction` (unit,
// horizontal); u = (p - origin) . direction. A sphere counts with exactly the part of it that lies
// inside the slab: a cell's value is the highest point of the sphere over the column
// [bin] x [slab], so a sphere cut by a face of the slab contributes its smaller cap and the profile
// changes continuously as spheres cross the faces. Bins cover u_range when given, otherwise the
// slab's spheres, aligned to multiples of bin_width from the origin. Throws MeasurementError when
// no sphere reaches into the slab.
struct SliceGeometry {
  Vec2 origin{0, 0};
  Vec2 direction{1, 0};
  double thickness = 0.02;
  double bin_width = 0.002;
  double floor_z = 0;
  bool has_u_range = false;
  std::pair<double, double> u_range{0, 0};
};
Profile slice_profile(const ParticleState& s, const SliceGeometry& g);

// The box analogue of the azimuth-averaged profile: the band v0 <= v <= v1 across the slice
// direction is cut into slabs of thickness ~g.thickness (at least one), the envelope is taken per
// slab as slice_profile does and averaged bin by bin. Needs g.has_u_range, so every slab has the
// same bins. A slab no sphere reaches counts as floor.
Profile width_averaged_profile(const ParticleState& s, const SliceGeometry& g, double v0,
                               double v1);

// Azimuth-averaged radial profile about a vertical axis: each radial bin is cut into azimuthal
// cells of arc length ~cell_arc (at least one), the envelope is taken per cell and averaged over
// the cells of the bin. Cells of constant arc length keep the number of surface spheres per cell
// the same at every radius, so the roughness raises the envelope by the same amount everywhere and
// does not tilt the profile (a maximum over whole annuli would rise with the circumference).
struct RadialGeometry {
  Vec2 axis{0, 0};
  double bin_width = 0.002;
  double cell_arc = 0.02;
  double floor_z = 0;
};
Profile radial_profile(const ParticleState& s, const RadialGeometry& g);

// Mean over square cells (side ~cell, tiling a rectangle exactly; for a disc, the grid cells whose
// centre is inside it) of the envelope height above the floor, empty cells counting as floor.
double mean_surface_height(const ParticleState& s, const FillRegion& region, double floor_z,
                           double cell);

}  // namespace repose::measure
