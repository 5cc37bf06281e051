#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace roomslam {

// Pinhole intrinsics of the depth-registered colour camera. depth value / depth_factor = metres.
struct CameraIntrinsics {
  double fx = 525.0, fy = 525.0, cx = 319.5, cy = 239.5;
  int width = 640, height = 480;
  double depth_factor = 5000.0;
  // The image distance, in pixels, that an angle at the camera spans near the optical axis: how
  // thresholds stated as angles become pixels at any resolution.
  double PixelsForAngle(double radians) const;
};

// Where the camera sits on the robot and what groundtruth.txt describes.
struct SensorSetup {
  CameraIntrinsics camera;
  // The optical frame (z forward, x right, y down) in the robot base frame (x forward, z up).
  Eigen::Isometry3d camera_in_base = Eigen::Isometry3d::Identity();
  // Simulated sequences describe the robot base; real TUM sequences describe the camera.
  enum class Frame { kBase, kCamera };
  Frame groundtruth_frame = Frame::kBase;
  std::string description;  // where the setup came from, for messages and file headers
};

// The camera pose on the base as `x y z roll pitch yaw`, R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Isometry3d PoseFromXyzRpy(double x, double y, double z, double roll, double pitch,
                                 double yaw);
Eigen::Matrix<double, 6, 1> XyzRpyFromPose(const Eigen::Isometry3d& pose);

// A forward-looking camera at `height` m, `forward` m ahead of the base origin, optical axis level.
Eigen::Isometry3d LevelForwardCamera(double forward, double height);

// The optical frame in the base frame for a camera body (x forward, y left, z up, as ROS's
// camera_link) at (x, y, z) m turned by roll, pitch, yaw in degrees, R = Rz(yaw) Ry(pitch) Rx(roll):
// pitch positive = looking down. All zero but z is a level camera z m up.
Eigen::Isometry3d CameraFromBodyPose(double x, double y, double z, double roll_deg, double pitch_deg, double yaw_deg);
// The camera body's pose on the base for an optical frame there: CameraFromBodyPose's inverse
// (angles in radians, as XyzRpyFromPose gives them).
Eigen::Isometry3d CameraBodyPose(const Eigen::Isometry3d& camera_in_base);
// `--extrinsics "x y z roll pitch yaw"` as above; throws InputError naming `--extrinsics`.
Eigen::Isometry3d ParseExtrinsics(const std::string& text);

// Published TUM RGB-D intrinsics: "fr1", "fr2", "fr3", and "ros" (the ROS default 525/319.5/239.5).
// Depth factor 5000. The camera is assumed level and forward-looking at `kPresetCameraHeight`.
std::optional<SensorSetup> CameraPreset(const std::string& name);
std::vector<std::string> CameraPresetNames();
inline constexpr double kPresetCameraHeight = 1.0;
// The farthest a camera may be mounted from the robot's base (sequence.json, --extrinsics, a bag's
// tf), m: no robot is larger, and every product of it stays finite.
inline constexpr double kMaxMountingM = 1e3;

// sequence.json (`roomslam-sequence/1`). Extra keys (the simulator's settings) are kept as JSON
// text in `extra_json` and written back verbatim.
SensorSetup ReadSensorSetup(const std::filesystem::path& path);
void WriteSensorSetup(const std::filesystem::path& path, const SensorSetup& setup,
                      const std::string& extra_json_object);
// Replaces camera_pose in an existing sequence.json, every other key kept; writes `setup` with
// that pose where there is none yet.
void WriteCameraPose(const std::filesystem::path& path, const SensorSetup& setup,
                     const Eigen::Isometry3d& camera_in_base);

}  // namespace roomslam
