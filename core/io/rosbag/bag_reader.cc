#include "core/io/rosbag/bag_reader.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "core/io/rosbag/ros_schemas.h"

namespace roomslam::rosbag_io {
namespace {

// How many first bytes of a message of a decoded type the walk keeps: a camera_info, a pose or a
// tf message whole, an image's header (the pixels are read when the frame is).
constexpr std::uint32_t kPrefixBytes = 4096;

std::string Unreadable(const std::string& what) { return "not a readable ROS1 bag (truncated or damaged?): " + what; }

std::string At(std::uint64_t position) { return "the record at byte " + std::to_string(position); }

std::string StampText(const Stamp& s) {
  char text[32];
  std::snprintf(text, sizeof(text), "%u.%09u", s.sec, s.nsec);
  return text;
}

// How many decompressed chunks the reader keeps: the frame reader's threads take frames in turn,
// so the frames of one chunk go to each of them about the same time.
constexpr std::size_t kCachedChunks = 4;

// A record's header fields and its op; every failure named after `where`.
std::pair<Fields, Op> RecordHeader(std::span<const std::uint8_t> bytes, const std::string& where) {
  Fields header;
  try {
    header = ParseFields(bytes);
  } catch (const BagError& e) {
    throw BagError(Unreadable(where + ": its header: " + e.what()));
  }
  const auto op = static_cast<Op>(IntegerField(header, "op", 1, Unreadable(where)));
  return {std::move(header), op};
}

}  // namespace

BagReader::BagReader(const std::string& path) {
  fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd_ < 0) throw BagError(std::string("cannot be read: ") + std::strerror(errno));
  struct stat status = {};
  if (::fstat(fd_, &status) != 0 || !S_ISREG(status.st_mode)) {
    ::close(fd_);
    throw BagError("is not a regular file");
  }
  file_size_ = static_cast<std::uint64_t>(status.st_size);
  try {
    Walk();
    IndexTopics();
  } catch (...) {
    ::close(fd_);
    throw;
  }
}

BagReader::~BagReader() {
  if (fd_ >= 0) ::close(fd_);
}

