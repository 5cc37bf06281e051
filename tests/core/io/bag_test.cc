#include "core/io/bag.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>

#include "core/common/error.h"
#include "core/frontend/object_detector.h"
#include "core/io/internal/bag_frames.h"
#include "core/io/rosbag/bag_writer.h"
#include "core/pipeline/run.h"
#include "core/slam/room_slam.h"
#include "core/slam/slam_map.h"
#include "tests/sim_util.h"
#include "tests/test_util.h"

namespace roomslam {
namespace {

namespace fs = std::filesystem;

// The box world at 30 Hz, small images: each test writes it as a bag its own way.
class BagTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new testing::TempDir;
    testing::SimulateBoxWorld(*dir_ / "seq", 80, 60, 30.0);
    folder_ = new Sequence(Sequence::Open(*dir_ / "seq", {}));
  }
  static void TearDownTestSuite() {
    delete folder_;
    delete dir_;
  }

  static fs::path WriteBag(const std::string& name, const BagWriteOptions& options) {
    const fs::path bag = *dir_ / name;
    WriteSequenceBag(*folder_, bag, options);
    return bag;
  }

  // The frames, images and camera of the bag against the folder it was written from.
  // dropped: the frames after the last odometry message, which the bag cannot place.
  static void ExpectSameAsFolder(const Sequence& bag, double odometry_tolerance_m, double depth_tolerance_m,
                                 int dropped = 0) {
    ASSERT_EQ(bag.frames().size() + dropped, folder_->frames().size());
    EXPECT_EQ(bag.dropped_frames(), dropped);
    const CameraIntrinsics& a = bag.sensor().camera;
    const CameraIntrinsics& b = folder_->sensor().camera;
    EXPECT_EQ(a.width, b.width);
    EXPECT_DOUBLE_EQ(a.fx, b.fx);
    EXPECT_DOUBLE_EQ(a.cy, b.cy);
    EXPECT_TRUE(bag.sensor().camera_in_base.isApprox(folder_->sensor().camera_in_base, 1e-9));
    double worst_odometry = 0.0;
    for (std::size_t i = 0; i < bag.frames().size(); ++i) {
      const SequenceFrame& f = bag.frames()[i];
      const SequenceFrame& g = folder_->frames()[i];
      EXPECT_NEAR(f.timestamp - 1311868164.0, g.timestamp, 2e-6);
      worst_odometry = std::max(worst_odometry, (f.odometry.translation() - g.odometry.translation()).norm());
    }
    EXPECT_LE(worst_odometry, odometry_tolerance_m);
    for (const std::size_t i : {std::size_t{0}, bag.frames().size() / 2, bag.frames().size() - 1}) {
      const DepthImage d = bag.ReadDepth(bag.frames()[i]), e = folder_->ReadDepth(folder_->frames()[i]);
      ASSERT_EQ(d.pixels.size(), e.pixels.size());
      double worst = 0.0;
      for (std::size_t p = 0; p < d.pixels.size(); ++p) {
        ASSERT_EQ(d.pixels[p] == 0, e.pixels[p] == 0) << "pixel " << p;
        worst = std::max(worst, std::fabs(d.pixels[p] / a.depth_factor - e.pixels[p] / b.depth_factor));
      }
      EXPECT_LE(worst, depth_tolerance_m) << "frame " << i;
      EXPECT_EQ(bag.ReadColor(bag.frames()[i]).rgb, folder_->ReadColor(folder_->frames()[i]).rgb);
    }
  }

  static inline testing::TempDir* dir_ = nullptr;
  static inline Sequence* folder_ = nullptr;
};

TEST_F(BagTest, EveryCompressionAndDepthEncodingReadsAsTheFolder) {
  using C = BagWriteOptions::Compression;
  using D = BagWriteOptions::DepthEncoding;
  for (const auto& [compression, depth, name] :
       {std::tuple{C::kNone, D::k32FC1, "none_32f"}, std::tuple{C::kBz2, D::k32FC1, "bz2_32f"},
        std::tuple{C::kLz4, D::k16UC1, "lz4_16u"}}) {
    SCOPED_TRACE(name);
    BagWriteOptions options;
    options.compression = compression;
    options.depth = depth;
    options.odometry_rate_hz = 30.0;  // every frame: the odometry is the folder's exactly
    const fs::path path = WriteBag(std::string(name) + ".bag", options);
    EXPECT_TRUE(IsBagFile(path));
    const Sequence bag = Sequence::Open(path, {});
    EXPECT_TRUE(bag.is_bag());
    // 32FC1 holds the folder's depth as floats; 16UC1 rounds it to millimetres.
    ExpectSameAsFolder(bag, 1e-9, depth == D::k32FC1 ? 1e-6 : 0.0005 + 1e-6);
  }
}

