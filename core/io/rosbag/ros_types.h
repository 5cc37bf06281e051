#pragma once

// The ROS1 messages roomslam reads and writes, as plain structures of the standard library only
// and C++17 (the tests' reference bag library, which includes ROS1's headers, shares them);
// ros_messages.h has their serialisation.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace roomslam::rosbag_io {

// A ROS time as seconds and nanoseconds, exact (a double keeps only microseconds at 1.3e9 s).
struct Stamp {
  std::uint32_t sec = 0, nsec = 0;
  double Seconds() const { return sec + 1e-9 * nsec; }
  static Stamp FromSeconds(double seconds);
  bool operator==(const Stamp& o) const { return sec == o.sec && nsec == o.nsec; }
  bool operator<(const Stamp& o) const { return sec < o.sec || (sec == o.sec && nsec < o.nsec); }
};

struct Image {
  Stamp stamp;
  std::string frame_id, encoding;
  std::uint32_t width = 0, height = 0, step = 0;
  bool big_endian = false;
  std::vector<std::uint8_t> data;
};

// An image message's fields but its pixels: what the first bytes of the message say.
struct ImageHeader {
  Stamp stamp;
  std::string frame_id, encoding;
  std::uint32_t width = 0, height = 0, step = 0;
  bool big_endian = false;
  std::uint32_t data_bytes = 0;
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

// How a bag's chunks are compressed.
enum class Compression { kNone, kBz2, kLz4 };

// A topic of a bag: its type, its number of messages and the bag times of its first and last.
struct TopicSummary {
  std::string topic, type;
  std::uint64_t messages = 0;
  double first_s = 0.0, last_s = 0.0;
};

}  // namespace roomslam::rosbag_io
