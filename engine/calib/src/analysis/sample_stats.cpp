#include "repose/analysis/sample_stats.hpp"

#include <cmath>
#include <stdexcept>

namespace repose::analysis {

double SampleStats::standard_error() const {
  return sd / std::sqrt(static_cast<double>(n));
}

SampleStats sample_stats(const std::vector<double>& values) {
  if (values.size() < 2) {
    throw std::invalid_argument("a standard deviation needs at least two replicates");
  }
  const double n = static_cast<double>(values.size());
  double mean = 0;
  for (double v : values) mean += v;
  mean /= n;
  double ss = 0;
  for (double v : values) ss += (v - mean) * (v - mean);
  return {mean, std::sqrt(ss / (n - 1)), static_cast<int>(values.size())};
}

}  // namespace repose::analysis
