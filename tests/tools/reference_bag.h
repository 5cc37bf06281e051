#pragma once

// ROS1 bag files through Debian's rosbag_storage (ROS's own bag library), behind plain standard
// types: the tests' reference for roomslam's own reader and writer (core/io/rosbag), which must
// read what rosbag writes and write what rosbag reads. ROS1's message headers do not compile as
// C++20, so this is built as C++17 on its own and this header must stay C++17 with nothing but
// the standard library (core/io/rosbag/ros_types.h, whose message structures it shares, is such a
// header).

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/io/rosbag/ros_types.h"

namespace roomslam::reference_bag {

// A file that is not a bag, or a bag that cannot be read; what() says why.
class BagError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

using rosbag_io::CameraInfo;
using rosbag_io::Compression;
using rosbag_io::Image;
using rosbag_io::Pose;
using rosbag_io::Stamp;
using rosbag_io::TopicSummary;
using rosbag_io::Transform;
using rosbag_io::kCameraInfoType;
using rosbag_io::kImageType;
using rosbag_io::kOdometryType;
using rosbag_io::kPoseCovarianceType;
using rosbag_io::kPoseStampedType;
using rosbag_io::kTfOldType;
using rosbag_io::kTfType;

// Where an image message is: its bag time (to find it again) and its header.
struct ImageRef {
  Stamp bag_time, stamp;
  std::string frame_id, encoding;
  std::uint32_t width = 0, height = 0;
};

class BagReader {
 public:
  explicit BagReader(const std::string& path);  // throws BagError
  ~BagReader();
  BagReader(const BagReader&) = delete;
  BagReader& operator=(const BagReader&) = delete;

  std::vector<TopicSummary> Topics() const;
  // The headers of every image on each topic, in bag order, in one pass through the bag; the
  // pixels are read and dropped.
  std::vector<std::vector<ImageRef>> ImageRefs(const std::vector<std::string>& topics) const;
  // The image found by ImageRefs (same bag time and header stamp). Throws BagError if gone.
  Image ReadImage(const std::string& topic, const ImageRef& ref) const;
  std::optional<CameraInfo> FirstCameraInfo(const std::string& topic) const;
  // Every pose on the topic (any of the pose types above), in bag order.
  std::vector<Pose> Poses(const std::string& topic) const;
  // Every transform of every tf message on the topic, in bag order.
  void ForEachTransform(const std::string& topic, const std::function<void(const Transform&)>& visit) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Writes a bag; every message is written at its header stamp as bag time.
class BagWriter {
 public:
  BagWriter(const std::string& path, Compression compression);  // throws BagError
  ~BagWriter();
  BagWriter(const BagWriter&) = delete;
  BagWriter& operator=(const BagWriter&) = delete;

  void WriteImage(const std::string& topic, const Image& image);
  void WriteCameraInfo(const std::string& topic, const CameraInfo& info);
  void WriteOdometry(const std::string& topic, const Pose& pose);
  // type_name: kTfType, or kTfOldType as the TUM bags name it (the two are the same message).
  void WriteTransforms(const std::string& topic, const std::vector<Transform>& transforms,
                       const std::string& type_name);
  void Close();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace roomslam::reference_bag
