#pragma once

// The ROS1 messages roomslam reads and writes, as plain structures, and their ROS1 serialisation
// (little-endian, no padding; a string or a variable array is a 4-byte count and its elements).
// Decoding reads through a cursor bounded by the message: every length and count is held to
// the bytes the message has left before anything is allocated for it, so a damaged length is an
// error naming the field, never a read past the message or an allocation of gigabytes.

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/io/rosbag/ros_types.h"

namespace roomslam::rosbag_io {

// A message whose bytes do not hold what its type says; what() names the field.
class MessageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Whether roomslam decodes messages of `type` (one of the names above).
bool IsDecodedType(const std::string& type);
bool IsPoseType(const std::string& type);
bool IsTfType(const std::string& type);  // tf2_msgs/TFMessage, or tf/tfMessage, its older name

// Each throws MessageError for bytes that do not hold the message. DecodeImageHeader reads only as far
// as the pixels' length (the rest may be cut off: a prefix of the message will do).
Image DecodeImage(std::span<const std::uint8_t> bytes);
ImageHeader DecodeImageHeader(std::span<const std::uint8_t> bytes);
CameraInfo DecodeCameraInfo(std::span<const std::uint8_t> bytes);
// `type`: one of the three pose types.
Pose DecodePose(const std::string& type, std::span<const std::uint8_t> bytes);
std::vector<Transform> DecodeTransforms(std::span<const std::uint8_t> bytes);

std::vector<std::uint8_t> EncodeImage(const Image& image);
std::vector<std::uint8_t> EncodeCameraInfo(const CameraInfo& info);
std::vector<std::uint8_t> EncodeOdometry(const Pose& pose);
std::vector<std::uint8_t> EncodeTransforms(const std::vector<Transform>& transforms);

}  // namespace roomslam::rosbag_io
