// Verlet neighbour list of sphere pairs (i < j, different clumps) within r_i + r_j + skin, found
// with a uniform cell grid in linear time. Each pair carries its contact history; when the list
// is rebuilt, the history of pairs that persist is carried over.
#pragma once
#include <vector>

#include "contact/contact_history.hpp"
#include "repose/types.hpp"

namespace repose {

struct NeighborList {
  std::vector<int> start;  // CSR: pairs of sphere i are [start[i], start[i+1])
  std::vector<int> j;
  std::vector<contact::ContactHistory> history;

  // positions, radii and owning clump of every sphere; threads used for the search.
  void build(const std::vector<Vec3>& pos, const std::vector<double>& radius,
             const std::vector<int>& clump, double skin, int threads);
  size_t pair_count() const { return j.size(); }
};

}  // namespace repose