TEST_F(BagTest, TenHertzOdometryUnderAThirtyHertzCameraIsInterpolated) {
  BagWriteOptions options;
  options.compression = BagWriteOptions::Compression::kLz4;
  options.odometry_rate_hz = 10.0;
  const Sequence bag = Sequence::Open(WriteBag("odom10.bag", options), {});
  // Between 10 Hz samples the robot drives 8 cm: interpolated, the odometry stays within a
  // centimetre of the 30 Hz readings, whose per-step noise the samples skip. The last message is
  // at most two frames before the end: the frames after it are dropped.
  ExpectSameAsFolder(bag, 0.012, 1e-6, static_cast<int>((folder_->frames().size() - 1) % 3));
  const BagDescription d = DescribeBag(*dir_ / "odom10.bag", {});
  for (const BagTopicInfo& t : d.topics) {
    if (t.topic == "/pose") {
      EXPECT_NEAR(t.RateHz(), 10.0, 0.2);
    } else if (t.topic == "/camera/rgb/image_color") {
      EXPECT_NEAR(t.RateHz(), 30.0, 0.5);
    }
  }
}

TEST_F(BagTest, FrameNamesWithOrWithoutSlashesAndEitherTfTypeGiveTheMounting) {
  for (const bool slashes : {true, false}) {
    for (const bool old_type : {true, false}) {
      BagWriteOptions options;
      options.compression = BagWriteOptions::Compression::kNone;
      options.leading_slashes = slashes;
      options.old_tf_type = old_type;
      const fs::path path = WriteBag("tf.bag", options);
      const BagDescription d = DescribeBag(path, {});
      EXPECT_EQ(d.used.tf, "/tf");
      EXPECT_EQ(d.layout, "TUM RGB-D fr2 pioneer");
      const Sequence bag = Sequence::Open(path, {});
      EXPECT_TRUE(bag.sensor().camera_in_base.isApprox(folder_->sensor().camera_in_base, 1e-9))
          << "slashes " << slashes << " old type " << old_type;
      EXPECT_NE(bag.sensor().description.find("mounting from tf"), std::string::npos);
    }
  }
}

TEST_F(BagTest, APlaceholderTfIsNotTakenForTheMounting) {
  BagWriteOptions options;
  options.compression = BagWriteOptions::Compression::kNone;
  options.placeholder_tf = true;  // base_link -> camera an identity: the optical axis straight up
  const Sequence bag = Sequence::Open(WriteBag("placeholder.bag", options), {});
  EXPECT_TRUE(bag.sensor().camera_in_base.isApprox(LevelForwardCamera(0.0, kPresetCameraHeight), 1e-12));
  EXPECT_NE(bag.sensor().description.find("(a placeholder)"), std::string::npos) << bag.sensor().description;
}

TEST_F(BagTest, ExtrinsicsGivenOnTheCommandLineWinOverTfAndSequenceJson) {
  BagWriteOptions options;
  options.compression = BagWriteOptions::Compression::kNone;
  SequenceOptions open;
  open.extrinsics = ParseExtrinsics("0.1 0 0.6 0 6 0");  // 0.6 m up, looking 6 degrees down
  for (const Sequence& s : {Sequence::Open(WriteBag("extrinsics.bag", options), open), Sequence::Open(*dir_ / "seq", open)}) {
    const Eigen::Isometry3d& mounting = s.sensor().camera_in_base;
    EXPECT_TRUE(mounting.isApprox(*open.extrinsics, 1e-12));
    EXPECT_NEAR(mounting.translation().z(), 0.6, 1e-12);
    // The optical axis (z) points forward and 6 degrees down; image rows (y) point down.
    const Eigen::Vector3d axis = mounting.linear().col(2);
    EXPECT_NEAR(axis.x(), std::cos(6.0 * M_PI / 180.0), 1e-12);
    EXPECT_NEAR(axis.z(), -std::sin(6.0 * M_PI / 180.0), 1e-12);
    EXPECT_LT(mounting.linear().col(1).z(), -0.9);
    EXPECT_NE(s.sensor().description.find("--extrinsics"), std::string::npos);
  }
  EXPECT_TRUE(CameraFromBodyPose(0, 0, 1, 0, 0, 0).isApprox(LevelForwardCamera(0.0, 1.0), 1e-12));
  EXPECT_THROW(ParseExtrinsics("1 2 3"), InputError);
  EXPECT_THROW(ParseExtrinsics("1 2 3 4 5 6 7"), InputError);
  EXPECT_THROW(ParseExtrinsics("1 2 3 4 5 nan"), InputError);
}

