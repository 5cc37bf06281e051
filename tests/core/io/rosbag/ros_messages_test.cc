#include "core/io/rosbag/ros_messages.h"

#include <gtest/gtest.h>

#include <cmath>

namespace roomslam::rosbag_io {
namespace {

Image AnImage() {
  Image image;
  image.stamp = {1311868164, 500000000};
  image.frame_id = "/openni_rgb_optical_frame";
  image.encoding = "rgb8";
  image.width = 2, image.height = 1, image.step = 6;
  image.data = {1, 2, 3, 4, 5, 6};
  return image;
}

// Overwrites the 4-byte length at `at` of an encoded message.
void SetU32(std::vector<std::uint8_t>* bytes, std::size_t at, std::uint32_t value) {
  for (int i = 0; i < 4; ++i) (*bytes)[at + i] = static_cast<std::uint8_t>(value >> (8 * i));
}

std::string DecodeError(const std::function<void()>& decode) {
  try {
    decode();
  } catch (const MessageError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(RosMessages, EachTypeReadsBackWhatWasWritten) {
  const Image image = AnImage();
  const Image read = DecodeImage(EncodeImage(image));
  EXPECT_EQ(read.stamp, image.stamp);
  EXPECT_EQ(read.frame_id, image.frame_id);
  EXPECT_EQ(read.encoding, "rgb8");
  EXPECT_EQ(read.step, 6u);
  EXPECT_EQ(read.data, image.data);
  const ImageHeader header = DecodeImageHeader(EncodeImage(image));
  EXPECT_EQ(header.data_bytes, 6u);
  EXPECT_EQ(header.width, 2u);

  CameraInfo info;
  info.width = 640, info.height = 480;
  info.k = {525, 0, 319.5, 0, 525, 239.5, 0, 0, 1};
  info.distortion_model = "plumb_bob";
  info.d = {0.1, 0, 0, 0, 0};
  const CameraInfo info_read = DecodeCameraInfo(EncodeCameraInfo(info));
  EXPECT_EQ(info_read.k, info.k);
  EXPECT_EQ(info_read.d, info.d);
  EXPECT_EQ(info_read.width, 640u);

  Pose pose;
  pose.frame_id = "/odom", pose.child_frame_id = "/base_link";
  pose.position = {1, 2, 0};
  pose.orientation = {0, 0, std::sin(0.3), std::cos(0.3)};
  const Pose pose_read = DecodePose(kOdometryType, EncodeOdometry(pose));
  EXPECT_EQ(pose_read.position, pose.position);
  EXPECT_EQ(pose_read.orientation, pose.orientation);
  EXPECT_EQ(pose_read.child_frame_id, "/base_link");

  Transform t;
  t.parent = "/base_link", t.child = "/camera";
  t.translation = {0.1, 0, 1};
  const auto transforms = DecodeTransforms(EncodeTransforms({t, t}));
  ASSERT_EQ(transforms.size(), 2u);
  EXPECT_EQ(transforms[1].child, "/camera");
  EXPECT_EQ(transforms[1].translation, t.translation);
}

// Every length is held to what the message has left before anything is allocated for it.
TEST(RosMessages, ALengthPastTheMessagesEndIsAnErrorNamingTheField) {
  std::vector<std::uint8_t> bytes = EncodeImage(AnImage());
  SetU32(&bytes, 12, 0x7fffffff);  // header.frame_id's length (after seq and stamp)
  EXPECT_NE(DecodeError([&] { DecodeImage(bytes); }).find("field 'header.frame_id': 2147483647 elements"), std::string::npos)
      << DecodeError([&] { DecodeImage(bytes); });

  bytes = EncodeImage(AnImage());
  SetU32(&bytes, bytes.size() - 6 - 4, 0x7fffffff);  // the pixels' length
  EXPECT_NE(DecodeError([&] { DecodeImage(bytes); }).find("field 'data'"), std::string::npos);

  bytes = EncodeTransforms({Transform{}});
  SetU32(&bytes, 0, 0x7fffffff);  // the number of transforms
  EXPECT_NE(DecodeError([&] { DecodeTransforms(bytes); }).find("field 'transforms': 2147483647 elements"),
            std::string::npos);

  bytes = EncodeOdometry(Pose{});
  bytes.resize(bytes.size() - 1);
  EXPECT_NE(DecodeError([&] { DecodePose(kOdometryType, bytes); }).find("run past the message's end"), std::string::npos);
  bytes = EncodeOdometry(Pose{});
  bytes.push_back(0);
  EXPECT_NE(DecodeError([&] { DecodePose(kOdometryType, bytes); }).find("1 bytes are left"), std::string::npos);
}

TEST(RosMessages, AStampsNanosecondsMustBeUnderASecond) {
  Image image = AnImage();
  image.stamp.nsec = 1000000000u;
  EXPECT_NE(DecodeError([&] { DecodeImage(EncodeImage(image)); }).find("header.stamp"), std::string::npos);
}

}  // namespace
}  // namespace roomslam::rosbag_io
