#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace roomslam {

// Images as plain buffers, row-major, so that public headers need no OpenCV.
struct DepthImage {
  int width = 0, height = 0;
  std::vector<std::uint16_t> pixels;  // raw sensor units; 0 = no reading
  std::uint16_t at(int u, int v) const { return pixels[static_cast<std::size_t>(v) * width + u]; }
};

struct ColorImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // 3 bytes per pixel, R G B
};

// The most pixels an input image may have (4096 x 4096, 50 times a Kinect's), checked from the
// file's header before it is decoded, so that a crafted header cannot make the decoder allocate
// gigabytes.
inline constexpr std::int64_t kMaxImagePixels = std::int64_t{1} << 24;

// Reading checks what the sequence format requires and throws InputError naming the file:
// a file that is not a PNG or JPEG image or does not decode (missing, truncated), one above
// kMaxImagePixels, a depth image that is not 16-bit single-channel, a colour image that is not
// 8-bit.
DepthImage ReadDepthPng(const std::filesystem::path& path);
ColorImage ReadColorImage(const std::filesystem::path& path);
// The same into an image whose buffers are reused: a sequence's frames, read one after another
// into the same two images, allocate nothing after the first.
void ReadDepthPng(const std::filesystem::path& path, DepthImage* depth);
void ReadColorImage(const std::filesystem::path& path, ColorImage* color);

// Writing goes through a temporary file and a rename; failures throw std::runtime_error.
void WriteDepthPng(const std::filesystem::path& path, const DepthImage& image);
void WriteColorPng(const std::filesystem::path& path, const ColorImage& image);

}  // namespace roomslam
