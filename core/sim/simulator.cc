#include "core/sim/simulator.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/progress.h"
#include "core/io/detections_file.h"
#include "core/io/image.h"
#include "core/io/sensor.h"
#include "core/io/tum_trajectory.h"
#include "core/sim/raycaster.h"
#include "core/sim/robot_path.h"

namespace roomslam {
namespace {

namespace fs = std::filesystem;

// Independent random streams, so that changing one noise scale leaves the others' draws alone.
constexpr std::uint64_t kOdometryStream = 0x6f646f6dULL;
constexpr std::uint64_t kDepthStream = 0x64657074ULL;
constexpr std::uint64_t kDetectionStream = 0x64657465ULL;

bool LooksLikeSequence(const fs::path& folder) {
  return fs::exists(folder / "sequence.json") || fs::exists(folder / "rgb.txt") ||
         fs::is_empty(folder);
}

void CheckReplaceable(const fs::path& output) {
  if (!fs::exists(output)) return;
  if (!fs::is_directory(output) || !LooksLikeSequence(output)) {
    throw InputError(output.string(), 0,
                     "exists and is not a sequence folder; refusing to overwrite it");
  }
}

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

void AddDepthNoise(const RaycastImage& truth, double scale, double depth_factor, Random* random,
                   DepthImage* depth) {
  depth->width = truth.width;
  depth->height = truth.height;
  depth->pixels.resize(truth.depth.size());
  for (std::size_t i = 0; i < truth.depth.size(); ++i) {
    const double z = truth.depth[i];
    if (z <= 0.0f) {
      depth->pixels[i] = 0;
      continue;
    }
    const double noisy = scale > 0.0 ? z + random->Gaussian(scale * DepthNoiseSigma(z)) : z;
    depth->pixels[i] = QuantizeDepth(noisy, depth_factor);
  }
}

// The boxes of the objects visible in the frame: the extent of each object's visible pixels,
// corners jittered, about 5 % missed.
std::vector<Detection> DetectObjects(const World& world, const RaycastImage& image,
                                     const SimulatorOptions& options, Random* random) {
  struct Extent {
    int count = 0, u0 = 1 << 30, v0 = 1 << 30, u1 = -1, v1 = -1;
  };
  std::vector<Extent> extents(world.objects.size());
  for (int v = 0; v < image.height; ++v) {
    for (int u = 0; u < image.width; ++u) {
      const int object = image.object[static_cast<std::size_t>(v) * image.width + u];
      if (object < 0) continue;
      Extent& e = extents[object];
      ++e.count;
      e.u0 = std::min(e.u0, u), e.v0 = std::min(e.v0, v);
      e.u1 = std::max(e.u1, u), e.v1 = std::max(e.v1, v);
    }
  }
  const int min_pixels = std::max(40, static_cast<int>(0.0015 * image.width * image.height));
  const double jitter = 4.0 * image.width / 640.0 * options.detection_noise;
  std::vector<Detection> detections;
  for (std::size_t i = 0; i < extents.size(); ++i) {
    const Extent& e = extents[i];
    if (e.count < min_pixels) continue;
    const bool missed = random->Uniform() < 0.05 * std::min(1.0, options.detection_noise);
    const double score = random->Uniform(0.55, 0.99);
    double box[4] = {e.u0 - 0.5, e.v0 - 0.5, e.u1 + 0.5, e.v1 + 0.5};
    for (double& corner : box) corner += random->Gaussian(jitter);
    if (missed) continue;
    Detection d;
    d.class_name = world.objects[i].class_name;
    d.score = score;
    d.x_min = std::clamp(std::min(box[0], box[2]), 0.0, image.width - 1.0);
    d.x_max = std::clamp(std::max(box[0], box[2]), 0.0, image.width - 1.0);
    d.y_min = std::clamp(std::min(box[1], box[3]), 0.0, image.height - 1.0);
    d.y_max = std::clamp(std::max(box[1], box[3]), 0.0, image.height - 1.0);
    detections.push_back(d);
  }
  return detections;
}

std::string SimulatorSettingsJson(const World& world, const SimulatorOptions& options) {
  const nlohmann::json settings = {
      {"simulator",
       {{"world", world.name},
        {"seed", options.seed},
        {"rate_hz", options.rate_hz},
        {"speed_m_per_s", options.speed_m_per_s},
        {"turn_rate_rad_per_s", options.turn_rate_rad_per_s},
        {"odometry_noise", options.odometry_noise},
        {"depth_noise", options.depth_noise},
        {"detection_noise", options.detection_noise}}}};
  return settings.dump();
}

}  // namespace

bool SimulatorOptions::IsValid(std::string* error) const {
  auto fail = [error](const std::string& message) {
    if (error) *error = message;
    return false;
  };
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
  return Pose2(true_step.x() + random->Gaussian(sigma_t), true_step.y() + random->Gaussian(sigma_t),
               true_step.theta() + random->Gaussian(sigma_r) + bias);
}

double DepthNoiseSigma(double z) { return 0.0012 + 0.0019 * (z - 0.4) * (z - 0.4); }

std::uint16_t QuantizeDepth(double z, double depth_factor) {
  if (!(z >= kMinDepthM && z <= kMaxDepthM)) return 0;
  return static_cast<std::uint16_t>(std::lround(std::min(z * depth_factor, 65535.0)));
}

SimulationSummary Simulate(const World& world, const fs::path& output,
                           const SimulatorOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw InputError("simulate", 0, error);
  CheckReplaceable(output);
  const auto start = std::chrono::steady_clock::now();

  const SensorSetup sensor = SimulatedSensor(options);
  const Raycaster raycaster(world, sensor);
  const std::vector<Pose2> truth = SampleRobotPath(
      world.path, {options.speed_m_per_s, options.turn_rate_rad_per_s, options.rate_hz});

  StagingFolder staging(output);
  fs::create_directories(staging.path() / "rgb");
  fs::create_directories(staging.path() / "depth");
  Random odometry_random(options.seed ^ kOdometryStream);
  Random depth_random(options.seed ^ kDepthStream);
  Random detection_random(options.seed ^ kDetectionStream);

  std::string rgb_txt = "# color images\n# simulated by roomslam from world '" + world.name +
                        "'\n# timestamp filename\n";
  std::string depth_txt = "# depth maps\n# simulated by roomslam from world '" + world.name +
                          "'\n# timestamp filename\n";
  std::string detections_txt = "# timestamp class score x_min y_min x_max y_max\n";
  std::vector<StampedPose> groundtruth, odometry;
  SimulationSummary summary;
  RaycastImage image;
  DepthImage depth;
  ColorImage color;
  Pose2 odometry_pose = truth.front();
  Progress progress("simulate " + world.name, static_cast<long>(truth.size()));
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const double t = static_cast<double>(i) / options.rate_hz;
    const std::string stamp = FormatTimestamp(t);
    if (i > 0) {
      const Pose2 step = truth[i - 1].inverse() * truth[i];
      odometry_pose = odometry_pose * NoisyOdometryStep(step, options.odometry_noise, &odometry_random);
      summary.path_length_m += step.translation().norm();
    }
    raycaster.Render(truth[i], &image);
    AddDepthNoise(image, options.depth_noise, sensor.camera.depth_factor, &depth_random, &depth);
    color.width = image.width;
    color.height = image.height;
    color.rgb = image.rgb;
    WriteColorPng(staging.path() / "rgb" / (stamp + ".png"), color);
    WriteDepthPng(staging.path() / "depth" / (stamp + ".png"), depth);
    rgb_txt += stamp + " rgb/" + stamp + ".png\n";
    depth_txt += stamp + " depth/" + stamp + ".png\n";
    groundtruth.push_back({t, ToIsometry(truth[i])});
    odometry.push_back({t, ToIsometry(odometry_pose)});
    for (const Detection& d : DetectObjects(world, image, options, &detection_random)) {
      detections_txt += FormatDetectionLine({t, d});
      ++summary.detections;
    }
    progress.Update(static_cast<long>(i + 1));
  }
  summary.frames = static_cast<int>(truth.size());

  WriteFileAtomically(staging.path() / "rgb.txt", rgb_txt);
  WriteFileAtomically(staging.path() / "depth.txt", depth_txt);
  WriteFileAtomically(staging.path() / "detections.txt", detections_txt);
  WriteTumTrajectory(staging.path() / "groundtruth.txt", groundtruth,
                     {"ground truth of the robot base (planar), simulated", "timestamp tx ty tz qx qy qz qw"});
  WriteTumTrajectory(staging.path() / "odometry.txt", odometry,
                     {"wheel odometry of the robot base (planar), simulated", "timestamp tx ty tz qx qy qz qw"});
  WriteFileAtomically(staging.path() / "world.json", WorldToJson(world));
  WriteSensorSetup(staging.path() / "sequence.json", sensor, SimulatorSettingsJson(world, options));

  CheckReplaceable(output);
  staging.MoveTo(output);
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace roomslam
