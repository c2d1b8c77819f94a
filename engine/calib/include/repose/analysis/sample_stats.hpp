// Mean and sample standard deviation of replicates: shared by the calibration targets and the
// residuals of the closing-the-loop stage, so both use the same n - 1 convention.
#pragma once
#include <vector>

namespace repose::analysis {

struct SampleStats {
  double mean = 0;
  double sd = 0;  // sample standard deviation (n - 1)
  int n = 0;
  double standard_error() const;  // sd / sqrt(n)
};

// Throws std::invalid_argument for fewer than two values (no standard deviation).
SampleStats sample_stats(const std::vector<double>& values);

}  // namespace repose::analysis
