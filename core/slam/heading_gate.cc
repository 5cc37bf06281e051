#include "core/slam/heading_gate.h"

#include <algorithm>
#include <cmath>

#include "core/slam/room_graph.h"

namespace roomslam {

HeadingGate::HeadingGate(double probability, double line_sigma_rad, double widest_rad)
    : sigmas_(probability > 0.0 ? std::sqrt(ChiSquareQuantile(probability, 1)) : 0.0),
      line_sigma_rad_(line_sigma_rad),
      widest_rad_(widest_rad) {}

void HeadingGate::Moved(const Pose2& step, const MotionOptions& motion) {
  const double rotation = OdometrySigma(step, motion).z();
  drift_ += rotation * rotation;
}

void HeadingGate::Seen(int wall) {
  if (wall < 0) return;
  if (wall >= static_cast<int>(last_seen_at_.size())) last_seen_at_.resize(wall + 1, -1.0);
  last_seen_at_[wall] = drift_;
}

std::optional<double> HeadingGate::DriftSince(int wall) const {
  if (wall < 0 || wall >= static_cast<int>(last_seen_at_.size()) || last_seen_at_[wall] < 0.0) return std::nullopt;
  return drift_ - last_seen_at_[wall];
}

double HeadingGate::Gate(int wall) const {
  const auto drift = DriftSince(wall);
  if (sigmas_ <= 0.0 || !drift) return widest_rad_;
  return std::min(widest_rad_, sigmas_ * std::sqrt(2.0 * line_sigma_rad_ * line_sigma_rad_ + *drift));
}

}  // namespace roomslam
