#include "core/common/random.h"

#include <cmath>
#include <numbers>

namespace roomslam {

double Random::Uniform() {
  // 53 random bits into the mantissa: exact and platform independent.
  return static_cast<double>(engine_() >> 11) * 0x1.0p-53;
}

double Random::Gaussian(double sigma) {
  double standard;
  if (has_spare_) {
    standard = spare_;
    has_spare_ = false;
  } else {
    const double u1 = 1.0 - Uniform();  // (0, 1]: log is finite
    const double u2 = Uniform();
    const double radius = std::sqrt(-2.0 * std::log(u1));
    standard = radius * std::cos(2.0 * std::numbers::pi * u2);
    spare_ = radius * std::sin(2.0 * std::numbers::pi * u2);
    has_spare_ = true;
  }
  return sigma * standard;
}

}  // namespace roomslam
