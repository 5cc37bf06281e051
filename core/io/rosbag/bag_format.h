#pragma once

// What the ROS1 bag reader and writer share of the bag format, version 2.0
// (wiki.ros.org/Bags/Format/2.0): a file is "#ROSBAG V2.0\n" and then records, each a header of
// fields (a 4-byte length, then name=value) and a block of data, both after their 4-byte
// lengths; chunks hold connection and message records, compressed with bz2 or lz4 or not at all.

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/rosbag/ros_types.h"

namespace roomslam::rosbag_io {

// A file that is not a bag, or a bag that cannot be read or written; what() says why.
class BagError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr std::string_view kBagMagic = "#ROSBAG V2.0\n";

enum class Op : std::uint8_t {
  kMessageData = 0x02,
  kBagHeader = 0x03,
  kIndexData = 0x04,
  kChunk = 0x05,
  kChunkInfo = 0x06,
  kConnection = 0x07,
};

std::optional<Compression> CompressionNamed(std::string_view name);
std::string CompressionName(Compression compression);

// A chunk's records, compressed; and back, into exactly `size` bytes (anything else is a
// BagError: a chunk must hold what its header says).
std::vector<std::uint8_t> Compress(Compression compression, std::span<const std::uint8_t> records);
std::vector<std::uint8_t> Decompress(Compression compression, std::span<const std::uint8_t> data, std::size_t size);

// A record header's (or a connection's) fields by name. Parsing throws BagError for a field longer
// than what holds it, or one with no '='.
using Fields = std::map<std::string, std::string, std::less<>>;
Fields ParseFields(std::span<const std::uint8_t> bytes);
std::string FieldsBytes(const std::vector<std::pair<std::string, std::string>>& fields);

// Little-endian integers of a field's value (a 4-byte conn, an 8-byte position, a time).
std::string U32Bytes(std::uint32_t value);
std::string U64Bytes(std::uint64_t value);
std::uint32_t ReadU32(const std::uint8_t* bytes);
std::uint64_t ReadU64(const std::uint8_t* bytes);
// The field `name` as an integer of `bytes` bytes (4 or 8); throws BagError naming `record` when
// it is missing or of another length.
std::uint64_t IntegerField(const Fields& fields, std::string_view name, std::size_t bytes, const std::string& record);

// The most a chunk may hold uncompressed, and a record's header: far above what a bag writer
// makes (rosbag's chunks are 768 KB; a header is a few hundred bytes, a connection's message
// definition some KB), and what keeps a damaged length from asking for gigabytes.
inline constexpr std::uint64_t kMaxChunkBytes = 256u << 20;
inline constexpr std::uint64_t kMaxHeaderBytes = 16u << 20;

}  // namespace roomslam::rosbag_io
