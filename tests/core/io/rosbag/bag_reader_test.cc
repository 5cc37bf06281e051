// roomslam's ROS1 bag reader and writer against ROS's own bag library (tests/tools/reference_bag):
// each reads what the other writes, in every compression; and the reader's checks of a bag's
// records, on bags damaged byte by byte.

#include "core/io/rosbag/bag_reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "core/io/rosbag/bag_writer.h"
#include "tests/test_util.h"
#include "tests/tools/reference_bag.h"

namespace roomslam {
namespace {

namespace fs = std::filesystem;
namespace ours = rosbag_io;
namespace ros = reference_bag;
using testing::ReadText;
using testing::TempDir;
using testing::WriteText;

constexpr int kFrames = 12;

// The n-th frame's messages, with contents that tell the frames apart.
template <typename Image, typename Stamp>
Image FrameImage(int n, const char* encoding, std::uint32_t bytes_per_pixel) {
  Image image;
  image.stamp = Stamp::FromSeconds(1311868164.0 + n / 10.0);
  image.frame_id = "/openni_rgb_optical_frame";
  image.encoding = encoding;
  image.width = 160, image.height = 120, image.step = 160 * bytes_per_pixel;  // 12 frames fill 2 chunks
  image.data.resize(std::size_t{image.step} * image.height);
  for (std::size_t i = 0; i < image.data.size(); ++i) image.data[i] = static_cast<std::uint8_t>((i * 7 + n) & 0xff);
  return image;
}

template <typename Pose, typename Stamp>
Pose FramePose(int n) {
  Pose pose;
  pose.stamp = Stamp::FromSeconds(1311868164.0 + n / 10.0);
  pose.frame_id = "/odom", pose.child_frame_id = "/base_link";
  pose.position = {0.1 * n, 0.02 * n, 0.0};
  pose.orientation = {0, 0, std::sin(0.05 * n), std::cos(0.05 * n)};
  return pose;
}

template <typename Writer, typename Image, typename Info, typename Pose, typename Transform, typename Stamp>
void WriteFrames(Writer* writer) {
  for (int n = 0; n < kFrames; ++n) {
    writer->WriteImage("/camera/rgb/image_color", FrameImage<Image, Stamp>(n, "rgb8", 3));
    writer->WriteImage("/camera/depth/image", FrameImage<Image, Stamp>(n, "32FC1", 4));
    Info info;
    info.stamp = Stamp::FromSeconds(1311868164.0 + n / 10.0);
    info.width = 40, info.height = 30;
    info.k = {52.5, 0, 19.5, 0, 52.5, 14.5, 0, 0, 1};
    info.distortion_model = "plumb_bob";
    info.d = {0, 0, 0, 0, 0};
    writer->WriteCameraInfo("/camera/rgb/camera_info", info);
    writer->WriteOdometry("/pose", FramePose<Pose, Stamp>(n));
    Transform t;
    t.stamp = info.stamp;
    t.parent = "/base_link", t.child = "/openni_rgb_optical_frame";
    t.translation = {0.1, 0.0, 1.0 + n};
    writer->WriteTransforms("/tf", {t}, "tf/tfMessage");
  }
  writer->Close();
}

void WriteOurs(const fs::path& path, ours::Compression compression) {
  ours::BagWriter writer(path.string(), compression);
  WriteFrames<ours::BagWriter, ours::Image, ours::CameraInfo, ours::Pose, ours::Transform, ours::Stamp>(&writer);
}

void WriteRosbags(const fs::path& path, ros::Compression compression) {
  ros::BagWriter writer(path.string(), compression);
  WriteFrames<ros::BagWriter, ros::Image, ros::CameraInfo, ros::Pose, ros::Transform, ros::Stamp>(&writer);
}

struct Compressions {
  ours::Compression ours;
  ros::Compression ros;
  const char* name;
};
const Compressions kCompressions[] = {{ours::Compression::kNone, ros::Compression::kNone, "none"},
                                      {ours::Compression::kBz2, ros::Compression::kBz2, "bz2"},
                                      {ours::Compression::kLz4, ros::Compression::kLz4, "lz4"}};

TEST(RosbagInterop, RosbagReadsEveryMessageOurWriterWrites) {
  for (const Compressions& c : kCompressions) {
    SCOPED_TRACE(c.name);
    TempDir dir;
    WriteOurs(dir / "ours.bag", c.ours);
    const ros::BagReader reader((dir / "ours.bag").string());
    std::map<std::string, std::pair<std::string, std::uint64_t>> topics;
    for (const ros::TopicSummary& t : reader.Topics()) topics[t.topic] = {t.type, t.messages};
    EXPECT_EQ(topics["/camera/rgb/image_color"], (std::pair<std::string, std::uint64_t>{"sensor_msgs/Image", kFrames}));
    EXPECT_EQ(topics["/pose"].first, "nav_msgs/Odometry");
    EXPECT_EQ(topics["/tf"].first, "tf/tfMessage");
    const auto refs = reader.ImageRefs({"/camera/rgb/image_color", "/camera/depth/image"});
    ASSERT_EQ(refs[1].size(), static_cast<std::size_t>(kFrames));
    const ros::Image depth = reader.ReadImage("/camera/depth/image", refs[1][7]);
    EXPECT_EQ(depth.data, (FrameImage<ros::Image, ros::Stamp>(7, "32FC1", 4).data));
    EXPECT_EQ(depth.encoding, "32FC1");
    const auto info = reader.FirstCameraInfo("/camera/rgb/camera_info");
    ASSERT_TRUE(info);
    EXPECT_DOUBLE_EQ(info->k[2], 19.5);
    const auto poses = reader.Poses("/pose");
    ASSERT_EQ(poses.size(), static_cast<std::size_t>(kFrames));
    EXPECT_EQ(poses[5].position, (FramePose<ros::Pose, ros::Stamp>(5).position));
    EXPECT_EQ(poses[5].child_frame_id, "/base_link");
    int transforms = 0;
    reader.ForEachTransform("/tf", [&](const ros::Transform& t) { transforms += t.translation[2] >= 1.0; });
    EXPECT_EQ(transforms, kFrames);
  }
}

TEST(RosbagInterop, OurReaderReadsEveryMessageRosbagWrites) {
  for (const Compressions& c : kCompressions) {
    SCOPED_TRACE(c.name);
    TempDir dir;
    WriteRosbags(dir / "rosbag.bag", c.ros);
    const ours::BagReader reader((dir / "rosbag.bag").string());
    std::map<std::string, std::pair<std::string, std::uint64_t>> topics;
    for (const ours::TopicSummary& t : reader.Topics()) topics[t.topic] = {t.type, t.messages};
    EXPECT_EQ(topics["/camera/depth/image"], (std::pair<std::string, std::uint64_t>{"sensor_msgs/Image", kFrames}));
    EXPECT_EQ(topics["/tf"].first, "tf/tfMessage");
    const auto refs = reader.ImageRefs({"/camera/rgb/image_color", "/camera/depth/image"});
    ASSERT_EQ(refs[0].size(), static_cast<std::size_t>(kFrames));
    EXPECT_EQ(refs[0][3].stamp, ours::Stamp::FromSeconds(1311868164.3));
    EXPECT_EQ(reader.ReadImage(refs[0][3]).data, (FrameImage<ours::Image, ours::Stamp>(3, "rgb8", 3).data));
    const auto infos = reader.Messages("/camera/rgb/camera_info");
    ASSERT_EQ(infos.size(), static_cast<std::size_t>(kFrames));
    EXPECT_DOUBLE_EQ(reader.ReadCameraInfo(*infos.front()).k[4], 52.5);
    const auto poses = reader.Messages("/pose");
    ASSERT_EQ(poses.size(), static_cast<std::size_t>(kFrames));
    EXPECT_EQ(reader.ReadPose(*poses[9]).orientation, (FramePose<ours::Pose, ours::Stamp>(9).orientation));
    double last_z = 0.0;
    reader.ForEachTransform("/tf", [&](const ours::Transform& t, const ours::MessageRef&) { last_z = t.translation[2]; });
    EXPECT_DOUBLE_EQ(last_z, kFrames);
  }
}

// The file's bytes with the message record at `record_start` stating `data_size` bytes of data.
std::string WithMessageDataSize(std::string bag, std::size_t record_start, std::uint32_t data_size) {
  const std::uint32_t header_size = ours::ReadU32(reinterpret_cast<const std::uint8_t*>(bag.data() + record_start));
  const std::string bytes = ours::U32Bytes(data_size);
  bag.replace(record_start + 4 + header_size, 4, bytes);
  return bag;
}

// Where the first message record begins: its header's first field is op=0x02.
std::size_t FirstMessageRecord(const std::string& bag) {
  const std::size_t field = bag.find(std::string("\x04\x00\x00\x00op=\x02", 8));
  return field == std::string::npos ? field : field - 4;
}

std::string OpenError(const fs::path& path) {
  try {
    ours::BagReader reader(path.string());
  } catch (const ours::BagError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(BagReaderChecks, AMessageRecordPastItsChunksEndIsAnError) {
  TempDir dir;
  WriteOurs(dir / "whole.bag", ours::Compression::kNone);
  const std::string bag = ReadText(dir / "whole.bag");
  const std::size_t record = FirstMessageRecord(bag);
  ASSERT_NE(record, std::string::npos);
  WriteText(dir / "past.bag", WithMessageDataSize(bag, record, 50'000'000));
  const std::string error = OpenError(dir / "past.bag");
  EXPECT_NE(error.find("states 50000000 bytes of data, past the chunk's end"), std::string::npos) << error;
}

TEST(BagReaderChecks, AChunkThatDoesNotHoldItsStatedSizeIsAnError) {
  TempDir dir;
  WriteOurs(dir / "whole.bag", ours::Compression::kLz4);
  std::string bag = ReadText(dir / "whole.bag");
  const std::size_t field = bag.find("size=");
  ASSERT_NE(field, std::string::npos);
  const std::uint32_t size = ours::ReadU32(reinterpret_cast<const std::uint8_t*>(bag.data() + field + 5));
  bag.replace(field + 5, 4, ours::U32Bytes(size - 100));
  WriteText(dir / "size.bag", bag);
  const std::string error = OpenError(dir / "size.bag");
  EXPECT_NE(error.find("is a chunk: its lz4 data hold more than the"), std::string::npos) << error;
}

TEST(BagReaderChecks, ABagCutOffAfterAChunkReadsTheMessagesBeforeTheCut) {
  TempDir dir;
  WriteOurs(dir / "whole.bag", ours::Compression::kBz2);
  const std::string bag = ReadText(dir / "whole.bag");
  // The second chunk record's start: where the recording might have stopped, with no index.
  const std::string chunk_field("\x04\x00\x00\x00op=\x05", 8);
  const std::size_t first = bag.find(chunk_field), second = bag.find(chunk_field, first + 1);
  ASSERT_NE(second, std::string::npos) << "the bag has one chunk only";
  WriteText(dir / "cut.bag", bag.substr(0, second - 4));
  const ours::BagReader reader((dir / "cut.bag").string());
  const auto images = reader.Messages("/camera/rgb/image_color");
  EXPECT_GT(images.size(), 0u);
  EXPECT_LT(images.size(), static_cast<std::size_t>(kFrames));
  EXPECT_EQ(reader.ReadImage(reader.ImageRefs({"/camera/rgb/image_color"})[0][0]).data,
            (FrameImage<ours::Image, ours::Stamp>(0, "rgb8", 3).data));
}

TEST(BagReaderChecks, ADecodingErrorNamesTheTopicAndTheMessage) {
  TempDir dir;
  {
    ours::BagWriter writer((dir / "b.bag").string(), ours::Compression::kNone);
    ours::Pose pose = FramePose<ours::Pose, ours::Stamp>(0);
    writer.WriteOdometry("/odom", pose);
    pose.stamp.sec += 1;
    std::vector<std::uint8_t> bytes = ours::EncodeOdometry(pose);
    bytes.resize(bytes.size() - 8);  // the last covariance entry is missing
    writer.Write("/odom", ours::kOdometryType, pose.stamp, bytes);
    writer.Close();
  }
  const ours::BagReader reader((dir / "b.bag").string());
  const auto odometry = reader.Messages("/odom");
  ASSERT_EQ(odometry.size(), 2u);
  EXPECT_NO_THROW(reader.ReadPose(*odometry[0]));
  try {
    reader.ReadPose(*odometry[1]);
    ADD_FAILURE() << "a message cut short was read";
  } catch (const ours::BagError& e) {
    EXPECT_NE(std::string(e.what()).find("topic /odom, message 2 (nav_msgs/Odometry at bag time 1311868165.0"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("field 'twist'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace roomslam
