#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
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

cv::Mat Decode(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path)) throw InputError(path.string(), 0, "no such file");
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
