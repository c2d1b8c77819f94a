// Particle generation: each insertion places `count` clumps in its region over `duration`, in
// `batches` equal batches, at random positions and orientations, never overlapping a sphere
// already there or a wall. Clumps that find no room in their batch are tried again in the next.
#pragma once
#include <vector>

#include "insertion/random_stream.hpp"
#include "repose/solver/solver.hpp"

namespace repose {

class Inserter {
 public:
  Inserter(const SimulationSpec& spec, std::uint64_t seed);
  // Inserts every batch due at or before `time`. Returns the number of clumps inserted.
  int insert_due(Solver& solver, double time);
  bool done() const;  // every insertion has placed all its clumps
  int inserted() const { return inserted_; }
  int requested() const;

 private:
  struct Progress {
    int next_batch = 0;
    int placed = 0;
    int owed = 0;  // due but not yet placed
  };
  int place(Solver& solver, const InsertionSpec& in, int n);
  const SimulationSpec& spec_;
  RandomStream rng_;
  std::vector<Progress> progress_;
  int inserted_ = 0;
};

}  // namespace repose
