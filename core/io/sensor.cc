#include "core/io/sensor.h"

#include <cmath>
#include <numbers>
#include <sstream>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/input_file.h"
#include "core/common/pose2.h"
#include "core/io/image.h"
#include "core/io/json_util.h"
#include "core/io/text_table.h"

namespace roomslam {

using json_util::Json;
using json_util::JsonNode;

double CameraIntrinsics::PixelsForAngle(double radians) const { return fx * std::tan(radians); }

Eigen::Isometry3d PoseFromXyzRpy(double x, double y, double z, double roll, double pitch,
                                 double yaw) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                   Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                      .toRotationMatrix();
  pose.translation() = Eigen::Vector3d(x, y, z);
  return pose;
}

Eigen::Matrix<double, 6, 1> XyzRpyFromPose(const Eigen::Isometry3d& pose) {
  const Eigen::Matrix3d r = pose.rotation();
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  const double roll = std::atan2(r(2, 1), r(2, 2));
  const double yaw = std::atan2(r(1, 0), r(0, 0));
  Eigen::Matrix<double, 6, 1> v;
  v << pose.translation(), roll, pitch, yaw;
  return v;
}

Eigen::Isometry3d LevelForwardCamera(double forward, double height) {
  return PoseFromXyzRpy(forward, 0.0, height, -std::numbers::pi / 2, 0.0, -std::numbers::pi / 2);
}

Eigen::Isometry3d CameraFromBodyPose(double x, double y, double z, double roll_deg, double pitch_deg,
                                     double yaw_deg) {
  const Eigen::Isometry3d body = PoseFromXyzRpy(x, y, z, roll_deg * kDegree, pitch_deg * kDegree, yaw_deg * kDegree);
  return body * LevelForwardCamera(0.0, 0.0);  // the optical frame in the body frame
}

Eigen::Isometry3d CameraBodyPose(const Eigen::Isometry3d& camera_in_base) {
  return camera_in_base * LevelForwardCamera(0.0, 0.0).inverse();
}

Eigen::Isometry3d ParseExtrinsics(const std::string& text) {
  std::istringstream in(text);
  double v[6];
  for (double& value : v) {
    if (!(in >> value) || !std::isfinite(value)) {
      throw InputError("--extrinsics", 0, "'" + text + "' is not six numbers: x y z (m) roll pitch yaw (degrees)");
    }
  }
  std::string rest;
  if (in >> rest) throw InputError("--extrinsics", 0, "'" + text + "' has more than six numbers");
  // The bounds of sequence.json's mounting: within a kilometre of the base, angles within a turn.
  static constexpr const char* kNames[6] = {"x", "y", "z", "roll", "pitch", "yaw"};
  for (int i = 0; i < 6; ++i) {
    const double bound = i < 3 ? kMaxMountingM : 360.0;
    if (std::fabs(v[i]) > bound) {
      std::ostringstream message;
      message << "'" << text << "': the " << kNames[i] << " " << v[i] << " is outside [-" << bound << ", " << bound
              << "] " << (i < 3 ? "m" : "degrees");
      throw InputError("--extrinsics", 0, message.str());
    }
  }
  return CameraFromBodyPose(v[0], v[1], v[2], v[3], v[4], v[5]);
}

std::optional<SensorSetup> CameraPreset(const std::string& name) {
  SensorSetup setup;
  setup.camera_in_base = LevelForwardCamera(0.0, kPresetCameraHeight);
  setup.groundtruth_frame = SensorSetup::Frame::kCamera;
  setup.description = "camera preset " + name;
  CameraIntrinsics& c = setup.camera;
  // vision.in.tum.de/data/datasets/rgbd-dataset/file_formats#intrinsic_camera_calibration
  if (name == "fr1") {
    c.fx = 517.3, c.fy = 516.5, c.cx = 318.6, c.cy = 255.3;
  } else if (name == "fr2") {
    c.fx = 520.9, c.fy = 521.0, c.cx = 325.1, c.cy = 249.7;
  } else if (name == "fr3") {
    c.fx = 535.4, c.fy = 539.2, c.cx = 320.1, c.cy = 247.6;
  } else if (name == "ros") {
    c.fx = 525.0, c.fy = 525.0, c.cx = 319.5, c.cy = 239.5;
  } else {
    return std::nullopt;
  }
  c.width = 640, c.height = 480, c.depth_factor = 5000.0;
  return setup;
}

std::vector<std::string> CameraPresetNames() { return {"fr1", "fr2", "fr3", "ros"}; }

