#pragma once

// A ROS1 bag writer (format 2.0, bag_format.h), as rosbag writes them: chunks of about 768 KB,
// each followed by its index records, then the connections and the chunk infos, and the bag
// header rewritten at the start. Every write is checked: a full disk is a BagError, and the
// destructor only closes the file (a bag not closed is left to its caller's temporary file).

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/io/rosbag/bag_format.h"
#include "core/io/rosbag/ros_messages.h"

namespace roomslam::rosbag_io {

class BagWriter {
 public:
  BagWriter(const std::string& path, Compression compression);  // throws BagError
  ~BagWriter();
  BagWriter(const BagWriter&) = delete;
  BagWriter& operator=(const BagWriter&) = delete;

  // A message of `type` (one of ros_messages.h's, whose schema names the connection) at bag time
  // `time`.
  void Write(const std::string& topic, const std::string& type, const Stamp& time, const std::vector<std::uint8_t>& bytes);
  // Each message at its header stamp as bag time.
  void WriteImage(const std::string& topic, const Image& image);
  void WriteCameraInfo(const std::string& topic, const CameraInfo& info);
  void WriteOdometry(const std::string& topic, const Pose& pose);
  // type_name: kTfType, or kTfOldType as the TUM bags name it (the two are the same message).
  void WriteTransforms(const std::string& topic, const std::vector<Transform>& transforms, const std::string& type_name);
  void Close();

 private:
  struct Connection {
    std::uint32_t id;
    std::string topic, type;
  };
  struct ChunkInfo {
    std::uint64_t position;
    Stamp start, end;
    std::map<std::uint32_t, std::uint32_t> counts;  // messages a connection
  };
  void Append(const std::string& bytes);
  void FlushChunk();
  std::string ConnectionRecord(const Connection& connection) const;

  Compression compression_;
  int fd_ = -1;
  std::uint64_t position_ = 0;
  std::map<std::string, Connection> connections_;  // by topic
  std::vector<std::uint8_t> chunk_;
  std::map<std::uint32_t, std::vector<std::pair<Stamp, std::uint32_t>>> chunk_index_;  // time, offset
  Stamp chunk_start_, chunk_end_;
  std::vector<ChunkInfo> chunk_infos_;
  bool closed_ = false;
};

}  // namespace roomslam::rosbag_io
