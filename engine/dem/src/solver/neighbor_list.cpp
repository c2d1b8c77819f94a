#include "solver/neighbor_list.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

namespace repose {

namespace {

struct CellGrid {
  Vec3 lo;
  double h = 1;
  int nx = 1, ny = 1, nz = 1;
  std::vector<int> cell_start, items;
  struct Item {
    Vec3 pos;
    double radius;
    int clump;
  };
  std::vector<Item> data;  // items' positions, radii and clumps, in cell order

  int cell_of(const Vec3& p, int& ix, int& iy, int& iz) const {
    ix = std::clamp(static_cast<int>((p.x() - lo.x()) / h), 0, nx - 1);
    iy = std::clamp(static_cast<int>((p.y() - lo.y()) / h), 0, ny - 1);
    iz = std::clamp(static_cast<int>((p.z() - lo.z()) / h), 0, nz - 1);
    return (iz * ny + iy) * nx + ix;
  }

  void fill(const std::vector<Vec3>& pos, double cell_size) {
    lo = pos[0];
    Vec3 hi = pos[0];
    for (const auto& p : pos) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    h = cell_size;
    // A stray particle far away must not make the grid huge: coarsen it instead.
    for (;;) {
      const Vec3 ext = (hi - lo) / h;
      const double cells = (ext.x() + 1) * (ext.y() + 1) * (ext.z() + 1);
      if (cells < 8.0 * pos.size() + 4096) break;
      h *= 1.5;
    }
    nx = static_cast<int>((hi.x() - lo.x()) / h) + 1;
    ny = static_cast<int>((hi.y() - lo.y()) / h) + 1;
    nz = static_cast<int>((hi.z() - lo.z()) / h) + 1;
    cell_start.assign(static_cast<size_t>(nx) * ny * nz + 1, 0);
    std::vector<int> cell(pos.size());
    int ix, iy, iz;
    for (size_t i = 0; i < pos.size(); ++i) {
      cell[i] = cell_of(pos[i], ix, iy, iz);
      ++cell_start[cell[i] + 1];
    }
    for (size_t c = 1; c < cell_start.size(); ++c) cell_start[c] += cell_start[c - 1];
    items.resize(pos.size());
    std::vector<int> fill_at(cell_start.begin(), cell_start.end() - 1);
    for (size_t i = 0; i < pos.size(); ++i) items[fill_at[cell[i]]++] = static_cast<int>(i);
  }

  // Cells are numbered x fastest, so the three cells (cx-1..cx+1, cy, cz) of a stencil row are
  // one contiguous range of `items`: the search visits 9 ranges instead of 27 cells.
  void row_range(int cx, int cy, int cz, int& k0, int& k1) const {
    const int row = (cz * ny + cy) * nx;
    k0 = cell_start[row + std::max(cx - 1, 0)];
    k1 = cell_start[row + std::min(cx + 1, nx - 1) + 1];
  }
};

}  // namespace

void NeighborList::build(const std::vector<Vec3>& pos, const std::vector<double>& radius,
                         const std::vector<int>& clump, double skin, int threads) {
  const int n = static_cast<int>(pos.size());
  std::vector<int> old_start = std::move(start);
  std::vector<int> old_j = std::move(j);
  std::vector<contact::ContactHistory> old_hist = std::move(history);
  start.assign(n + 1, 0);
  j.clear();
  history.clear();
  if (n == 0) return;

  double rmax = 0;
  for (double r : radius) rmax = std::max(rmax, r);
  CellGrid grid;
  grid.fill(pos, 2 * rmax + skin);
  grid.data.resize(n);
  for (int k = 0; k < n; ++k) {
    const int o = grid.items[k];
    grid.data[k] = {pos[o], radius[o], clump[o]};
  }

  // Each thread collects the pairs of a contiguous range of i; ranges are joined in order, so
  // the list is the same whatever the number of threads.
  const int nt = std::max(1, threads);
  std::vector<std::vector<int>> part_j(nt), part_count(nt);
  std::vector<std::vector<contact::ContactHistory>> part_hist(nt);
#pragma omp parallel num_threads(nt)
  {
    const int t = omp_get_thread_num();
    const int i0 = static_cast<int>(static_cast<long>(n) * t / nt);
    const int i1 = static_cast<int>(static_cast<long>(n) * (t + 1) / nt);
    auto& pj = part_j[t];
    auto& pc = part_count[t];
    auto& ph = part_hist[t];
    pc.assign(i1 - i0, 0);
    for (int i = i0; i < i1; ++i) {
      int ix, iy, iz;
      grid.cell_of(pos[i], ix, iy, iz);
      const size_t first = pj.size();
      const Vec3 pi = pos[i];
      const double ri = radius[i] + skin;
      const int ci = clump[i];
      for (int dz = -1; dz <= 1; ++dz) {
        const int cz = iz + dz;
        if (cz < 0 || cz >= grid.nz) continue;
        for (int dy = -1; dy <= 1; ++dy) {
          const int cy = iy + dy;
          if (cy < 0 || cy >= grid.ny) continue;
          int k0, k1;
          grid.row_range(ix, cy, cz, k0, k1);
          // Items in cell order, each with its position, radius and clump next to it.
          for (int k = k0; k < k1; ++k) {
            const int other = grid.items[k];
            if (other <= i) continue;
            const auto& o = grid.data[k];
            if (o.clump == ci) continue;
            const double cut = ri + o.radius;
            if ((pi - o.pos).squaredNorm() < cut * cut) pj.push_back(other);
          }
        }
      }
      std::sort(pj.begin() + first, pj.end());
      // Carry over the history of pairs that were already neighbours.
      for (size_t k = first; k < pj.size(); ++k) {
        contact::ContactHistory h;
        if (i + 1 < static_cast<int>(old_start.size())) {
          auto b = old_j.begin() + old_start[i], e = old_j.begin() + old_start[i + 1];
          auto it = std::lower_bound(b, e, pj[k]);
          if (it != e && *it == pj[k]) h = old_hist[it - old_j.begin()];
        }
        ph.push_back(h);
      }
      pc[i - i0] = static_cast<int>(pj.size() - first);
    }
  }
  for (int t = 0, i = 0; t < nt; ++t) {
    for (int c : part_count[t]) {
      start[i + 1] = start[i] + c;
      ++i;
    }
    j.insert(j.end(), part_j[t].begin(), part_j[t].end());
    history.insert(history.end(), part_hist[t].begin(), part_hist[t].end());
  }
}

}  // namespace repose
