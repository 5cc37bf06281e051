#pragma once

#include <cstdint>
#include <random>

namespace roomslam {

// A seeded random source whose draws are the same on every platform and standard library:
// std::mt19937_64 is fully specified, but std::normal_distribution is not, so the Gaussian is
// computed here (Box-Muller). The simulator's byte-identical output for a seed rests on this.
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}

  // Uniform in [0, 1).
  double Uniform();
  double Uniform(double low, double high) { return low + (high - low) * Uniform(); }
  // Zero-mean Gaussian with standard deviation `sigma` (0 gives exactly 0).
  double Gaussian(double sigma);

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace roomslam
