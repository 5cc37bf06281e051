// A sequence written out: as a TUM folder (`roomslam import`) or as a bag in the TUM fr2
// pioneer layout (`simulate --bag`, the tests).

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/interrupt.h"
#include "core/common/progress.h"
#include "core/io/bag.h"
#include "core/io/detections_file.h"
#include "core/io/rosbag/bag_writer.h"
#include "core/io/sequence.h"
#include "core/io/tum_trajectory.h"

namespace roomslam {
namespace {

namespace fs = std::filesystem;

rosbag_io::Transform ToTransform(const Eigen::Isometry3d& pose, rosbag_io::Stamp stamp, std::string parent,
                                 std::string child) {
  const Eigen::Quaterniond q(pose.rotation());
  rosbag_io::Transform t;
  t.stamp = stamp;
  t.parent = std::move(parent);
  t.child = std::move(child);
  t.translation = {pose.translation().x(), pose.translation().y(), pose.translation().z()};
  t.rotation = {q.x(), q.y(), q.z(), q.w()};
  return t;
}

rosbag_io::Image ColorMessage(const ColorImage& color, rosbag_io::Stamp stamp, const std::string& frame) {
  rosbag_io::Image m;
  m.stamp = stamp;
  m.frame_id = frame;
  m.encoding = "rgb8";
  m.width = static_cast<std::uint32_t>(color.width);
  m.height = static_cast<std::uint32_t>(color.height);
  m.step = 3 * m.width;
  m.data = color.rgb;
  return m;
}

rosbag_io::Image DepthMessage(const DepthImage& depth, double depth_factor, BagWriteOptions::DepthEncoding encoding,
                              rosbag_io::Stamp stamp, const std::string& frame) {
  rosbag_io::Image m;
  m.stamp = stamp;
  m.frame_id = frame;
  m.width = static_cast<std::uint32_t>(depth.width);
  m.height = static_cast<std::uint32_t>(depth.height);
  if (encoding == BagWriteOptions::DepthEncoding::k32FC1) {
    m.encoding = "32FC1";
    m.step = 4 * m.width;
    m.data.resize(static_cast<std::size_t>(m.step) * m.height);
    for (std::size_t i = 0; i < depth.pixels.size(); ++i) {
      const float z = depth.pixels[i] == 0 ? std::numeric_limits<float>::quiet_NaN()
                                           : static_cast<float>(depth.pixels[i] / depth_factor);
      std::memcpy(&m.data[4 * i], &z, 4);
    }
  } else {
    m.encoding = "16UC1";
    m.step = 2 * m.width;
    m.data.resize(static_cast<std::size_t>(m.step) * m.height);
    for (std::size_t i = 0; i < depth.pixels.size(); ++i) {
      const auto mm = static_cast<std::uint16_t>(std::lround(std::min(65535.0, depth.pixels[i] * 1000.0 / depth_factor)));
      std::memcpy(&m.data[2 * i], &mm, 2);
    }
  }
  return m;
}

}  // namespace

void WriteSequenceFolder(const Sequence& sequence, const fs::path& output) {
  StagingFolder staging(output, SequenceFolderEntries());
  fs::create_directories(staging.path() / "rgb");
  fs::create_directories(staging.path() / "depth");
  std::string rgb_txt = "# color images\n# imported by roomslam from " + sequence.folder().filename().string() +
                        "\n# timestamp filename\n";
  std::string depth_txt = "# depth maps\n# imported by roomslam from " + sequence.folder().filename().string() +
                          "\n# timestamp filename\n";
  std::string detections_txt = "# timestamp class score x_min y_min x_max y_max\n";
  std::vector<StampedPose> odometry;
  Progress progress("import " + sequence.folder().filename().string(), static_cast<long>(sequence.frames().size()));
  for (const SequenceFrame& frame : sequence.frames()) {
    const std::string rgb_name = "rgb/" + FormatTimestamp(frame.timestamp) + ".png";
    const std::string depth_name = "depth/" + FormatTimestamp(frame.depth_timestamp) + ".png";
    WriteColorPng(staging.path() / rgb_name, sequence.ReadColor(frame));
    WriteDepthPng(staging.path() / depth_name, sequence.ReadDepth(frame));
    rgb_txt += FormatTimestamp(frame.timestamp) + " " + rgb_name + "\n";
    depth_txt += FormatTimestamp(frame.depth_timestamp) + " " + depth_name + "\n";
    // The odometry where the frame reads it, so that the folder gives every frame the same.
    odometry.push_back({std::stod(FormatTimestamp(frame.depth_timestamp)), ToIsometry(frame.odometry)});
    for (const Detection& d : frame.detections) detections_txt += FormatDetectionLine({frame.timestamp, d});
    progress.Update(frame.index + 1);
    if (InterruptRequested()) throw Interrupted{InterruptSignal()};  // the staging folder goes
  }
  WriteFileAtomically(staging.path() / "rgb.txt", rgb_txt);
  WriteFileAtomically(staging.path() / "depth.txt", depth_txt);
  if (sequence.has_detections()) WriteFileAtomically(staging.path() / "detections.txt", detections_txt);
  WriteTumTrajectory(staging.path() / "odometry.txt", odometry,
                     {"wheel odometry of the robot base, at every frame's depth image", "timestamp tx ty tz qx qy qz qw"});
  WriteSensorSetup(staging.path() / "sequence.json", sequence.sensor(), "{}");
  staging.Commit();
}

void WriteSequenceBag(const Sequence& sequence, const fs::path& bag, const BagWriteOptions& options) {
  if (sequence.frames().empty()) throw InputError(sequence.folder().string(), 0, "empty sequence");
  const std::string slash = options.leading_slashes ? "/" : "";
  const std::string base = slash + "base_link", odom = slash + "odom";
  const std::string camera_frame = slash + "openni_rgb_optical_frame";
  const SensorSetup& sensor = sequence.sensor();
  const auto compression = options.compression == BagWriteOptions::Compression::kBz2   ? rosbag_io::Compression::kBz2
                           : options.compression == BagWriteOptions::Compression::kLz4 ? rosbag_io::Compression::kLz4
                                                                                       : rosbag_io::Compression::kNone;
  const std::string tf_type = options.old_tf_type ? rosbag_io::kTfOldType : rosbag_io::kTfType;
  const Eigen::Isometry3d mounting = options.placeholder_tf ? Eigen::Isometry3d::Identity() : sensor.camera_in_base;

  try {
    rosbag_io::BagWriter writer(bag.string(), compression);
    rosbag_io::CameraInfo info;
    info.frame_id = camera_frame;
    info.width = static_cast<std::uint32_t>(sensor.camera.width);
    info.height = static_cast<std::uint32_t>(sensor.camera.height);
    info.k = {sensor.camera.fx, 0, sensor.camera.cx, 0, sensor.camera.fy, sensor.camera.cy, 0, 0, 1};
    info.distortion_model = "plumb_bob";
    info.d = {0, 0, 0, 0, 0};
    double next_odometry = -std::numeric_limits<double>::infinity();
    for (const SequenceFrame& frame : sequence.frames()) {
      const auto stamp = rosbag_io::Stamp::FromSeconds(frame.timestamp + options.start_time_s);
      const auto depth_stamp = rosbag_io::Stamp::FromSeconds(frame.depth_timestamp + options.start_time_s);
      if (frame.depth_timestamp >= next_odometry - 1e-6) {
        rosbag_io::Pose pose;
        pose.stamp = depth_stamp;
        pose.frame_id = odom;
        pose.child_frame_id = base;
        const Eigen::Isometry3d odometry = ToIsometry(frame.odometry);
        const Eigen::Quaterniond q(odometry.rotation());
        pose.position = {odometry.translation().x(), odometry.translation().y(), 0.0};
        pose.orientation = {q.x(), q.y(), q.z(), q.w()};
        writer.WriteOdometry("/pose", pose);
        writer.WriteTransforms("/tf", {ToTransform(odometry, depth_stamp, odom, base),
                                       ToTransform(mounting, depth_stamp, base, camera_frame)}, tf_type);
        next_odometry = frame.depth_timestamp + 1.0 / options.odometry_rate_hz;
      }
      info.stamp = stamp;
      writer.WriteCameraInfo("/camera/rgb/camera_info", info);
      writer.WriteImage("/camera/rgb/image_color", ColorMessage(sequence.ReadColor(frame), stamp, camera_frame));
      writer.WriteImage("/camera/depth/image", DepthMessage(sequence.ReadDepth(frame), sensor.camera.depth_factor,
                                                           options.depth, depth_stamp, camera_frame));
      if (InterruptRequested()) throw Interrupted{InterruptSignal()};
    }
    writer.Close();
  } catch (const rosbag_io::BagError& e) {
    throw std::runtime_error((options.named_as.empty() ? bag : options.named_as).string() + ": " + e.what());
  }
  if (!options.detections_file.empty()) {
    std::string text = "# timestamp class score x_min y_min x_max y_max (times of " + bag.filename().string() + ")\n";
    for (const SequenceFrame& frame : sequence.frames()) {
      for (const Detection& d : frame.detections) text += FormatDetectionLine({frame.timestamp + options.start_time_s, d});
    }
    WriteFileAtomically(options.detections_file, text);
  }
}

}  // namespace roomslam
