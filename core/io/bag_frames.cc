#include "core/io/internal/bag_frames.h"

#include <cmath>
#include <cstring>

#include "core/common/error.h"

namespace roomslam {
namespace {

template <typename T>
T ReadValue(const std::uint8_t* bytes, bool big_endian) {
  std::uint8_t copy[sizeof(T)];
  std::memcpy(copy, bytes, sizeof(T));
  if (big_endian) {
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(copy[i], copy[sizeof(T) - 1 - i]);
  }
  T value;
  std::memcpy(&value, copy, sizeof(T));
  return value;
}

// Before anything is allocated for the image: its rows fit its step, and its data hold its rows.
void CheckSize(const rosbag_io::Image& image, std::uint32_t bytes_per_pixel, const std::string& where) {
  if (image.width == 0 || image.height == 0 ||
      std::uint64_t{image.width} * image.height > static_cast<std::uint64_t>(kMaxImagePixels)) {
    throw InputError(where, 0, "an image of " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                                   " pixels (at least one, at most " + std::to_string(kMaxImagePixels) + ")");
  }
  if (static_cast<std::uint64_t>(image.step) < std::uint64_t{image.width} * bytes_per_pixel ||
      image.data.size() < static_cast<std::size_t>(image.step) * image.height) {
    throw InputError(where, 0, "image stamped " + std::to_string(image.stamp.Seconds()) + " holds " +
                                   std::to_string(image.data.size()) + " bytes, too few for " +
                                   std::to_string(image.width) + "x" + std::to_string(image.height) + " " +
                                   image.encoding);
  }
}

struct ColorLayout {
  const char* name;
  std::uint32_t channels;
  int r, g, b;
};
constexpr ColorLayout kColorLayouts[] = {{"rgb8", 3, 0, 1, 2}, {"bgr8", 3, 2, 1, 0}, {"rgba8", 4, 0, 1, 2},
                                         {"bgra8", 4, 2, 1, 0}, {"mono8", 1, 0, 0, 0}};

const ColorLayout* FindColorLayout(const std::string& encoding) {
  for (const ColorLayout& l : kColorLayouts) {
    if (encoding == l.name) return &l;
  }
  return nullptr;
}

}  // namespace

bool IsReadableDepthEncoding(const std::string& encoding) { return encoding == "32FC1" || encoding == "16UC1"; }

bool IsReadableColorEncoding(const std::string& encoding) { return FindColorLayout(encoding) != nullptr; }

DepthImage DecodeDepth(const rosbag_io::Image& image, double depth_factor, const std::string& where) {
  if (!IsReadableDepthEncoding(image.encoding)) {
    throw InputError(where, 0, "depth encoding '" + image.encoding + "' is not one roomslam reads (32FC1, 16UC1)");
  }
  CheckSize(image, image.encoding == "32FC1" ? 4 : 2, where);
  DepthImage depth;
  depth.width = static_cast<int>(image.width);
  depth.height = static_cast<int>(image.height);
  depth.pixels.assign(static_cast<std::size_t>(depth.width) * depth.height, 0);
  if (image.encoding == "32FC1") {
    for (int v = 0; v < depth.height; ++v) {
      const std::uint8_t* row = image.data.data() + static_cast<std::size_t>(v) * image.step;
      for (int u = 0; u < depth.width; ++u) {
        const double z = ReadValue<float>(row + 4 * u, image.big_endian) * depth_factor;
        // NaN, zero, negative and beyond 16 bits are no reading.
        if (std::isfinite(z) && z >= 0.5 && z < 65535.0) {
          depth.pixels[static_cast<std::size_t>(v) * depth.width + u] = static_cast<std::uint16_t>(std::lround(z));
        }
      }
    }
  } else {
    const double scale = depth_factor / 1000.0;  // the values are millimetres
    for (int v = 0; v < depth.height; ++v) {
      const std::uint8_t* row = image.data.data() + static_cast<std::size_t>(v) * image.step;
      for (int u = 0; u < depth.width; ++u) {
        const double z = ReadValue<std::uint16_t>(row + 2 * u, image.big_endian) * scale;
        if (z < 65535.0) depth.pixels[static_cast<std::size_t>(v) * depth.width + u] = static_cast<std::uint16_t>(std::lround(z));
      }
    }
  }
  return depth;
}

ColorImage DecodeColor(const rosbag_io::Image& image, const std::string& where) {
  const ColorLayout* layout = FindColorLayout(image.encoding);
  if (layout == nullptr) {
    throw InputError(where, 0, "colour encoding '" + image.encoding +
                                   "' is not one roomslam reads (rgb8, bgr8, rgba8, bgra8, mono8)");
  }
  CheckSize(image, layout->channels, where);
  ColorImage color;
  color.width = static_cast<int>(image.width);
  color.height = static_cast<int>(image.height);
  color.rgb.resize(static_cast<std::size_t>(color.width) * color.height * 3);
  for (int v = 0; v < color.height; ++v) {
    const std::uint8_t* row = image.data.data() + static_cast<std::size_t>(v) * image.step;
    for (int u = 0; u < color.width; ++u) {
      const std::uint8_t* pixel = row + layout->channels * u;
      std::uint8_t* out = &color.rgb[(static_cast<std::size_t>(v) * color.width + u) * 3];
      out[0] = pixel[layout->r], out[1] = pixel[layout->g], out[2] = pixel[layout->b];
    }
  }
  return color;
}

BagFrames::BagFrames(std::shared_ptr<const rosbag_io::BagReader> reader, std::string path, double depth_factor)
    : reader_(std::move(reader)), path_(std::move(path)), depth_factor_(depth_factor) {}

void BagFrames::AddFrame(const rosbag_io::ImageRef& rgb, const rosbag_io::ImageRef& depth) {
  rgb_.push_back(rgb);
  depth_.push_back(depth);
}

DepthImage BagFrames::ReadDepth(int frame) const {
  const rosbag_io::ImageRef& ref = depth_.at(static_cast<std::size_t>(frame));
  try {
    return DecodeDepth(reader_->ReadImage(ref), depth_factor_, path_ + ": " + reader_->Describe(*ref.message));
  } catch (const rosbag_io::BagError& e) {
    throw InputError(path_, 0, e.what());
  }
}

ColorImage BagFrames::ReadColor(int frame) const {
  const rosbag_io::ImageRef& ref = rgb_.at(static_cast<std::size_t>(frame));
  try {
    return DecodeColor(reader_->ReadImage(ref), path_ + ": " + reader_->Describe(*ref.message));
  } catch (const rosbag_io::BagError& e) {
    throw InputError(path_, 0, e.what());
  }
}

}  // namespace roomslam
