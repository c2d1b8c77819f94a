#include "insertion/inserter.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace repose {

namespace {

// Hash grid of sphere positions for overlap tests during insertion.
class SphereHash {
 public:
  explicit SphereHash(double cell) : h_(cell) {}
  void add(const Vec3& p, double r) {
    const int idx = static_cast<int>(pos_.size());
    pos_.push_back(p);
    rad_.push_back(r);
    cells_[key(p)].push_back(idx);
  }
  bool overlaps(const Vec3& p, double r) const {
    const long ix = cell(p.x()), iy = cell(p.y()), iz = cell(p.z());
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dz = -1; dz <= 1; ++dz) {
          auto it = cells_.find(pack(ix + dx, iy + dy, iz + dz));
          if (it == cells_.end()) continue;
          for (int k : it->second) {
            const double d = r + rad_[k];
            if ((pos_[k] - p).squaredNorm() < d * d) return true;
          }
        }
    return false;
  }

 private:
  long cell(double x) const { return static_cast<long>(std::floor(x / h_)); }
  static long pack(long x, long y, long z) {
    return ((x & 0x1FFFFF) << 42) | ((y & 0x1FFFFF) << 21) | (z & 0x1FFFFF);
  }
  long key(const Vec3& p) const { return pack(cell(p.x()), cell(p.y()), cell(p.z())); }
  double h_;
  std::vector<Vec3> pos_;
  std::vector<double> rad_;
  std::unordered_map<long, std::vector<int>> cells_;
};

}  // namespace

Inserter::Inserter(const SimulationSpec& spec, std::uint64_t seed)
    : spec_(spec), rng_(seed), progress_(spec.insertions.size()) {}

bool Inserter::done() const {
  for (size_t k = 0; k < progress_.size(); ++k)
    if (progress_[k].placed < spec_.insertions[k].count) return false;
  return true;
}

int Inserter::requested() const {
  int n = 0;
  for (const auto& in : spec_.insertions) n += in.count;
  return n;
}

int Inserter::insert_due(Solver& solver, double time) {
  int total = 0;
  for (size_t k = 0; k < progress_.size(); ++k) {
    const InsertionSpec& in = spec_.insertions[k];
    Progress& p = progress_[k];
    if (p.placed >= in.count) continue;
    const double interval = in.duration / in.batches;
    // Batches keep coming at the same interval after `duration` until every clump is placed.
    bool due = false;
    while (in.start + p.next_batch * interval <= time + 1e-12) {
      due = true;
      if (interval <= 0) {
        p.next_batch = in.batches;
        break;
      }
      ++p.next_batch;
    }
    if (!due) continue;
    const long b = p.next_batch;  // batches due so far
    const int target =
        b >= in.batches ? in.count : static_cast<int>(static_cast<long>(in.count) * b / in.batches);
    p.owed = target - p.placed;
    if (p.owed <= 0) continue;
    const int n = place(solver, in, p.owed);
    p.placed += n;
    total += n;
  }
  inserted_ += total;
  return total;
}

int Inserter::place(Solver& solver, const InsertionSpec& in, int n) {
  double rmax = 0;
  for (const auto& [t, share] : in.mix)
    for (const auto& s : spec_.templates[t].spheres) rmax = std::max(rmax, s.radius);
  rmax *= in.scale.max();
  SphereHash hash(2 * std::max(rmax, 1e-9));
  // Only spheres that can reach the region matter.
  const Vec3 lo = in.region.lo - Vec3::Constant(2 * rmax),
             hi = in.region.hi + Vec3::Constant(2 * rmax);
  for (int k = 0; k < solver.sphere_count(); ++k) {
    const Vec3 p = solver.sphere_position(k);
    if ((p.array() >= lo.array()).all() && (p.array() <= hi.array()).all())
      hash.add(p, solver.sphere_radius(k));
  }
  double total_share = 0;
  for (const auto& [t, share] : in.mix) total_share += share;

  int placed = 0;
  std::vector<Vec3> world;
  for (int i = 0; i < n; ++i) {
    bool ok = false;
    for (int attempt = 0; attempt < in.attempts_per_particle && !ok; ++attempt) {
      // Template by its share of the mix.
      double pick = rng_.uniform() * total_share;
      int tid = in.mix.back().first;
      for (const auto& [t, share] : in.mix) {
        if (pick < share) {
          tid = t;
          break;
        }
        pick -= share;
      }
      const ClumpTemplate& tp = spec_.templates[tid];
      double scale = in.scale.mean;
      if (in.scale.std > 0) {
        do scale = in.scale.mean + in.scale.std * rng_.normal();
        while (scale < in.scale.min() || scale > in.scale.max());
      }
      const Quat q = rng_.rotation();
      const double rb = tp.bounding_radius * scale;
      Vec3 x;
      if (in.region.type == Region::Type::kBox) {
        const Vec3 a = in.region.lo + Vec3::Constant(rb), b = in.region.hi - Vec3::Constant(rb);
        if ((b - a).minCoeff() < 0) break;
        x = Vec3(rng_.uniform(a.x(), b.x()), rng_.uniform(a.y(), b.y()),
                 rng_.uniform(a.z(), b.z()));
      } else {
        const double rr = in.region.radius - rb;
        if (rr < 0 || in.region.hi.z() - in.region.lo.z() < 2 * rb) break;
        const double rad = rr * std::sqrt(rng_.uniform()), phi = 2 * M_PI * rng_.uniform();
        x = Vec3(in.region.cx + rad * std::cos(phi), in.region.cy + rad * std::sin(phi),
                 rng_.uniform(in.region.lo.z() + rb, in.region.hi.z() - rb));
      }
      const Mat3 R = q.toRotationMatrix();
      world.clear();
      ok = true;
      for (const auto& s : tp.spheres) {
        const Vec3 p = x + R * (scale * s.center);
        const double r = scale * s.radius;
        if (hash.overlaps(p, r)) {
          ok = false;
          break;
        }
        for (size_t w = 0; w < spec_.walls.size() && ok; ++w) {
          Vec3 c;
          if (spec_.walls[w].closest_point(p, solver.wall_displacement(static_cast<int>(w)), c) < r)
            ok = false;
        }
        if (!ok) break;
        world.push_back(p);
      }
      if (!ok) continue;
      for (size_t k = 0; k < world.size(); ++k) hash.add(world[k], scale * tp.spheres[k].radius);
      ParticleInit init;
      init.template_id = tid;
      init.position = x;
      init.orientation = q;
      init.velocity = in.velocity;
      init.scale = scale;
      solver.add_clump(init);
      ++placed;
    }
    if (!ok) break;  // the region is full for now; the rest waits for the next batch
  }
  return placed;
}

}  // namespace repose