std::vector<std::uint8_t> BagReader::ReadAt(std::uint64_t at, std::uint64_t size) const {
  std::vector<std::uint8_t> bytes(size);
  for (std::uint64_t done = 0; done < size;) {
    const ssize_t n = ::pread(fd_, bytes.data() + done, size - done, static_cast<off_t>(at + done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw BagError(Unreadable("cannot read " + std::to_string(size) + " bytes at byte " + std::to_string(at)));
    done += static_cast<std::uint64_t>(n);
  }
  return bytes;
}

void BagReader::Walk() {
  if (file_size_ < kBagMagic.size()) throw BagError("is not a ROS1 bag (no #ROSBAG V2.0 header)");
  const std::vector<std::uint8_t> magic = ReadAt(0, kBagMagic.size());
  if (std::string_view(reinterpret_cast<const char*>(magic.data()), magic.size()) != kBagMagic) {
    throw BagError("is not a ROS1 bag (no #ROSBAG V2.0 header)");
  }
  for (std::uint64_t at = kBagMagic.size(); at < file_size_;) {
    const std::string where = At(at);
    if (file_size_ - at < 8) throw BagError(Unreadable(where + " is cut short"));
    const std::uint64_t header_size = ReadU32(ReadAt(at, 4).data());
    if (header_size > kMaxHeaderBytes || header_size + 8 > file_size_ - at) {
      throw BagError(Unreadable(where + " states a header of " + std::to_string(header_size) + " bytes, more than the file holds"));
    }
    const std::vector<std::uint8_t> header_bytes = ReadAt(at + 4, header_size);
    const std::uint64_t data_at = at + 8 + header_size;
    const std::uint64_t data_size = ReadU32(ReadAt(at + 4 + header_size, 4).data());
    if (data_size > file_size_ - data_at) {
      throw BagError(Unreadable(where + " states " + std::to_string(data_size) + " bytes of data, more than the file holds"));
    }
    const auto [header, op] = RecordHeader(header_bytes, where);
    if (op == Op::kChunk) {
      const auto compression = CompressionNamed(header.count("compression") ? header.at("compression") : "");
      if (!compression) throw BagError(Unreadable(where + " is a chunk of an unknown compression"));
      const std::uint64_t size = IntegerField(header, "size", 4, Unreadable(where));
      if (size > kMaxChunkBytes || data_size > 2 * kMaxChunkBytes) {
        throw BagError(Unreadable(where + " is a chunk of " + std::to_string(size) + " bytes uncompressed, more than the " +
                                  std::to_string(kMaxChunkBytes) + " roomslam reads"));
      }
      std::vector<std::uint8_t> records;
      try {
        records = Decompress(*compression, ReadAt(data_at, data_size), size);
      } catch (const BagError& e) {
        throw BagError(Unreadable(where + " is a chunk: " + e.what()));
      }
      const auto chunk = static_cast<std::uint32_t>(chunks_.size());
      chunks_.push_back({data_at, data_size, size, *compression});
      WalkChunk(records, chunk, at);
    } else if (op == Op::kConnection) {
      if (data_size > kMaxHeaderBytes) throw BagError(Unreadable(where + " is a connection of " + std::to_string(data_size) + " bytes"));
      AddConnection(header, ReadAt(data_at, data_size), where);
    } else if (op == Op::kMessageData) {
      AddMessage(header, MessageRef::kNoChunk, data_at, static_cast<std::uint32_t>(data_size),
                 ReadAt(data_at, std::min<std::uint64_t>(data_size, kPrefixBytes)), where);
    } else if (op != Op::kBagHeader && op != Op::kIndexData && op != Op::kChunkInfo) {
      throw BagError(Unreadable(where + " is of an unknown kind (op " + std::to_string(static_cast<int>(op)) + ")"));
    }
    at = data_at + data_size;
  }
  for (const MessageRef& m : messages_) {
    if (!connections_.count(m.connection)) {
      throw BagError(Unreadable("a message names connection " + std::to_string(m.connection) + ", which the bag never declares"));
    }
  }
}

void BagReader::WalkChunk(std::span<const std::uint8_t> records, std::uint32_t chunk, std::uint64_t chunk_at) {
  for (std::size_t at = 0; at < records.size();) {
    const std::string where = "the chunk at byte " + std::to_string(chunk_at) + ": its record at offset " + std::to_string(at);
    const std::size_t left = records.size() - at;
    if (left < 8) throw BagError(Unreadable(where + " is cut short"));
    const std::uint64_t header_size = ReadU32(records.data() + at);
    if (header_size + 8 > left) throw BagError(Unreadable(where + " states a header of " + std::to_string(header_size) + " bytes, past the chunk's end"));
    const std::size_t data_at = at + 8 + header_size;
    const std::uint64_t data_size = ReadU32(records.data() + at + 4 + header_size);
    if (data_size > records.size() - data_at) {
      throw BagError(Unreadable(where + " states " + std::to_string(data_size) + " bytes of data, past the chunk's end (" +
                                std::to_string(records.size() - data_at) + " left)"));
    }
    const auto [header, op] = RecordHeader(records.subspan(at + 4, header_size), where);
    const auto data = records.subspan(data_at, data_size);
    if (op == Op::kConnection) {
      AddConnection(header, data, where);
    } else if (op == Op::kMessageData) {
      AddMessage(header, chunk, data_at, static_cast<std::uint32_t>(data_size),
                 data.first(std::min<std::size_t>(data.size(), kPrefixBytes)), where);
    } else {
      throw BagError(Unreadable(where + " is neither a connection nor a message (op " + std::to_string(static_cast<int>(op)) + ")"));
    }
    at = data_at + data_size;
  }
}

void BagReader::AddConnection(const Fields& header, std::span<const std::uint8_t> data, const std::string& where) {
  const auto id = static_cast<std::uint32_t>(IntegerField(header, "conn", 4, Unreadable(where)));
  Fields fields;
  try {
    fields = ParseFields(data);
  } catch (const BagError& e) {
    throw BagError(Unreadable(where + " is a connection: " + e.what()));
  }
  Connection connection;
  connection.topic = header.count("topic") ? header.at("topic") : fields.count("topic") ? fields.at("topic") : "";
  connection.type = fields.count("type") ? fields.at("type") : "";
  connection.md5sum = fields.count("md5sum") ? fields.at("md5sum") : "";
  if (connection.topic.empty() || connection.type.empty()) {
    throw BagError(Unreadable(where + " is a connection without a topic or a type"));
  }
  const auto [it, added] = connections_.emplace(id, connection);
  if (!added && (it->second.topic != connection.topic || it->second.type != connection.type)) {
    throw BagError(Unreadable(where + " declares connection " + std::to_string(id) + " again, as another topic or type"));
  }
}

void BagReader::AddMessage(const Fields& header, std::uint32_t chunk, std::uint64_t offset, std::uint32_t size,
                           std::span<const std::uint8_t> prefix, const std::string& where) {
  MessageRef m;
  m.connection = static_cast<std::uint32_t>(IntegerField(header, "conn", 4, Unreadable(where)));
  const std::uint64_t time = IntegerField(header, "time", 8, Unreadable(where));
  m.time = {static_cast<std::uint32_t>(time), static_cast<std::uint32_t>(time >> 32)};
  if (m.time.nsec >= 1000000000u) throw BagError(Unreadable(where + " is a message whose time has a nanosecond field over a second"));
  m.chunk = chunk;
  m.offset = offset;
  m.size = size;
  const auto connection = connections_.find(m.connection);
  if (connection != connections_.end() && IsDecodedType(connection->second.type)) {
    m.prefix_kept = true;
    m.prefix_at = prefixes_.size();
    m.prefix_size = static_cast<std::uint32_t>(prefix.size());
    prefixes_.insert(prefixes_.end(), prefix.begin(), prefix.end());
  }
  messages_.push_back(m);
}

void BagReader::IndexTopics() {
  for (std::size_t i = 0; i < messages_.size(); ++i) topics_[connections_.at(messages_[i].connection).topic].push_back(i);
  for (auto& [topic, indices] : topics_) {
    std::stable_sort(indices.begin(), indices.end(),
                     [&](std::size_t a, std::size_t b) { return messages_[a].time < messages_[b].time; });
    std::uint32_t number = 0;
    for (const std::size_t i : indices) messages_[i].number = ++number;
  }
  for (const auto& [id, connection] : connections_) topics_.try_emplace(connection.topic);
}

std::vector<TopicSummary> BagReader::Topics() const {
  std::vector<TopicSummary> topics;
  for (const auto& [topic, indices] : topics_) {
    TopicSummary t;
    t.topic = topic;
    for (const auto& [id, connection] : connections_) {
      if (connection.topic == topic && t.type.empty()) t.type = connection.type;
    }
    t.messages = indices.size();
    if (!indices.empty()) {
      t.first_s = messages_[indices.front()].time.Seconds();
      t.last_s = messages_[indices.back()].time.Seconds();
    }
    topics.push_back(std::move(t));
  }
  return topics;
}

std::vector<const MessageRef*> BagReader::Messages(const std::string& topic) const {
  std::vector<const MessageRef*> list;
  const auto it = topics_.find(topic);
  if (it == topics_.end()) return list;
  for (const std::size_t i : it->second) list.push_back(&messages_[i]);
  return list;
}

const std::string& BagReader::TopicOf(const MessageRef& message) const { return connections_.at(message.connection).topic; }
const std::string& BagReader::TypeOf(const MessageRef& message) const { return connections_.at(message.connection).type; }

std::string BagReader::Describe(const MessageRef& message) const {
  return "topic " + TopicOf(message) + ", message " + std::to_string(message.number) + " (" + TypeOf(message) +
         " at bag time " + StampText(message.time) + ")";
}

std::shared_ptr<const std::vector<std::uint8_t>> BagReader::ChunkRecords(std::uint32_t chunk) const {
  const auto find = [&] {
    return std::find_if(cache_.begin(), cache_.end(), [&](const CachedChunk& c) { return c.chunk == chunk; });
  };
  std::unique_lock lock(cache_mutex_);
  for (;;) {
    const auto cached = find();
    if (cached == cache_.end()) break;
    if (cached->records) return cached->records;
    cache_ready_.wait(lock);  // another thread decompresses it
  }
  cache_.push_back({chunk, nullptr});  // claimed: the others wait for it
  lock.unlock();
  std::shared_ptr<const std::vector<std::uint8_t>> records;
  try {
    const Chunk& c = chunks_.at(chunk);
    records = std::make_shared<const std::vector<std::uint8_t>>(Decompress(c.compression, ReadAt(c.data_at, c.data_size), c.size));
  } catch (...) {
    lock.lock();
    cache_.erase(find());
    cache_ready_.notify_all();
    throw;
  }
  lock.lock();
  find()->records = records;
  for (auto it = cache_.begin(); cache_.size() > kCachedChunks && it != cache_.end();) {
    it = it->records ? cache_.erase(it) : std::next(it);  // the oldest first, never one being made
  }
  cache_ready_.notify_all();
  return records;
}

std::vector<std::uint8_t> BagReader::Read(const MessageRef& message) const {
  if (message.chunk == MessageRef::kNoChunk) return ReadAt(message.offset, message.size);
  const auto records = ChunkRecords(message.chunk);
  const auto begin = records->begin() + static_cast<std::ptrdiff_t>(message.offset);
  return {begin, begin + message.size};
}

template <typename Decode>
auto BagReader::DecodeMessage(const MessageRef& message, const char* wanted, bool prefix_will_do, Decode decode) const {
  const std::string& type = TypeOf(message);
  if (type != wanted) throw BagError(Describe(message) + ": holds " + type + ", not " + wanted);
  const MessageSchema* schema = FindMessageSchema(type);
  const std::string& md5 = connections_.at(message.connection).md5sum;
  if (schema && !md5.empty() && md5 != "*" && md5 != schema->md5sum) {
    throw BagError(Describe(message) + ": its md5sum " + md5 + " is not " + type + "'s, " + schema->md5sum +
                   " (another version of the message)");
  }
  const bool whole = message.prefix_size == message.size;
  if (message.prefix_kept && (prefix_will_do || whole)) {
    try {
      return decode(std::span<const std::uint8_t>(prefixes_.data() + message.prefix_at, message.prefix_size));
    } catch (const MessageError& e) {
      // A prefix may end inside a long field (a frame_id of KBs): then the whole message decides.
      if (whole) throw BagError(Describe(message) + ": " + e.what());
    }
  }
  try {
    const std::vector<std::uint8_t> bytes = Read(message);
    return decode(std::span<const std::uint8_t>(bytes));
  } catch (const MessageError& e) {
    throw BagError(Describe(message) + ": " + e.what());
  }
}

std::vector<std::vector<ImageRef>> BagReader::ImageRefs(const std::vector<std::string>& topics) const {
  std::vector<std::vector<ImageRef>> refs;
  for (const std::string& topic : topics) {
    std::vector<ImageRef>& list = refs.emplace_back();
    for (const MessageRef* m : Messages(topic)) {
      const ImageHeader h = DecodeMessage(*m, kImageType, true, DecodeImageHeader);
      const std::uint64_t needed = static_cast<std::uint64_t>(h.step) * h.height;
      if (h.data_bytes < needed || h.data_bytes > m->size) {
        throw BagError(Describe(*m) + ": its data hold " + std::to_string(h.data_bytes) + " bytes, but " +
                       std::to_string(h.height) + " rows of " + std::to_string(h.step) + " need " + std::to_string(needed) +
                       (h.data_bytes > m->size ? " and the message holds only " + std::to_string(m->size) : ""));
      }
      list.push_back({m, h.stamp, h.frame_id, h.encoding, h.width, h.height});
    }
  }
  return refs;
}

Image BagReader::ReadImage(const ImageRef& ref) const {
  return DecodeMessage(*ref.message, kImageType, false, DecodeImage);
}

CameraInfo BagReader::ReadCameraInfo(const MessageRef& message) const {
  return DecodeMessage(message, kCameraInfoType, false, DecodeCameraInfo);
}

Pose BagReader::ReadPose(const MessageRef& message) const {
  const std::string& type = TypeOf(message);
  if (!IsPoseType(type)) {
    throw BagError(Describe(message) + ": holds " + type + ", not a pose (" + kOdometryType + ", " + kPoseCovarianceType +
                   " or " + kPoseStampedType + ")");
  }
  return DecodeMessage(message, type.c_str(), false,
                       [&](std::span<const std::uint8_t> bytes) { return DecodePose(type, bytes); });
}

void BagReader::ForEachTransform(const std::string& topic,
                                 const std::function<void(const Transform&, const MessageRef&)>& visit) const {
  for (const MessageRef* m : Messages(topic)) {
    const std::string& type = TypeOf(*m);
    if (!IsTfType(type)) throw BagError(Describe(*m) + ": holds " + type + ", not " + kTfType);
    for (const Transform& t : DecodeMessage(*m, type.c_str(), false, DecodeTransforms)) visit(t, *m);
  }
}

}  // namespace roomslam::rosbag_io