TEST_F(BagTest, ABagMapsAsTheSameSequenceAsAFolder) {
  auto map = [](const Sequence& sequence) {
    const SlamOptions slam_options;
    RoomSlam slam(slam_options, sequence.sensor(), MakeObjectDetector(slam_options.detector, sequence));
    RunResult result = RunEstimator(sequence, &slam);
    return std::pair{result, slam.map().objects.size()};
  };
  const auto [from_folder, folder_objects] = map(*folder_);
  EXPECT_GT(folder_objects, 0u);
  // With odometry at every frame, the same images (depth as floats in metres instead of 16-bit
  // units) map the same; with 10 Hz odometry, within a stated tolerance.
  for (const auto& [rate, tolerance_m] : {std::pair{30.0, 1e-3}, std::pair{10.0, 0.02}}) {
    SCOPED_TRACE(rate);
    BagWriteOptions options;
    options.compression = BagWriteOptions::Compression::kLz4;
    options.odometry_rate_hz = rate;
    options.detections_file = *dir_ / "map.detections.txt";
    SequenceOptions open;
    open.detections_file = options.detections_file;
    const Sequence bag = Sequence::Open(WriteBag("map.bag", options), open);
    ASSERT_TRUE(bag.has_detections());
    const auto [from_bag, bag_objects] = map(bag);
    ASSERT_LE(from_bag.frames.size(), from_folder.frames.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < from_bag.frames.size(); ++i) {
      worst = std::max(worst, (from_bag.frames[i].pose.translation() - from_folder.frames[i].pose.translation()).norm());
    }
    RecordProperty("worst_pose_difference_m_at_" + std::to_string(static_cast<int>(rate)) + "_hz", std::to_string(worst));
    EXPECT_LT(worst, tolerance_m);
    EXPECT_EQ(bag_objects, folder_objects);
  }
}

TEST_F(BagTest, ImportWritesAFolderThatReadsAsTheBag) {
  BagWriteOptions options;
  options.compression = BagWriteOptions::Compression::kLz4;
  options.odometry_rate_hz = 10.0;
  const Sequence bag = Sequence::Open(WriteBag("import.bag", options), {});
  WriteSequenceFolder(bag, *dir_ / "imported");
  const Sequence imported = Sequence::Open(*dir_ / "imported", {});
  ASSERT_EQ(imported.frames().size(), bag.frames().size());
  EXPECT_TRUE(imported.sensor().camera_in_base.isApprox(bag.sensor().camera_in_base, 1e-9));
  for (std::size_t i = 0; i < bag.frames().size(); ++i) {
    EXPECT_NEAR(imported.frames()[i].timestamp, bag.frames()[i].timestamp, 1e-6);
    EXPECT_LT((imported.frames()[i].odometry.translation() - bag.frames()[i].odometry.translation()).norm(), 1e-6);
  }
  EXPECT_EQ(imported.ReadDepth(imported.frames()[5]).pixels, bag.ReadDepth(bag.frames()[5]).pixels);
}

// A bag written message by message, for the layouts and faults the writer above does not make.
void WriteTinyBag(const fs::path& path, const std::string& rgb_encoding, std::uint32_t info_width, bool odometry) {
  rosbag_io::BagWriter writer(path.string(), rosbag_io::Compression::kNone);
  for (int i = 0; i < 3; ++i) {
    const auto stamp = rosbag_io::Stamp::FromSeconds(1311868164.0 + i / 30.0);
    rosbag_io::CameraInfo info;
    info.stamp = stamp;
    info.width = info_width, info.height = 6;
    info.k = {10, 0, 4, 0, 10, 3, 0, 0, 1};
    writer.WriteCameraInfo("/camera/rgb/camera_info", info);
    rosbag_io::Image rgb;
    rgb.stamp = stamp;
    rgb.encoding = rgb_encoding;
    rgb.width = 8, rgb.height = 6, rgb.step = 24;
    rgb.data.assign(24 * 6, 100);
    writer.WriteImage("/camera/rgb/image_raw", rgb);
    rosbag_io::Image depth = rgb;
    depth.encoding = "16UC1", depth.step = 16;
    depth.data.assign(16 * 6, 0);
    writer.WriteImage("/camera/depth/image_raw", depth);
    if (odometry) {
      rosbag_io::Pose pose;
      pose.stamp = stamp;
      writer.WriteOdometry("/base_odometry/odom", pose);
    }
  }
  writer.Close();
}

