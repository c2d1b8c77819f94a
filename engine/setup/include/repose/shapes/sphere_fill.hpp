// Fills a solid with a given number of overlapping spheres and measures how well their union
// reproduces it.
//
// Algorithm (deterministic greedy on a voxel grid, described with its reasons in docs/shapes.md):
// every inside voxel centre c is a candidate centre, with radii d(c) + g * E for g in
// radius_growth, d(c) the distance from c to the surface and E the solid's smallest extent (so
// no sphere pokes out by more than max(g) * E, whatever its size, and the extents stay true). Each
// step adds the candidate that maximises  (inside volume it newly covers) - outside_weight * (its
// volume outside the solid), so spheres may poke out of the surface where that buys more interior
// than it costs. The penalty is charged on the sphere's whole outside part, covered or not, which
// makes every candidate's score only decrease as coverage grows: a lazy priority queue then gives
// exactly the greedy choice. Ties go to the lower voxel index. Spheres smaller than min_radius are
// never used, because the smallest sphere sets the DEM time step (Rayleigh time ~ R_min).
#pragma once
#include <vector>

#include "repose/clump/mass_properties.hpp"
#include "repose/shapes/solid.hpp"

namespace repose::shapes {

// What a command line or spec file may ask for: more would wrap a cast to int, or ask for a
// voxel grid beyond the 2e8 cells voxelize allows (a resolution of 200 across a kernel's
// thickness is some 4e7 cells with the padding).
inline constexpr int kMaxSpheres = 1000;
inline constexpr int kMinResolution = 4;
inline constexpr int kMaxResolution = 200;

struct FillOptions {
  int spheres = 20;
  int resolution = 24;    // voxels across the solid's smallest extent
  double min_radius = 0;  // m; 0 means 0.1 x the smallest extent
  std::vector<double> radius_growth{0.0, 0.01, 0.02};
  double outside_weight = 1.0;
};

struct FillReport {
  double solid_volume = 0;  // m^3, exact when the solid defines it, else voxel estimate
  bool solid_volume_exact = false;
  double solid_voxel_volume = 0;  // m^3, the evaluation grid's count (a check on the above)
  double union_volume = 0;        // m^3, union_mass_properties of the spheres
  double volume_error = 0;        // union_volume / solid_volume - 1
  double covered_fraction = 0;    // share of the solid inside the union
  double outside_fraction = 0;    // share of the union outside the solid
  Vec3 extent{0, 0, 0};           // bounding box of the union, m
  double eval_spacing = 0, fill_spacing = 0;  // m
  int requested = 0;  // spheres asked for (fewer are used only if none helps)
};

struct FillResult {
  std::vector<Sphere> spheres;
  FillReport report;
};

FillResult fill_with_spheres(const Solid& solid, const FillOptions& options);

// Measures spheres against a solid on a grid of spacing h (a different lattice from the fill's).
FillReport evaluate_fill(const Solid& solid, const std::vector<Sphere>& spheres, double h);

// Uniform scaling about the body origin so the union's volume is target_volume; returns the
// length factor (the volume factor is its cube).
double scale_to_volume(std::vector<Sphere>& spheres, double target_volume);

}  // namespace repose::shapes
