// A seeded random stream whose numbers are the same with every standard library: the
// distributions of <random> are implementation-defined, so uniform and normal deviates are made
// here from the raw 64-bit output of mt19937_64 (which the standard does fix).
#pragma once
#include <cmath>
#include <cstdint>
#include <random>

#include "repose/types.hpp"

namespace repose {

class RandomStream {
 public:
  explicit RandomStream(std::uint64_t seed) : gen_(seed) {}
  double uniform() { return static_cast<double>(gen_() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  double normal() {  // Box–Muller, one deviate per call
    const double u1 = 1.0 - uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }
  // Uniform random rotation (Shoemake 1992).
  Quat rotation() {
    const double u1 = uniform(), u2 = 2 * M_PI * uniform(), u3 = 2 * M_PI * uniform();
    const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
    return Quat(b * std::cos(u3), a * std::sin(u2), a * std::cos(u2), b * std::sin(u3));
  }

 private:
  std::mt19937_64 gen_;
};

}  // namespace repose
