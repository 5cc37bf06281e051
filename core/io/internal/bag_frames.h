#pragma once

// Private to core/io: a bag's images, found again frame by frame.

#include <memory>
#include <string>
#include <vector>

#include "core/io/image.h"
#include "core/io/rosbag/bag_reader.h"

namespace roomslam {

class BagFrames {
 public:
  BagFrames(std::shared_ptr<const rosbag_io::BagReader> reader, std::string path, double depth_factor);

  // One entry per frame of the sequence, in order.
  void AddFrame(const rosbag_io::ImageRef& rgb, const rosbag_io::ImageRef& depth);
  // Decoded and checked; throw InputError naming the bag, the topic and the message. Safe from
  // several threads (the reader's reads are).
  DepthImage ReadDepth(int frame) const;
  ColorImage ReadColor(int frame) const;

 private:
  std::shared_ptr<const rosbag_io::BagReader> reader_;
  std::string path_;
  double depth_factor_;
  std::vector<rosbag_io::ImageRef> rgb_, depth_;
};

// Image decoding, for the bag's and the tests' use. Encodings: depth 32FC1 (metres, NaN or 0 = no
// reading) and 16UC1 (millimetres); colour rgb8, bgr8, rgba8, bgra8, mono8. Others, and images
// with too few bytes, throw InputError labelled `where` (the bag and topic).
bool IsReadableDepthEncoding(const std::string& encoding);
bool IsReadableColorEncoding(const std::string& encoding);
DepthImage DecodeDepth(const rosbag_io::Image& image, double depth_factor, const std::string& where);
ColorImage DecodeColor(const rosbag_io::Image& image, const std::string& where);

}  // namespace roomslam
