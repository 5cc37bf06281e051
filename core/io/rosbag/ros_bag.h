#pragma once

// ROS1 bag files through Debian's rosbag_storage, behind plain standard types. ROS1's message
// headers do not compile as C++20, so this part of core/io is built as C++17 on its own and this
// header must stay C++17 with nothing but the standard library: no Eigen, no roomslam headers.

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace roomslam::rosbag_io {

// A file that is not a bag, or a bag that cannot be read; what() says why.
class BagError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A ROS time as seconds and nanoseconds, exact (a double keeps only microseconds at 1.3e9 s).
struct Stamp {
  std::uint32_t sec = 0, nsec = 0;
  double Seconds() const { return sec + 1e-9 * nsec; }
  static Stamp FromSeconds(double seconds);
  bool operator==(const Stamp& o) const { return sec == o.sec && nsec == o.nsec; }
};

struct TopicSummary {
  std::string topic, type;
  std::uint64_t messages = 0;
  double first_s = 0.0, last_s = 0.0;  // bag times
};

struct Image {
  Stamp stamp;
  std::string frame_id, encoding;
  std::uint32_t width = 0, height = 0, step = 0;
  bool big_endian = false;
  std::vector<std::uint8_t> data;
};

// Where an image message is: its bag time (to find it again) and its header.
struct ImageRef {
  Stamp bag_time, stamp;
  std::string frame_id, encoding;
  std::uint32_t width = 0, height = 0;
};

struct CameraInfo {
  Stamp stamp;
  std::string frame_id;
  std::uint32_t width = 0, height = 0;
  std::array<double, 9> k{};  // row-major intrinsic matrix
  std::string distortion_model;
  std::vector<double> d;
};

// A pose message: nav_msgs/Odometry, geometry_msgs/PoseWithCovarianceStamped or PoseStamped.
struct Pose {
  Stamp stamp;
  std::string frame_id, child_frame_id;
  std::array<double, 3> position{};
  std::array<double, 4> orientation{0, 0, 0, 1};  // x y z w
};

// One transform of a tf message (tf/tfMessage or tf2_msgs/TFMessage).
struct Transform {
  Stamp stamp;
  std::string parent, child;
  std::array<double, 3> translation{};
  std::array<double, 4> rotation{0, 0, 0, 1};  // x y z w
};

inline constexpr const char* kImageType = "sensor_msgs/Image";
inline constexpr const char* kCameraInfoType = "sensor_msgs/CameraInfo";
inline constexpr const char* kOdometryType = "nav_msgs/Odometry";
inline constexpr const char* kPoseCovarianceType = "geometry_msgs/PoseWithCovarianceStamped";
inline constexpr const char* kPoseStampedType = "geometry_msgs/PoseStamped";
inline constexpr const char* kTfType = "tf2_msgs/TFMessage";
inline constexpr const char* kTfOldType = "tf/tfMessage";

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

enum class Compression { kNone, kBz2, kLz4 };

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

}  // namespace roomslam::rosbag_io