SensorSetup ReadSensorSetup(const std::filesystem::path& path) {
  const JsonNode root = JsonNode::ParseFile(path, kMaxSettingsFileBytes);
  if (!root.IsObject()) root.Fail("expected a JSON object");
  if (const auto format = root.Find("format"); format && format->String() != "roomslam-sequence/1") {
    format->Fail("expected \"roomslam-sequence/1\" (this roomslam reads version 1), got \"" + format->String() + "\"");
  }
  SensorSetup setup;
  setup.description = path.string();
  const JsonNode camera = root["camera"];
  CameraIntrinsics& c = setup.camera;
  // Bounds that no real camera comes near, so that every later product stays finite.
  constexpr double kMaxFocalPx = 1e6, kMaxCentrePx = 1e5;
  c.fx = camera["fx"].NumberIn(1e-3, kMaxFocalPx);
  c.fy = camera["fy"].NumberIn(1e-3, kMaxFocalPx);
  c.cx = camera["cx"].NumberIn(-kMaxCentrePx, kMaxCentrePx);
  c.cy = camera["cy"].NumberIn(-kMaxCentrePx, kMaxCentrePx);
  c.width = camera["width"].Integer();
  c.height = camera["height"].Integer();
  if (c.width <= 0 || c.width > 16384) camera["width"].Fail("expected 1 to 16384 pixels");
  if (c.height <= 0 || c.height > 16384) camera["height"].Fail("expected 1 to 16384 pixels");
  if (static_cast<std::int64_t>(c.width) * c.height > kMaxImagePixels) {
    camera.Fail("width x height is more than the " + std::to_string(kMaxImagePixels) + " pixels an image may have");
  }
  c.depth_factor = camera.Find("depth_factor") ? camera["depth_factor"].NumberIn(1e-6, 1e9) : 5000.0;
  if (const auto pose = root.Find("camera_pose")) {
    const JsonNode& p = *pose;
    const auto metres = [&](const char* key) { return p[key].NumberIn(-kMaxMountingM, kMaxMountingM); };
    const auto radians = [&](const char* key) { return p[key].NumberIn(-kMaxAngleRad, kMaxAngleRad); };
    setup.camera_in_base = PoseFromXyzRpy(metres("x"), metres("y"), metres("z"), radians("roll"),
                                          radians("pitch"), radians("yaw"));
  } else {
    setup.camera_in_base = LevelForwardCamera(0.0, kPresetCameraHeight);
  }
  if (const auto frame = root.Find("groundtruth_frame")) {
    const std::string value = frame->String();
    if (value == "base") {
      setup.groundtruth_frame = SensorSetup::Frame::kBase;
    } else if (value == "camera") {
      setup.groundtruth_frame = SensorSetup::Frame::kCamera;
    } else {
      frame->Fail("expected \"base\" or \"camera\"");
    }
  }
  return setup;
}

namespace {

Json CameraPoseJson(const Eigen::Isometry3d& camera_in_base) {
  const auto xyzrpy = XyzRpyFromPose(camera_in_base);
  return {{"x", xyzrpy[0]},    {"y", xyzrpy[1]},     {"z", xyzrpy[2]},
          {"roll", xyzrpy[3]}, {"pitch", xyzrpy[4]}, {"yaw", xyzrpy[5]}};
}

}  // namespace

void WriteCameraPose(const std::filesystem::path& path, const SensorSetup& setup,
                     const Eigen::Isometry3d& camera_in_base) {
  if (!std::filesystem::exists(path)) {
    SensorSetup updated = setup;
    updated.camera_in_base = camera_in_base;
    WriteSensorSetup(path, updated, "");
    return;
  }
  ReadSensorSetup(path);  // the file is checked as a run would read it
  Json root = JsonNode::ParseFile(path, kMaxSettingsFileBytes).raw();
  root["camera_pose"] = CameraPoseJson(camera_in_base);
  WriteFileAtomically(path, root.dump(2) + "\n");
}

void WriteSensorSetup(const std::filesystem::path& path, const SensorSetup& setup,
                      const std::string& extra_json_object) {
  const CameraIntrinsics& c = setup.camera;
  Json root = extra_json_object.empty() ? Json::object() : Json::parse(extra_json_object);
  root["format"] = "roomslam-sequence/1";
  root["camera"] = {{"fx", c.fx},         {"fy", c.fy},         {"cx", c.cx},
                    {"cy", c.cy},         {"width", c.width},   {"height", c.height},
                    {"depth_factor", c.depth_factor}};
  root["camera_pose"] = CameraPoseJson(setup.camera_in_base);
  root["groundtruth_frame"] =
      setup.groundtruth_frame == SensorSetup::Frame::kBase ? "base" : "camera";
  WriteFileAtomically(path, root.dump(2) + "\n");
}

}  // namespace roomslam
