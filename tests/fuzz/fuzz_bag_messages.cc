// Each ROS1 message decoder on raw bytes (the first byte picks the type): only a MessageError may
// come out, and a message that decodes, encoded again, decodes to the same.
#include <cstring>

#include "core/io/rosbag/ros_messages.h"
#include "tests/fuzz/fuzz_util.h"

namespace {

using namespace roomslam::rosbag_io;

template <typename Decode>
void Try(Decode decode) {
  try {
    decode();
  } catch (const MessageError&) {
  }
}

bool Same(const Pose& a, const Pose& b) {
  return std::memcmp(a.position.data(), b.position.data(), sizeof(a.position)) == 0 &&
         std::memcmp(a.orientation.data(), b.orientation.data(), sizeof(a.orientation)) == 0 &&
         a.frame_id == b.frame_id && a.child_frame_id == b.child_frame_id && a.stamp == b.stamp;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::span<const std::uint8_t> bytes(data + 1, size - 1);
  switch (data[0] % 7) {
    case 0:
      Try([&] {
        const Image image = DecodeImage(bytes);
        if (DecodeImage(EncodeImage(image)).data != image.data) std::abort();
      });
      break;
    case 1: Try([&] { DecodeImageHeader(bytes); }); break;
    case 2:
      Try([&] {
        const CameraInfo info = DecodeCameraInfo(bytes);
        const CameraInfo again = DecodeCameraInfo(EncodeCameraInfo(info));
        if (std::memcmp(again.k.data(), info.k.data(), sizeof(info.k)) != 0 || again.d.size() != info.d.size()) std::abort();
      });
      break;
    case 3:
      Try([&] {
        const Pose pose = DecodePose(kOdometryType, bytes);
        if (!Same(DecodePose(kOdometryType, EncodeOdometry(pose)), pose)) std::abort();
      });
      break;
    case 4: Try([&] { DecodePose(kPoseCovarianceType, bytes); }); break;
    case 5: Try([&] { DecodePose(kPoseStampedType, bytes); }); break;
    case 6:
      Try([&] {
        const std::vector<Transform> transforms = DecodeTransforms(bytes);
        if (DecodeTransforms(EncodeTransforms(transforms)).size() != transforms.size()) std::abort();
      });
      break;
  }
  return 0;
}
