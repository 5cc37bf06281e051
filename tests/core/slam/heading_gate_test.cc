#include "core/slam/heading_gate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace roomslam {
namespace {

constexpr double kPaperGate = 25.0 * kDegree;
constexpr double kLineSigma = 2.0 * kDegree;
constexpr double kQuarterTurn = std::numbers::pi / 2.0;

TEST(HeadingGate, AWallJustMeasuredIsGatedByTheLinesOwnNoise) {
  HeadingGate gate(0.999, kLineSigma, kPaperGate);
  gate.Seen(3);
  // Two lines of 2 degrees: sigma 2.8 degrees, the bound at 0.999 3.29 sigma.
  EXPECT_NEAR(gate.Gate(3), 3.2905 * std::sqrt(2.0) * kLineSigma, 1e-3 * kDegree);
  // A line 22 degrees off the wall (office_e's corner of two walls) is another wall.
  EXPECT_LT(gate.Gate(3), 22.0 * kDegree);
}

TEST(HeadingGate, TheGateWidensWithTheTurnsSinceTheWallWasMeasured) {
  const MotionOptions motion;
  HeadingGate gate(0.999, kLineSigma, kPaperGate);
  gate.Seen(0);
  const double narrow = gate.Gate(0);
  gate.Moved(Pose2(0.0, 0.0, kQuarterTurn), motion);
  gate.Seen(1);  // another wall measured after the turn
  const double rotation = motion.rotation_sigma_per_rad * kQuarterTurn;
  EXPECT_NEAR(*gate.DriftSince(0), rotation * rotation, 1e-12);
  EXPECT_GT(gate.Gate(0), narrow);
  EXPECT_DOUBLE_EQ(gate.Gate(1), narrow);
  for (int i = 0; i < 20; ++i) gate.Moved(Pose2(0.0, 0.0, kQuarterTurn), motion);
  EXPECT_DOUBLE_EQ(gate.Gate(0), kPaperGate);  // never wider than the paper's
  gate.Seen(0);
  EXPECT_DOUBLE_EQ(gate.Gate(0), narrow);
}

TEST(HeadingGate, AWallNeverMeasuredAndProbabilityZeroGetThePapersGate) {
  HeadingGate gate(0.999, kLineSigma, kPaperGate);
  EXPECT_FALSE(gate.DriftSince(7));
  EXPECT_DOUBLE_EQ(gate.Gate(7), kPaperGate);
  HeadingGate off(0.0, kLineSigma, kPaperGate);
  off.Seen(7);
  EXPECT_DOUBLE_EQ(off.Gate(7), kPaperGate);
}

}  // namespace
}  // namespace roomslam
