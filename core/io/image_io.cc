#include <cstring>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <stdexcept>
#include <string>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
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
std::optional<std::pair<std::uint32_t, std::uint32_t>> DeclaredSize(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char head[24] = {};
  in.read(reinterpret_cast<char*>(head), sizeof(head));
  if (in.gcount() == sizeof(head) && std::memcmp(head, "\x89PNG\r\n\x1a\n", 8) == 0) {
    return std::pair{BigEndian(head + 16, 4), BigEndian(head + 20, 4)};  // IHDR comes first
  }
  if (in.gcount() < 4 || head[0] != 0xFF || head[1] != 0xD8) return std::nullopt;
  // JPEG: walk the marker segments to the first start-of-frame (SOF0 to SOF15 but DHT, JPG, DAC).
  in.clear();
  in.seekg(2);
  for (int segments = 0; segments < 1000; ++segments) {
    unsigned char marker[4];
    if (!in.read(reinterpret_cast<char*>(marker), 4) || marker[0] != 0xFF) return std::nullopt;
    const int type = marker[1];
    const std::uint32_t length = BigEndian(marker + 2, 2);
    if (type >= 0xC0 && type <= 0xCF && type != 0xC4 && type != 0xC8 && type != 0xCC) {
      unsigned char frame[5];
      if (!in.read(reinterpret_cast<char*>(frame), 5)) return std::nullopt;
      return std::pair{BigEndian(frame + 3, 2), BigEndian(frame + 1, 2)};
    }
    if (length < 2) return std::nullopt;
    in.seekg(length - 2, std::ios::cur);
  }
  return std::nullopt;
}

cv::Mat Decode(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path)) throw InputError(path.string(), 0, "no such file");
  // Only PNG and JPEG reach a decoder, and only once their header's size is within the limit:
  // OpenCV would otherwise try every format it knows on whatever the file holds.
  const auto size = DeclaredSize(path);
  if (!size) throw InputError(path.string(), 0, "not a PNG or JPEG image (or its header is cut short)");
  {
    const auto [width, height] = *size;
    if (static_cast<std::uint64_t>(width) * height > static_cast<std::uint64_t>(kMaxImagePixels)) {
      throw InputError(path.string(), 0,
                       "the image is " + std::to_string(width) + "x" + std::to_string(height) +
                           " pixels, more than the " + std::to_string(kMaxImagePixels) +
                           " an input image may have; not decoded");
    }
  }
  cv::Mat image;
  try {
    image = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& error) {
    throw InputError(path.string(), 0, std::string("cannot decode image: ") + error.what());
  }
  if (image.empty()) {
    throw InputError(path.string(), 0, "cannot decode image (truncated, corrupt or not an image)");
  }
  return image;
}

void WritePng(const std::filesystem::path& path, const cv::Mat& image) {
  AtomicFile file(path);
  if (!cv::imwrite(file.temp_path().string(), image)) {
    throw std::runtime_error("could not write " + path.string());
  }
  file.Commit();
}

}  // namespace

DepthImage ReadDepthPng(const std::filesystem::path& path) {
  const cv::Mat image = Decode(path);
  if (image.depth() != CV_16U || image.channels() != 1) {
    throw InputError(path.string(), 0,
                     "a depth image must be 16-bit single-channel, this one is " + Describe(image));
  }
  DepthImage depth;
  depth.width = image.cols;
  depth.height = image.rows;
  depth.pixels.resize(static_cast<std::size_t>(image.total()));
  for (int v = 0; v < image.rows; ++v) {
    const auto* row = image.ptr<std::uint16_t>(v);
    std::copy(row, row + image.cols, depth.pixels.begin() + static_cast<std::ptrdiff_t>(v) * image.cols);
  }
  return depth;
}

ColorImage ReadColorImage(const std::filesystem::path& path) {
  cv::Mat image = Decode(path);
  if (image.depth() != CV_8U) {
    throw InputError(path.string(), 0,
                     "a colour image must be 8-bit, this one is " + Describe(image));
  }
  cv::Mat rgb;
  switch (image.channels()) {
    case 1: cv::cvtColor(image, rgb, cv::COLOR_GRAY2RGB); break;
    case 3: cv::cvtColor(image, rgb, cv::COLOR_BGR2RGB); break;
    case 4: cv::cvtColor(image, rgb, cv::COLOR_BGRA2RGB); break;
    default:
      throw InputError(path.string(), 0, "unsupported colour image: " + Describe(image));
  }
  ColorImage color;
  color.width = rgb.cols;
  color.height = rgb.rows;
  color.rgb.assign(rgb.data, rgb.data + rgb.total() * 3);
  return color;
}

void WriteDepthPng(const std::filesystem::path& path, const DepthImage& image) {
  const cv::Mat mat(image.height, image.width, CV_16UC1,
                    const_cast<std::uint16_t*>(image.pixels.data()));
  WritePng(path, mat);
}

void WriteColorPng(const std::filesystem::path& path, const ColorImage& image) {
  const cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  WritePng(path, bgr);
}

}  // namespace roomslam
