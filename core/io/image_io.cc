#include <cstring>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/input_file.h"
#include "core/io/image.h"

namespace roomslam {
namespace {

std::string Describe(const cv::Mat& image) {
  const int depth = image.depth();
  const char* bits = depth == CV_8U    ? "8-bit"
                     : depth == CV_16U ? "16-bit"
                     : depth == CV_16S ? "16-bit signed"
                     : depth == CV_32F ? "32-bit float"
                                       : "other";
  return std::string(bits) + " with " + std::to_string(image.channels()) + " channel(s)";
}

std::uint32_t BigEndian(const unsigned char* bytes, int count) {
  std::uint32_t value = 0;
  for (int i = 0; i < count; ++i) value = (value << 8) | bytes[i];
  return value;
}

// The width and height a PNG or JPEG header declares, or nothing for another format or a header
// too short to say.
std::optional<std::pair<std::uint32_t, std::uint32_t>> DeclaredSize(const std::vector<unsigned char>& file) {
  const std::size_t n = file.size();
  const unsigned char* head = file.data();
  if (n >= 24 && std::memcmp(head, "\x89PNG\r\n\x1a\n", 8) == 0) {
    return std::pair{BigEndian(head + 16, 4), BigEndian(head + 20, 4)};  // IHDR comes first
  }
  if (n < 4 || head[0] != 0xFF || head[1] != 0xD8) return std::nullopt;
  // JPEG: walk the marker segments to the first start-of-frame (SOF0 to SOF15 but DHT, JPG, DAC).
  std::size_t at = 2;
  for (int segments = 0; segments < 1000; ++segments) {
    if (at + 4 > n || head[at] != 0xFF) return std::nullopt;
    const int type = head[at + 1];
    const std::uint32_t length = BigEndian(head + at + 2, 2);
    if (type >= 0xC0 && type <= 0xCF && type != 0xC4 && type != 0xC8 && type != 0xCC) {
      if (at + 9 > n) return std::nullopt;
      return std::pair{BigEndian(head + at + 7, 2), BigEndian(head + at + 5, 2)};
    }
    if (length < 2) return std::nullopt;
    at += 2 + length;
  }
  return std::nullopt;
}

// Larger than any image of kMaxImagePixels pixels needs, PNG's worst case included.
constexpr std::uintmax_t kMaxImageFileBytes = std::uintmax_t{1} << 28;

// An image file read into memory and checked before decoding: only PNG and JPEG reach a decoder,
// and only once their header's size is within the limit (OpenCV would otherwise try every format
// it knows on whatever the file holds, and allocate what a crafted header asks for). The bytes
// are in a buffer kept per thread, reused from frame to frame.
struct ImageFile {
  const std::vector<unsigned char>& bytes;
  int width, height;
};

ImageFile ReadImageFile(const std::filesystem::path& path) {
  InputFile file(path, kMaxImageFileBytes);
  thread_local std::vector<unsigned char> bytes;
  bytes.resize(static_cast<std::size_t>(file.size()));
  std::size_t read = 0;
  while (read < bytes.size()) {
    const std::size_t n = file.Read(reinterpret_cast<char*>(bytes.data()) + read, bytes.size() - read);
    if (n == 0) throw InputError(path.string(), 0, "cannot read the image file: it was cut short while read");
    read += n;
  }
  const auto size = DeclaredSize(bytes);
  if (!size) throw InputError(path.string(), 0, "not a PNG or JPEG image (or its header is cut short)");
  const auto [width, height] = *size;
  if (static_cast<std::uint64_t>(width) * height > static_cast<std::uint64_t>(kMaxImagePixels)) {
    throw InputError(path.string(), 0,
                     "the image is " + std::to_string(width) + "x" + std::to_string(height) +
                         " pixels, more than the " + std::to_string(kMaxImagePixels) +
                         " an input image may have; not decoded");
  }
  return {bytes, static_cast<int>(width), static_cast<int>(height)};
}

// Decodes into a fresh image, never into a reused one: cv::imdecode leaves its destination as it
// was when the decoder rejects the file's header (libpng's IHDR checks, say), so a buffer kept from
// the frame before would come back holding that frame's pixels as if they were this file's.
cv::Mat Decode(const std::filesystem::path& path, const ImageFile& file) {
  cv::Mat decoded;
  try {
    const cv::Mat encoded(1, static_cast<int>(file.bytes.size()), CV_8U, const_cast<unsigned char*>(file.bytes.data()));
    decoded = cv::imdecode(encoded, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& error) {
    throw InputError(path.string(), 0, std::string("cannot decode image: ") + error.what());
  }
  if (decoded.empty()) {
    throw InputError(path.string(), 0, "cannot decode image (truncated, corrupt or not an image)");
  }
  if (decoded.cols != file.width || decoded.rows != file.height) {
    throw InputError(path.string(), 0,
                     "decodes to " + std::to_string(decoded.cols) + "x" + std::to_string(decoded.rows) +
                         " pixels, but its header declares " + std::to_string(file.width) + "x" +
                         std::to_string(file.height));
  }
  return decoded;
}

// `strategy`: zlib's, with OpenCV's fast defaults otherwise (the SUB filter, level 1). Measured
// on 640x480 frames of a simulated sequence (tests' round trip, same pixels): for colour, Z_FILTERED
// encodes in 2.1 ms against 2.4 ms with OpenCV's Z_RLE, decodes in 1.5 ms against 3.2 ms, 25 %
// smaller; for 16-bit depth, whose noise leaves little to match, Huffman coding alone encodes in
// 6.1 ms against 7.8 ms, decodes alike, 5 % larger.
void WritePng(const std::filesystem::path& path, const cv::Mat& image, int strategy) {
  AtomicFile file(path);
  if (!cv::imwrite(file.temp_path().string(), image, {cv::IMWRITE_PNG_STRATEGY, strategy})) {
    throw std::runtime_error("could not write " + path.string());
  }
  file.Commit();
}

}  // namespace

void ReadDepthPng(const std::filesystem::path& path, DepthImage* depth) {
  const cv::Mat image = Decode(path, ReadImageFile(path));
  if (image.depth() != CV_16U || image.channels() != 1) {
    throw InputError(path.string(), 0,
                     "a depth image must be 16-bit single-channel, this one is " + Describe(image));
  }
  depth->width = image.cols;
  depth->height = image.rows;
  depth->pixels.resize(static_cast<std::size_t>(image.total()));
  cv::Mat pixels(image.rows, image.cols, CV_16UC1, depth->pixels.data());
  image.copyTo(pixels);  // same size and type: into the caller's buffer
}

DepthImage ReadDepthPng(const std::filesystem::path& path) {
  DepthImage depth;
  ReadDepthPng(path, &depth);
  return depth;
}

void ReadColorImage(const std::filesystem::path& path, ColorImage* color) {
  const cv::Mat image = Decode(path, ReadImageFile(path));  // BGR
  if (image.depth() != CV_8U) {
    throw InputError(path.string(), 0,
                     "a colour image must be 8-bit, this one is " + Describe(image));
  }
  color->width = image.cols;
  color->height = image.rows;
  color->rgb.resize(image.total() * 3);
  cv::Mat rgb(image.rows, image.cols, CV_8UC3, color->rgb.data());  // converted straight into it
  switch (image.channels()) {
    case 1: cv::cvtColor(image, rgb, cv::COLOR_GRAY2RGB); break;
    case 3: cv::cvtColor(image, rgb, cv::COLOR_BGR2RGB); break;
    case 4: cv::cvtColor(image, rgb, cv::COLOR_BGRA2RGB); break;
    default:
      throw InputError(path.string(), 0, "unsupported colour image: " + Describe(image));
  }
}

ColorImage ReadColorImage(const std::filesystem::path& path) {
  ColorImage color;
  ReadColorImage(path, &color);
  return color;
}

void WriteDepthPng(const std::filesystem::path& path, const DepthImage& image) {
  const cv::Mat mat(image.height, image.width, CV_16UC1,
                    const_cast<std::uint16_t*>(image.pixels.data()));
  WritePng(path, mat, cv::IMWRITE_PNG_STRATEGY_HUFFMAN_ONLY);
}

void WriteColorPng(const std::filesystem::path& path, const ColorImage& image) {
  const cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  WritePng(path, bgr, cv::IMWRITE_PNG_STRATEGY_FILTERED);
}

}  // namespace roomslam
