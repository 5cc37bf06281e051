#include "core/slam/heading_gate.h"

#include <algorithm>
#include <cmath>

#include "core/slam/room_graph.h"

namespace roomslam {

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

double HeadingGate::Gate(int wall, double widest_rad, double line_sigma_rad, double probability) const {
  const auto drift = DriftSince(wall);
  if (probability <= 0.0 || !drift) return widest_rad;
  const double sigma = std::sqrt(2.0 * line_sigma_rad * line_sigma_rad + *drift);
  return std::min(widest_rad, std::sqrt(ChiSquareQuantile(probability, 1)) * sigma);
}

}  // namespace roomslam
