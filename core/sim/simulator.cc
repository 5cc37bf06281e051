#include "core/sim/simulator.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/interrupt.h"
#include "core/common/progress.h"
#include "core/io/detections_file.h"
#include "core/io/image.h"
#include "core/io/sensor.h"
#include "core/io/sequence.h"
#include "core/io/tum_trajectory.h"
#include "core/sim/raycaster.h"
#include "core/sim/robot_path.h"
#include "core/sim/sensor_models.h"

namespace roomslam {
namespace {

namespace fs = std::filesystem;

// The depth noise's random stream; the other models keep theirs in sensor_models.cc.
constexpr std::uint64_t kDepthStream = 0x64657074ULL;

// 2 million frames are 18 hours of driving at 30 Hz; a path longer than that is a mistake.
constexpr long kMaxSimulatedFrames = 2'000'000;

std::string SimulatorSettingsJson(const World& world, const SimulatorOptions& options,
                                  const SimulatedOdometry& odometry, int clutter) {
  nlohmann::json profile = {{"name", options.profile.name}};
  SimulatorProfile copy = options.profile;
  for (const ProfileParameter& parameter : ProfileParameters()) profile[parameter.name] = *parameter.field(&copy);
  nlohmann::json settings = {
      {"simulator",
       {{"world", world.name},
        {"seed", options.seed},
        {"rate_hz", options.rate_hz},
        {"speed_m_per_s", options.speed_m_per_s},
        {"turn_rate_rad_per_s", options.turn_rate_rad_per_s},
        {"odometry_noise", options.odometry_noise},
        {"depth_noise", options.depth_noise},
        {"detection_noise", options.detection_noise},
        {"profile", profile},
        {"drawn",
         {{"odometry.wheel_radius_error", odometry.wheel_radius_error},
          {"odometry.wheelbase_error", odometry.wheelbase_error},
          {"odometry.time_offset_s", odometry.time_offset_s},
          {"odometry.slip_bursts", odometry.slip_bursts},
          {"scene.clutter_boxes", clutter}}}}}};
  return settings.dump();
}

}  // namespace

SensorSetup SimulatedSensor(const SimulatorOptions& options) {
  SensorSetup sensor;
  CameraIntrinsics& c = sensor.camera;
  // The Kinect's 525 px focal length at 640x480, scaled with the image.
  c.width = options.width;
  c.height = options.height;
  c.fx = 525.0 * options.width / 640.0;
  c.fy = 525.0 * options.height / 480.0;
  c.cx = (options.width - 1) / 2.0;
  c.cy = (options.height - 1) / 2.0;
  c.depth_factor = 5000.0;
  sensor.camera_in_base = CameraFromBodyPose(options.camera_forward_m, 0.0, options.camera_height_m,
                                             options.camera_roll_deg, options.camera_pitch_deg, 0.0);
  sensor.groundtruth_frame = SensorSetup::Frame::kBase;
  sensor.description = "simulated camera";
  return sensor;
}

void SimulatorOptions::UseProfile(const SimulatorProfile& p) {
  profile = p;
  camera_height_m = p.camera.height_m;
  camera_pitch_deg = p.camera.pitch_deg;
  camera_roll_deg = p.camera.roll_deg;
}

bool SimulatorOptions::IsValid(std::string* error) const {
  auto fail = [error](const std::string& message) {
    if (error) *error = message;
    return false;
  };
  if (!profile.IsValid(error)) return false;
  if (!(rate_hz > 0.0 && rate_hz <= 1000.0)) return fail("--rate must be in (0, 1000] Hz");
  if (!(speed_m_per_s > 0.0 && speed_m_per_s <= 10.0)) return fail("--speed must be in (0, 10] m/s");
  if (!(turn_rate_rad_per_s > 0.0 && turn_rate_rad_per_s <= 10.0)) {
    return fail("--turn-rate must be in (0, 10] rad/s");
  }
  for (const auto& [name, value] :
       {std::pair{"--odom-noise", odometry_noise}, std::pair{"--depth-noise", depth_noise},
        std::pair{"--detection-noise", detection_noise}}) {
    if (!(value >= 0.0 && value <= 100.0)) return fail(std::string(name) + " must be in [0, 100]");
  }
  if (!(camera_height_m >= 0.1 && camera_height_m <= 3.0)) return fail("--camera-height must be in [0.1, 3] m");
  if (!(std::fabs(camera_pitch_deg) <= 60.0)) return fail("--camera-pitch must be in [-60, 60] degrees");
  if (!(std::fabs(camera_roll_deg) <= 45.0)) return fail("--camera-roll must be in [-45, 45] degrees");
  if (width < 16 || width > 4096 || height < 16 || height > 4096) {
    return fail("--width and --height must be 16 to 4096 pixels");
  }
  return true;
}

Pose2 NoisyOdometryStep(const Pose2& true_step, double scale, Random* random) {
  const double d = true_step.translation().norm();
  const double a = std::fabs(true_step.theta());
  const double sigma_t = scale * 0.02 * d;
  const double sigma_r = scale * (0.05 * a + 0.01 * d);
  const double bias = scale * 0.005 * d;
  // One draw per statement: the order in which a call's arguments are evaluated is left to the
  // compiler (GCC took the last first, clang the first), and a seed must give the same sequence
  // from either. This is the order GCC's builds drew in, so their sequences stay as they were.
  const double theta_noise = random->Gaussian(sigma_r);
  const double y_noise = random->Gaussian(sigma_t);
  const double x_noise = random->Gaussian(sigma_t);
  return Pose2(true_step.x() + x_noise, true_step.y() + y_noise, true_step.theta() + theta_noise + bias);
}

double DepthNoiseSigma(double z) { return DepthNoiseSigma(z, DepthModel{}); }

std::uint16_t QuantizeDepth(double z, double depth_factor) {
  if (!(z >= kMinDepthM && z <= kMaxDepthM)) return 0;
  return static_cast<std::uint16_t>(std::lround(std::min(z * depth_factor, 65535.0)));
}

void CheckSimulation(const World& world, const SimulatorOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw InputError("simulate", 0, error);
  const RobotMotion motion{options.speed_m_per_s, options.turn_rate_rad_per_s, options.rate_hz};
  const double frames = std::floor(RobotPath(world.path, motion).Duration() * options.rate_hz) + 2.0;
  if (frames > kMaxSimulatedFrames) {
    const std::string file = world.source.empty() ? "world '" + world.name + "'" : world.source;
    throw InputError::AtKey(file, "path",
                            "the path takes " + std::to_string(static_cast<long long>(frames / options.rate_hz)) +
                                " s to drive, more than the " + std::to_string(kMaxSimulatedFrames) +
                                " frames a simulated sequence may have at the frame rate chosen (shorten the "
                                "path, or lower --rate)");
  }
}

SimulationSummary Simulate(const World& world, const fs::path& output, const SimulatorOptions& options) {
  CheckSimulation(world, options);
  StagingFolder staging(output, SequenceFolderEntries());
  SimulationSummary summary = SimulateInto(world, staging.path(), options);
  staging.Commit();
  return summary;
}

SimulationSummary SimulateInto(const World& world, const fs::path& folder, const SimulatorOptions& options) {
  CheckSimulation(world, options);
  const auto start = std::chrono::steady_clock::now();

  const SensorSetup sensor = SimulatedSensor(options);
  const SimulatorProfile& profile = options.profile;
  World scene = world;  // with the profile's clutter
  SimulationSummary summary;
  summary.clutter = AddClutter(profile.scene, options.seed, &scene);
  const Raycaster raycaster(scene, sensor);
  const RobotMotion motion{options.speed_m_per_s, options.turn_rate_rad_per_s, options.rate_hz};
  const RobotPath robot(world.path, motion);
  const std::vector<Pose2> truth = SampleRobotPath(world.path, motion);
  std::vector<double> times;
  for (std::size_t i = 0; i < truth.size(); ++i) times.push_back(static_cast<double>(i) / options.rate_hz);
  const SimulatedOdometry odometry =
      SimulateOdometry(robot, truth, times, profile.odometry, options.odometry_noise, options.seed);
  const Crowd crowd(profile.scene, world.path, options.seed);
  DetectionSimulator detector(profile.detections, options.detection_noise, sensor.camera.fx, options.seed);

  fs::create_directories(folder / "rgb");
  fs::create_directories(folder / "depth");
  Random depth_random(options.seed ^ kDepthStream);
  DepthScratch depth_scratch;

  std::string rgb_txt = "# color images\n# simulated by roomslam from world '" + world.name +
                        "'\n# timestamp filename\n";
  std::string depth_txt = "# depth maps\n# simulated by roomslam from world '" + world.name +
                          "'\n# timestamp filename\n";
  std::string detections_txt = "# timestamp class score x_min y_min x_max y_max\n";
  std::vector<StampedPose> groundtruth;
  RaycastImage image;
  DepthImage depth;
  ColorImage color;
  std::vector<const WorldObject*> objects;
  Progress progress("simulate " + world.name, static_cast<long>(truth.size()));
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const double t = times[i];
    const std::string stamp = FormatTimestamp(t);
    if (i > 0) summary.path_length_m += (truth[i - 1].inverse() * truth[i]).translation().norm();
    const std::vector<WorldObject> people = crowd.At(t);
    raycaster.Render(truth[i], &image, people);
    SenseDepth(image, profile.depth, options.depth_noise, sensor.camera.fx, sensor.camera.depth_factor,
               &depth_random, &depth, &depth_scratch);
    color.width = image.width;
    color.height = image.height;
    color.rgb = image.rgb;
    WriteColorPng(folder / "rgb" / (stamp + ".png"), color);
    WriteDepthPng(folder / "depth" / (stamp + ".png"), depth);
    rgb_txt += stamp + " rgb/" + stamp + ".png\n";
    depth_txt += stamp + " depth/" + stamp + ".png\n";
    groundtruth.push_back({t, ToIsometry(truth[i])});
    objects.clear();
    for (const WorldObject& o : scene.objects) objects.push_back(&o);
    for (const WorldObject& o : people) objects.push_back(&o);
    for (const Detection& d : detector.Detect(objects, image)) {
      detections_txt += FormatDetectionLine({t, d});
      ++summary.detections;
    }
    progress.Update(static_cast<long>(i + 1));
    if (InterruptRequested()) throw Interrupted{InterruptSignal()};  // the staging folder goes
  }
  summary.frames = static_cast<int>(truth.size());
  // The scene's objects come first in Detect's order, before the people.
  const std::vector<int>& boxed = detector.BoxedFrames();
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (!scene.objects[i].clutter) scene.objects[i].detected_frames = i < boxed.size() ? boxed[i] : 0;
  }

  WriteFileAtomically(folder / "rgb.txt", rgb_txt);
  WriteFileAtomically(folder / "depth.txt", depth_txt);
  WriteFileAtomically(folder / "detections.txt", detections_txt);
  WriteTumTrajectory(folder / "groundtruth.txt", groundtruth,
                     {"ground truth of the robot base (planar), simulated", "timestamp tx ty tz qx qy qz qw"});
  WriteTumTrajectory(folder / "odometry.txt", odometry.poses,
                     {"wheel odometry of the robot base (planar), simulated", "timestamp tx ty tz qx qy qz qw"});
  WriteFileAtomically(folder / "world.json", WorldToJson(scene));
  WriteSensorSetup(folder / "sequence.json", sensor,
                   SimulatorSettingsJson(world, options, odometry, summary.clutter));

  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace roomslam
