#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/io/bag_topics.h"
#include "core/io/sequence.h"

namespace roomslam {

// ROS1 bags (format 2.0, chunks uncompressed, bz2 or lz4), read through Debian's rosbag_storage
// without ROS. Sequence::Open reads a bag as a sequence; this header has the rest.

// True when the file starts as a ROS1 bag does ("#ROSBAG V2.0").
bool IsBagFile(const std::filesystem::path& path);

struct BagTopicInfo {
  std::string topic, type;
  std::uint64_t messages = 0;
  double first_s = 0.0, last_s = 0.0;
  double RateHz() const;
};

struct BagDescription {
  double start_s = 0.0, duration_s = 0.0;
  std::vector<BagTopicInfo> topics;
  std::string layout;  // which layout the topics were found by
  BagTopics used;      // what roomslam reads: empty where nothing fits
};

// Throws InputError naming the file for a file that is not a readable bag.
BagDescription DescribeBag(const std::filesystem::path& path, const BagTopics& overrides);
// `roomslam info`: the topics, then which ones roomslam uses for what.
std::string FormatBagDescription(const std::filesystem::path& path, const BagDescription& description);

// `roomslam import`: the sequence as a folder in the TUM layout, with odometry.txt (the odometry
// at every frame), sequence.json and, when the sequence has them, detections.txt.
void WriteSequenceFolder(const Sequence& sequence, const std::filesystem::path& output);

// How `simulate --bag` and the tests write a sequence as a bag in the TUM fr2 pioneer layout.
struct BagWriteOptions {
  enum class Compression { kNone, kBz2, kLz4 } compression = Compression::kBz2;
  enum class DepthEncoding { k32FC1, k16UC1 } depth = DepthEncoding::k32FC1;
  double odometry_rate_hz = 10.0;       // /pose, at most the camera's rate
  double start_time_s = 1311868164.0;   // added to the sequence's times (bags hold Unix times)
  bool leading_slashes = true;          // "/base_link", as the TUM bags name frames
  bool old_tf_type = true;              // tf/tfMessage, as the TUM bags name tf2_msgs/TFMessage
  bool placeholder_tf = false;          // base_link -> camera as an identity, not the real mounting
  // When set, the sequence's detections are also written there, in the bag's times (a bag holds
  // no detections: `run BAG --detections FILE` reads them).
  std::filesystem::path detections_file;
  // The path that messages name, where the bag is written to a temporary file first.
  std::filesystem::path named_as;
};
// Writes straight to `bag`: a caller that replaces a file writes to a temporary one (AtomicFile).
// Stops with Interrupted at the first SIGINT or SIGTERM.
void WriteSequenceBag(const Sequence& sequence, const std::filesystem::path& bag, const BagWriteOptions& options);

}  // namespace roomslam
