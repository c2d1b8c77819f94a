// A solid sampled at the centres of a cubic voxel grid, with the distance of every inside voxel
// to the nearest outside one. The filler optimises on it and reports its errors on a second,
// finer grid with another origin, so that the numbers it reports are not the ones it tuned.
#pragma once
#include <cstdint>
#include <vector>

#include "repose/shapes/solid.hpp"

namespace repose::shapes {

struct VoxelGrid {
  Vec3 origin;  // centre of voxel (0, 0, 0)
  double h = 0;
  int nx = 0, ny = 0, nz = 0;
  std::vector<char> inside;  // index (i * ny + j) * nz + k

  size_t index(int i, int j, int k) const { return (size_t(i) * ny + j) * nz + k; }
  Vec3 center(int i, int j, int k) const { return origin + h * Vec3(i, j, k); }
  size_t count_inside() const;
  double inside_volume() const { return double(count_inside()) * h * h * h; }
};

// Grid of spacing h covering the solid's bounds plus `pad` on every side; the first voxel
// centre is offset from the box corner by `phase` * h (0 <= phase < 1).
VoxelGrid voxelize(const Solid& solid, double h, double pad, double phase = 0.5);

// Euclidean distance (m) from each inside voxel centre to the nearest outside voxel centre; 0
// outside. Exact on the grid (separable squared-distance transform, Felzenszwalb & Huttenlocher
// 2012), so a thin tip is seen as thin however it is oriented.
std::vector<float> inside_distance(const VoxelGrid& g);

// For every voxel, the index of the nearest outside voxel (itself if outside); the same
// transform, carrying along where each distance came from.
std::vector<size_t> nearest_outside(const VoxelGrid& g);

}  // namespace repose::shapes