std::string OpenError(const fs::path& path, const SequenceOptions& options = {}) {
  try {
    Sequence::Open(path, options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(BagLayouts, TheStataLayoutIsFoundAndItsMillimetresRead) {
  testing::TempDir dir;
  WriteTinyBag(dir / "stata.bag", "bgr8", 8, true);
  const BagDescription d = DescribeBag(dir / "stata.bag", {});
  EXPECT_EQ(d.layout, "MIT Stata Center");
  EXPECT_EQ(d.used.rgb, "/camera/rgb/image_raw");
  EXPECT_EQ(d.used.depth, "/camera/depth/image_raw");
  EXPECT_EQ(d.used.odom, "/base_odometry/odom");
  EXPECT_EQ(d.used.info, "/camera/rgb/camera_info");
  const Sequence s = Sequence::Open(dir / "stata.bag", {});
  EXPECT_EQ(s.frames().size(), 3u);
  EXPECT_DOUBLE_EQ(s.sensor().camera.depth_factor, 1000.0);
  EXPECT_NE(s.sensor().description.find("level camera"), std::string::npos);  // no tf in it
  const std::string text = FormatBagDescription(dir / "stata.bag", d);
  EXPECT_NE(text.find("/camera/depth/image_raw"), std::string::npos);
  EXPECT_NE(text.find("sensor_msgs/Image"), std::string::npos);
}

TEST(BagLayouts, TopicsCanBeNamedAndBadNamesAreReported) {
  EXPECT_EQ(ParseBagTopics("rgb=/a,depth=/b,odom=/c,info=/d,tf=/e").depth, "/b");
  EXPECT_THROW(ParseBagTopics("colour=/a"), InputError);
  EXPECT_THROW(ParseBagTopics("rgb"), InputError);
  testing::TempDir dir;
  WriteTinyBag(dir / "t.bag", "rgb8", 8, true);
  SequenceOptions options;
  options.topics = ParseBagTopics("rgb=/camera/nope");
  EXPECT_NE(OpenError(dir / "t.bag", options).find("no topic /camera/nope"), std::string::npos);
}

TEST(BadBags, StopWithAMessageNamingTheFileOrTopic) {
  testing::TempDir dir;
  WriteTinyBag(dir / "yuv.bag", "yuv422", 8, true);
  EXPECT_NE(OpenError(dir / "yuv.bag").find("yuv.bag: topic /camera/rgb/image_raw: colour encoding 'yuv422'"),
            std::string::npos)
      << OpenError(dir / "yuv.bag");
  WriteTinyBag(dir / "size.bag", "rgb8", 10, true);
  EXPECT_NE(OpenError(dir / "size.bag").find("size.bag: topic /camera/rgb/image_raw: images are 8x6 but the camera_info "
                                            "(/camera/rgb/camera_info) says 10x6"),
            std::string::npos)
      << OpenError(dir / "size.bag");
  WriteTinyBag(dir / "no_odom.bag", "rgb8", 8, false);
  EXPECT_NE(OpenError(dir / "no_odom.bag").find("no odom topic"), std::string::npos) << OpenError(dir / "no_odom.bag");

  testing::WriteText(dir / "text.bag", "not a bag\n");
  EXPECT_EQ(OpenError(dir / "text.bag").find((dir / "text.bag").string()), 0u);  // read as a (bad) folder
  EXPECT_THROW(DescribeBag(dir / "text.bag", {}), InputError);

  // Cut short: the index at the end is gone.
  WriteTinyBag(dir / "whole.bag", "rgb8", 8, true);
  std::ifstream in(dir / "whole.bag", std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), {});
  testing::WriteText(dir / "cut.bag", bytes.substr(0, bytes.size() / 2));
  const std::string cut = OpenError(dir / "cut.bag");
  EXPECT_NE(cut.find("cut.bag: not a readable ROS1 bag"), std::string::npos) << cut;
}

TEST(BagDecoding, DepthNanAndZeroAreNoReadingAndColourOrdersAreSwapped) {
  rosbag_io::Image depth;
  depth.encoding = "32FC1";
  depth.width = 3, depth.height = 1, depth.step = 12;
  const float values[3] = {std::nanf(""), 0.0f, 1.25f};
  depth.data.resize(12);
  std::memcpy(depth.data.data(), values, 12);
  const DepthImage d = DecodeDepth(depth, 5000.0, "/d");
  EXPECT_EQ(d.pixels, (std::vector<std::uint16_t>{0, 0, 6250}));
  depth.encoding = "8UC1";
  EXPECT_THROW(DecodeDepth(depth, 5000.0, "/d"), InputError);

  rosbag_io::Image color;
  color.encoding = "bgra8";
  color.width = 1, color.height = 1, color.step = 4;
  color.data = {1, 2, 3, 4};
  EXPECT_EQ(DecodeColor(color, "/c").rgb, (std::vector<std::uint8_t>{3, 2, 1}));
  color.data.resize(2);  // too short for its size
  EXPECT_THROW(DecodeColor(color, "/c"), InputError);
}

}  // namespace
}  // namespace roomslam
