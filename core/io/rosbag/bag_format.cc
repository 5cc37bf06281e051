#include "core/io/rosbag/bag_format.h"

#include <bzlib.h>
#include <lz4frame.h>

#include <memory>

namespace roomslam::rosbag_io {

std::optional<Compression> CompressionNamed(std::string_view name) {
  if (name == "none") return Compression::kNone;
  if (name == "bz2") return Compression::kBz2;
  if (name == "lz4") return Compression::kLz4;
  return std::nullopt;
}

std::string CompressionName(Compression compression) {
  switch (compression) {
    case Compression::kNone: return "none";
    case Compression::kBz2: return "bz2";
    case Compression::kLz4: return "lz4";
  }
  return "?";
}

std::vector<std::uint8_t> Compress(Compression compression, std::span<const std::uint8_t> records) {
  if (compression == Compression::kNone) return {records.begin(), records.end()};
  if (compression == Compression::kBz2) {
    // bzip2's worst case: 1 % and 600 bytes more than the input.
    unsigned int size = static_cast<unsigned int>(records.size() + records.size() / 100 + 601);
    std::vector<std::uint8_t> out(size);
    const int status = BZ2_bzBuffToBuffCompress(reinterpret_cast<char*>(out.data()), &size,
                                                const_cast<char*>(reinterpret_cast<const char*>(records.data())),
                                                static_cast<unsigned int>(records.size()), 9, 0, 30);
    if (status != BZ_OK) throw BagError("bz2 compression failed (" + std::to_string(status) + ")");
    out.resize(size);
    return out;
  }
  // The LZ4 frame format, as rosbag's roslz4 writes it: independent blocks, a content checksum.
  LZ4F_preferences_t preferences = LZ4F_INIT_PREFERENCES;
  preferences.frameInfo.blockMode = LZ4F_blockIndependent;
  preferences.frameInfo.blockSizeID = LZ4F_max1MB;
  preferences.frameInfo.contentChecksumFlag = LZ4F_contentChecksumEnabled;
  std::vector<std::uint8_t> out(LZ4F_compressFrameBound(records.size(), &preferences));
  const std::size_t size = LZ4F_compressFrame(out.data(), out.size(), records.data(), records.size(), &preferences);
  if (LZ4F_isError(size)) throw BagError(std::string("lz4 compression failed: ") + LZ4F_getErrorName(size));
  out.resize(size);
  return out;
}

std::vector<std::uint8_t> Decompress(Compression compression, std::span<const std::uint8_t> data, std::size_t size) {
  const auto wrong_size = [&](std::size_t got) {
    return BagError("its " + CompressionName(compression) + " data hold " + std::to_string(got) +
                    " bytes, not the " + std::to_string(size) + " its header states");
  };
  if (compression == Compression::kNone) {
    if (data.size() != size) throw wrong_size(data.size());
    return {data.begin(), data.end()};
  }
  std::vector<std::uint8_t> out(size);
  if (compression == Compression::kBz2) {
    unsigned int got = static_cast<unsigned int>(size);
    const int status = BZ2_bzBuffToBuffDecompress(reinterpret_cast<char*>(out.data()), &got,
                                                  const_cast<char*>(reinterpret_cast<const char*>(data.data())),
                                                  static_cast<unsigned int>(data.size()), 0, 0);
    if (status == BZ_OUTBUFF_FULL) throw BagError("its bz2 data hold more than the " + std::to_string(size) + " bytes its header states");
    if (status != BZ_OK) throw BagError("its bz2 data do not decompress (" + std::to_string(status) + ")");
    if (got != size) throw wrong_size(got);
    return out;
  }
  LZ4F_dctx* context = nullptr;
  if (LZ4F_isError(LZ4F_createDecompressionContext(&context, LZ4F_VERSION))) throw BagError("lz4: no memory");
  const std::unique_ptr<LZ4F_dctx, decltype(&LZ4F_freeDecompressionContext)> owned(context, LZ4F_freeDecompressionContext);
  std::size_t in_at = 0, out_at = 0;
  for (;;) {
    std::size_t in_size = data.size() - in_at, out_size = size - out_at;
    const std::size_t hint = LZ4F_decompress(context, out.data() + out_at, &out_size, data.data() + in_at, &in_size, nullptr);
    if (LZ4F_isError(hint)) throw BagError(std::string("its lz4 data do not decompress: ") + LZ4F_getErrorName(hint));
    in_at += in_size;
    out_at += out_size;
    if (hint == 0) break;  // the frame ended
    if (in_size == 0 && out_size == 0) {
      throw out_at == size ? BagError("its lz4 data hold more than the " + std::to_string(size) + " bytes its header states")
                           : BagError("its lz4 data are cut short");
    }
  }
  if (out_at != size) throw wrong_size(out_at);
  return out;
}

std::uint32_t ReadU32(const std::uint8_t* b) {
  return std::uint32_t{b[0]} | std::uint32_t{b[1]} << 8 | std::uint32_t{b[2]} << 16 | std::uint32_t{b[3]} << 24;
}

std::uint64_t ReadU64(const std::uint8_t* b) { return std::uint64_t{ReadU32(b)} | std::uint64_t{ReadU32(b + 4)} << 32; }

std::string U32Bytes(std::uint32_t value) {
  std::string bytes(4, '\0');
  for (int i = 0; i < 4; ++i) bytes[i] = static_cast<char>(value >> (8 * i));
  return bytes;
}

std::string U64Bytes(std::uint64_t value) {
  return U32Bytes(static_cast<std::uint32_t>(value)) + U32Bytes(static_cast<std::uint32_t>(value >> 32));
}

Fields ParseFields(std::span<const std::uint8_t> bytes) {
  Fields fields;
  for (std::size_t at = 0; at < bytes.size();) {
    if (bytes.size() - at < 4) throw BagError("a field's length is cut short");
    const std::uint64_t length = ReadU32(bytes.data() + at);
    if (length > bytes.size() - at - 4) throw BagError("a field of " + std::to_string(length) + " bytes runs past what holds it");
    const std::string_view field(reinterpret_cast<const char*>(bytes.data() + at + 4), length);
    const std::size_t equals = field.find('=');
    if (equals == std::string_view::npos) throw BagError("a field has no '='");
    fields.emplace(std::string(field.substr(0, equals)), std::string(field.substr(equals + 1)));
    at += 4 + length;
  }
  return fields;
}

std::string FieldsBytes(const std::vector<std::pair<std::string, std::string>>& fields) {
  std::string bytes;
  for (const auto& [name, value] : fields) {
    bytes += U32Bytes(static_cast<std::uint32_t>(name.size() + 1 + value.size())) + name + "=" + value;
  }
  return bytes;
}

std::uint64_t IntegerField(const Fields& fields, std::string_view name, std::size_t bytes, const std::string& record) {
  const auto it = fields.find(name);
  if (it == fields.end()) throw BagError(record + " has no field '" + std::string(name) + "'");
  if (it->second.size() != bytes) {
    throw BagError(record + ": its field '" + std::string(name) + "' has " + std::to_string(it->second.size()) +
                   " bytes, not " + std::to_string(bytes));
  }
  const auto* b = reinterpret_cast<const std::uint8_t*>(it->second.data());
  return bytes == 8 ? ReadU64(b) : bytes == 4 ? ReadU32(b) : b[0];
}

}  // namespace roomslam::rosbag_io
