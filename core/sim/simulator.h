#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "core/common/pose2.h"
#include "core/common/random.h"
#include "core/io/sensor.h"
#include "core/io/world.h"
#include "core/sim/profile.h"

namespace roomslam {

// The options of `roomslam simulate` (docs: formats.md). The noise scales multiply every sigma
// and the bias of the default noise models; 0 gives noise-free data.
struct SimulatorOptions {
  std::uint64_t seed = 1;
  double rate_hz = 30.0;
  double speed_m_per_s = 0.4;
  double turn_rate_rad_per_s = 0.6;
  double odometry_noise = 1.0;
  double depth_noise = 1.0;
  double detection_noise = 1.0;
  int width = 640, height = 480;
  // Where the camera sits on the robot, looking forward: pitch positive = looking down, roll
  // positive = its right side down (about the forward axis, as ROS's camera_link).
  double camera_forward_m = 0.1, camera_height_m = 1.0;
  double camera_pitch_deg = 0.0, camera_roll_deg = 0.0;
  // The sensor and scene models; UseProfile also takes the profile's camera mounting.
  SimulatorProfile profile;
  void UseProfile(const SimulatorProfile& p);

  // Names the first bad option in `error`, as Ceres' option structs do.
  bool IsValid(std::string* error) const;
};

// The default noise models (formats.md), exposed for tests.
// Odometry, per step of length d and turn a: translation sigma 0.02 d on each axis, rotation
// sigma 0.05 |a| + 0.01 d, plus a constant heading bias of 0.005 rad per metre driven.
Pose2 NoisyOdometryStep(const Pose2& true_step, double scale, Random* random);
// Kinect-style axial depth noise sigma(z) = 0.0012 + 0.0019 (z - 0.4)^2 metres (the default
// profile's; sensor_models.h has every profile's).
double DepthNoiseSigma(double z);
inline constexpr double kMinDepthM = 0.5, kMaxDepthM = 4.5;
// The camera `simulate` writes into sequence.json for these options: the Kinect's 525 px focal
// length at 640x480 scaled with the image, mounted as the options say.
SensorSetup SimulatedSensor(const SimulatorOptions& options);
// Depth value stored for a true depth z (noise added by the caller): 0 outside the range.
std::uint16_t QuantizeDepth(double z, double depth_factor);

struct SimulationSummary {
  int frames = 0;
  int detections = 0;
  int clutter = 0;  // boxes of no detector class the profile added
  double path_length_m = 0.0;
  double seconds = 0.0;
};

// Throws InputError for options that are not valid or a path too long to simulate, before any
// work.
void CheckSimulation(const World& world, const SimulatorOptions& options);

// Writes a sequence folder for `world` (docs: formats.md). The folder is assembled under a
// temporary name and renamed into place, so an interrupted run leaves no half-written sequence;
// an existing sequence folder at `output` is replaced, any other existing folder is an error.
SimulationSummary Simulate(const World& world, const std::filesystem::path& output,
                           const SimulatorOptions& options);
// The same into `folder` as it is, new or empty: the caller's staging folder of a larger set (the
// demo's, simulate's with its bag).
SimulationSummary SimulateInto(const World& world, const std::filesystem::path& folder,
                               const SimulatorOptions& options);

}  // namespace roomslam
