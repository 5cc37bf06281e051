#pragma once

// A ROS1 bag reader written from the format's specification (bag_format.h), for the messages of
// ros_messages.h. Opening a bag walks every record of the file once, each chunk decompressed
// once, and checks every length against the record that holds it: a record past the end of the
// file, a record past the end of its chunk, a chunk that does not decompress to its stated size,
// a message on a connection the bag never declares are errors naming the byte where they are.
// Index records are not needed (a bag whose recording was cut off before its index reads too).
// Messages are decoded on demand; every decoding error names the topic and the message.

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/io/rosbag/bag_format.h"
#include "core/io/rosbag/ros_messages.h"

namespace roomslam::rosbag_io {

// One message as the walk through the bag found it.
struct MessageRef {
  static constexpr std::uint32_t kNoChunk = 0xffffffffu;
  std::uint32_t connection = 0;
  Stamp time;                          // the bag's time of the message
  std::uint32_t chunk = kNoChunk;      // the chunk that holds it; none for a record outside any chunk
  std::uint64_t offset = 0;            // of its bytes, in the chunk's records (or in the file)
  std::uint32_t size = 0;
  std::uint32_t number = 0;            // on its topic, from 1, in the order of bag times
  bool prefix_kept = false;            // its first bytes were kept from the walk (types roomslam decodes)
  std::uint64_t prefix_at = 0;
  std::uint32_t prefix_size = 0;
};

// Where an image message is and what its header says; its pixels are read by ReadImage.
struct ImageRef {
  const MessageRef* message = nullptr;
  Stamp stamp;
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
  // The messages on `topic` in the order of their bag times; none for a topic the bag lacks.
  std::vector<const MessageRef*> Messages(const std::string& topic) const;
  const std::string& TopicOf(const MessageRef& message) const;
  const std::string& TypeOf(const MessageRef& message) const;
  // "topic /pose, message 3 (nav_msgs/Odometry at bag time 1311868164.500000000)", for messages.
  std::string Describe(const MessageRef& message) const;
  // The message's bytes, read from its chunk; the last chunks decompressed are kept, shared by the
  // threads that read (frames of one chunk, read by several threads, decompress it once). Safe
  // from several threads.
  std::vector<std::uint8_t> Read(const MessageRef& message) const;

  // The typed messages; each throws BagError naming the topic and the message for a message of
  // another type or one that does not decode.
  std::vector<std::vector<ImageRef>> ImageRefs(const std::vector<std::string>& topics) const;
  Image ReadImage(const ImageRef& ref) const;
  CameraInfo ReadCameraInfo(const MessageRef& message) const;
  // Any of the pose types (nav_msgs/Odometry, geometry_msgs/PoseWithCovarianceStamped or PoseStamped).
  Pose ReadPose(const MessageRef& message) const;
  // Every transform of every tf message on the topic, in the order of bag times, with the
  // message it came from (for messages).
  void ForEachTransform(const std::string& topic,
                        const std::function<void(const Transform&, const MessageRef&)>& visit) const;

 private:
  struct Connection {
    std::string topic, type, md5sum;
  };
  struct Chunk {
    std::uint64_t data_at = 0, data_size = 0, size = 0;
    Compression compression = Compression::kNone;
  };
  void Walk();
  void WalkChunk(std::span<const std::uint8_t> records, std::uint32_t chunk, std::uint64_t chunk_at);
  void AddConnection(const Fields& header, std::span<const std::uint8_t> data, const std::string& where);
  void AddMessage(const Fields& header, std::uint32_t chunk, std::uint64_t offset, std::uint32_t size,
                  std::span<const std::uint8_t> prefix, const std::string& where);
  void IndexTopics();
  std::vector<std::uint8_t> ReadAt(std::uint64_t at, std::uint64_t size) const;
  std::shared_ptr<const std::vector<std::uint8_t>> ChunkRecords(std::uint32_t chunk) const;
  // The message's bytes as `Decode` wants them, its errors named after the message.
  template <typename Decode>
  auto DecodeMessage(const MessageRef& message, const char* wanted, bool prefix_will_do, Decode decode) const;

  int fd_ = -1;
  std::uint64_t file_size_ = 0;
  std::map<std::uint32_t, Connection> connections_;
  std::vector<Chunk> chunks_;
  std::vector<MessageRef> messages_;
  std::vector<std::uint8_t> prefixes_;
  std::map<std::string, std::vector<std::size_t>> topics_;  // message indices in bag-time order
  struct CachedChunk {
    std::uint32_t chunk;
    std::shared_ptr<const std::vector<std::uint8_t>> records;  // none while a thread decompresses it
  };
  mutable std::mutex cache_mutex_;
  mutable std::condition_variable cache_ready_;
  mutable std::deque<CachedChunk> cache_;  // the most recent last
};

}  // namespace roomslam::rosbag_io
