#include "core/io/rosbag/bag_writer.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/io/rosbag/ros_schemas.h"

namespace roomslam::rosbag_io {
namespace {

// rosbag's default chunk threshold.
constexpr std::size_t kChunkBytes = 768 * 1024;
// The bag header record is padded to this many bytes, so that it can be written again in place.
constexpr std::size_t kBagHeaderBytes = 4096;

std::string TimeBytes(const Stamp& s) { return U32Bytes(s.sec) + U32Bytes(s.nsec); }

std::string Record(const std::vector<std::pair<std::string, std::string>>& header, const std::string& data) {
  const std::string fields = FieldsBytes(header);
  return U32Bytes(static_cast<std::uint32_t>(fields.size())) + fields + U32Bytes(static_cast<std::uint32_t>(data.size())) + data;
}

std::string OpField(Op op) { return std::string(1, static_cast<char>(op)); }

std::string BagHeader(std::uint64_t index_at, std::uint32_t connections, std::uint32_t chunks) {
  const std::string fields = FieldsBytes({{"op", OpField(Op::kBagHeader)},
                                          {"index_pos", U64Bytes(index_at)},
                                          {"conn_count", U32Bytes(connections)},
                                          {"chunk_count", U32Bytes(chunks)}});
  const std::size_t padding = kBagHeaderBytes - 4 - fields.size() - 4;
  return U32Bytes(static_cast<std::uint32_t>(fields.size())) + fields + U32Bytes(static_cast<std::uint32_t>(padding)) +
         std::string(padding, ' ');
}

}  // namespace

BagWriter::BagWriter(const std::string& path, Compression compression) : compression_(compression) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw BagError(std::string("cannot create the file: ") + std::strerror(errno));
  Append(std::string(kBagMagic) + BagHeader(0, 0, 0));
}

BagWriter::~BagWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void BagWriter::Append(const std::string& bytes) {
  for (std::size_t done = 0; done < bytes.size();) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw BagError(std::string("cannot write: ") + std::strerror(n < 0 ? errno : ENOSPC));
    done += static_cast<std::size_t>(n);
  }
  position_ += bytes.size();
}

std::string BagWriter::ConnectionRecord(const Connection& c) const {
  const MessageSchema* schema = FindMessageSchema(c.type);
  const std::string data = FieldsBytes({{"topic", c.topic},
                                        {"type", c.type},
                                        {"md5sum", schema ? schema->md5sum : "*"},
                                        {"message_definition", schema ? schema->definition : ""},
                                        {"callerid", "/roomslam"},
                                        {"latching", "0"}});
  return Record({{"op", OpField(Op::kConnection)}, {"conn", U32Bytes(c.id)}, {"topic", c.topic}}, data);
}

void BagWriter::Write(const std::string& topic, const std::string& type, const Stamp& time,
                      const std::vector<std::uint8_t>& bytes) {
  auto it = connections_.find(topic);
  if (it == connections_.end()) {
    it = connections_.emplace(topic, Connection{static_cast<std::uint32_t>(connections_.size()), topic, type}).first;
    const std::string record = ConnectionRecord(it->second);
    chunk_.insert(chunk_.end(), record.begin(), record.end());
  }
  if (chunk_index_.empty()) chunk_start_ = chunk_end_ = time;
  if (time < chunk_start_) chunk_start_ = time;
  if (chunk_end_ < time) chunk_end_ = time;
  chunk_index_[it->second.id].emplace_back(time, static_cast<std::uint32_t>(chunk_.size()));
  const std::string fields =
      FieldsBytes({{"op", OpField(Op::kMessageData)}, {"conn", U32Bytes(it->second.id)}, {"time", TimeBytes(time)}});
  const std::string head = U32Bytes(static_cast<std::uint32_t>(fields.size())) + fields +
                           U32Bytes(static_cast<std::uint32_t>(bytes.size()));
  chunk_.insert(chunk_.end(), head.begin(), head.end());
  chunk_.insert(chunk_.end(), bytes.begin(), bytes.end());
  if (chunk_.size() >= kChunkBytes) FlushChunk();
}

void BagWriter::FlushChunk() {
  if (chunk_index_.empty()) return;
  ChunkInfo info{position_, chunk_start_, chunk_end_, {}};
  const std::vector<std::uint8_t> data = Compress(compression_, chunk_);
  Append(Record({{"op", OpField(Op::kChunk)},
                 {"compression", CompressionName(compression_)},
                 {"size", U32Bytes(static_cast<std::uint32_t>(chunk_.size()))}},
                std::string(data.begin(), data.end())));
  for (const auto& [connection, entries] : chunk_index_) {
    std::string index;
    for (const auto& [time, offset] : entries) index += TimeBytes(time) + U32Bytes(offset);
    Append(Record({{"op", OpField(Op::kIndexData)},
                   {"ver", U32Bytes(1)},
                   {"conn", U32Bytes(connection)},
                   {"count", U32Bytes(static_cast<std::uint32_t>(entries.size()))}},
                  index));
    info.counts[connection] = static_cast<std::uint32_t>(entries.size());
  }
  chunk_infos_.push_back(std::move(info));
  chunk_.clear();
  chunk_index_.clear();
}

void BagWriter::WriteImage(const std::string& topic, const Image& image) {
  Write(topic, kImageType, image.stamp, EncodeImage(image));
}

void BagWriter::WriteCameraInfo(const std::string& topic, const CameraInfo& info) {
  Write(topic, kCameraInfoType, info.stamp, EncodeCameraInfo(info));
}

void BagWriter::WriteOdometry(const std::string& topic, const Pose& pose) {
  Write(topic, kOdometryType, pose.stamp, EncodeOdometry(pose));
}

void BagWriter::WriteTransforms(const std::string& topic, const std::vector<Transform>& transforms,
                                const std::string& type_name) {
  if (transforms.empty()) return;
  Write(topic, type_name, transforms.front().stamp, EncodeTransforms(transforms));
}

void BagWriter::Close() {
  if (closed_) return;
  FlushChunk();
  const std::uint64_t index_at = position_;
  for (const auto& [topic, connection] : connections_) Append(ConnectionRecord(connection));
  for (const ChunkInfo& info : chunk_infos_) {
    std::string counts;
    for (const auto& [connection, count] : info.counts) counts += U32Bytes(connection) + U32Bytes(count);
    Append(Record({{"op", OpField(Op::kChunkInfo)},
                   {"ver", U32Bytes(1)},
                   {"chunk_pos", U64Bytes(info.position)},
                   {"start_time", TimeBytes(info.start)},
                   {"end_time", TimeBytes(info.end)},
                   {"count", U32Bytes(static_cast<std::uint32_t>(info.counts.size()))}},
                  counts));
  }
  const std::string header = BagHeader(index_at, static_cast<std::uint32_t>(connections_.size()),
                                       static_cast<std::uint32_t>(chunk_infos_.size()));
  if (::pwrite(fd_, header.data(), header.size(), static_cast<off_t>(kBagMagic.size())) != static_cast<ssize_t>(header.size()) ||
      ::close(fd_) != 0) {
    const int error = errno;
    fd_ = -1;
    throw BagError(std::string("cannot write: ") + std::strerror(error));
  }
  fd_ = -1;
  closed_ = true;
}

}  // namespace roomslam::rosbag_io
