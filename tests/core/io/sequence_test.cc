#include "core/io/sequence.h"

#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "core/common/error.h"
#include "core/io/image.h"
#include "core/io/world.h"
#include "core/sim/simulator.h"
#include "tests/sim_util.h"
#include "tests/test_util.h"

namespace roomslam {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;
using testing::WriteText;

// A small simulated sequence to break in different ways.
class SequenceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    testing::SimulateBoxWorld(folder_, 64, 48, 2.0);
  }

  std::string OpenError(const SequenceOptions& options = {}) {
    try {
      Sequence::Open(folder_, options);
    } catch (const InputError& error) {
      return error.what();
    }
    return "";
  }

  TempDir dir_;
  fs::path folder_ = dir_ / "seq";
};

TEST_F(SequenceTest, OpensASimulatedSequence) {
  const Sequence sequence = Sequence::Open(folder_, {});
  EXPECT_GT(sequence.frames().size(), 20u);
  EXPECT_EQ(sequence.dropped_frames(), 0);
  EXPECT_EQ(sequence.sensor().camera.width, 64);
  EXPECT_EQ(sequence.sensor().groundtruth_frame, SensorSetup::Frame::kBase);
  EXPECT_TRUE(sequence.has_detections());
  const SequenceFrame& first = sequence.frames().front();
  ASSERT_TRUE(first.groundtruth_base);
  EXPECT_NEAR(first.groundtruth_base->x(), 1.0, 1e-6);  // path[0]
  const DepthImage depth = sequence.ReadDepth(first);
  EXPECT_EQ(depth.width, 64);
  const ColorImage color = sequence.ReadColor(first);
  EXPECT_EQ(color.rgb.size(), 64u * 48u * 3u);
}

TEST_F(SequenceTest, MissingFolder) {
  folder_ = dir_ / "nope";
  EXPECT_NE(OpenError().find("no such sequence folder"), std::string::npos);
}

TEST_F(SequenceTest, WithoutSequenceJsonACameraPresetIsNeeded) {
  fs::remove(folder_ / "sequence.json");
  EXPECT_NE(OpenError().find("--camera"), std::string::npos);
  SequenceOptions options;
  options.camera_preset = "fr9";
  EXPECT_NE(OpenError(options).find("unknown camera preset 'fr9'"), std::string::npos);
  options.camera_preset = "fr2";
  const Sequence sequence = Sequence::Open(folder_, options);
  EXPECT_DOUBLE_EQ(sequence.sensor().camera.fx, 520.9);
  EXPECT_EQ(sequence.sensor().groundtruth_frame, SensorSetup::Frame::kCamera);
  // The 64x48 images do not match the preset's 640x480: reading one says so.
  try {
    sequence.ReadDepth(sequence.frames().front());
    FAIL();
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("640x480"), std::string::npos) << error.what();
  }
}

TEST_F(SequenceTest, UnsortedRgbTxtNamesTheLine) {
  std::string text = testing::ReadText(folder_ / "rgb.txt");
  text += "0.000000 rgb/0.000000.png\n";
  WriteText(folder_ / "rgb.txt", text);
  const std::string error = OpenError();
  EXPECT_NE(error.find("rgb.txt:"), std::string::npos) << error;
  EXPECT_NE(error.find("timestamps must increase"), std::string::npos) << error;
}

TEST_F(SequenceTest, ListedImageThatDoesNotExist) {
  fs::remove(folder_ / "depth" / "0.500000.png");
  const std::string error = OpenError();
  EXPECT_NE(error.find("depth.txt:5: image depth/0.500000.png does not exist"), std::string::npos)
      << error;
}

TEST_F(SequenceTest, EmptySequence) {
  WriteText(folder_ / "rgb.txt", "# no frames\n");
  EXPECT_NE(OpenError().find("empty sequence"), std::string::npos);
}

TEST_F(SequenceTest, MissingOdometry) {
  fs::remove(folder_ / "odometry.txt");
  EXPECT_NE(OpenError().find("odometry.txt: no such file"), std::string::npos);
}

TEST_F(SequenceTest, DepthImageOfTheWrongBitDepth) {
  const Sequence sequence = Sequence::Open(folder_, {});
  const SequenceFrame& frame = sequence.frames()[3];
  cv::imwrite(frame.depth_path.string(), cv::Mat(48, 64, CV_8UC1, cv::Scalar(7)));
  try {
    sequence.ReadDepth(frame);
    FAIL();
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(frame.depth_path.filename().string()), std::string::npos);
    EXPECT_NE(message.find("16-bit single-channel"), std::string::npos) << message;
    EXPECT_NE(message.find("8-bit"), std::string::npos) << message;
  }
}

TEST_F(SequenceTest, TruncatedPng) {
  const Sequence sequence = Sequence::Open(folder_, {});
  const SequenceFrame& frame = sequence.frames()[2];
  const std::string bytes = testing::ReadText(frame.depth_path);
  WriteText(frame.depth_path, bytes.substr(0, bytes.size() / 3));
  try {
    sequence.ReadDepth(frame);
    FAIL();
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("cannot decode"), std::string::npos) << error.what();
  }
}

// Images are PNG or JPEG, their size read from the header before decoding: a JPEG decodes, one
// whose frame header declares 60000 x 60000 pixels is refused undecoded, another format is refused.
TEST(ImageFiles, AJpegIsReadAndHeadersAboveThePixelLimitAreNot) {
  TempDir dir;
  cv::Mat image(12, 20, CV_8UC3, cv::Scalar(10, 200, 30));
  ASSERT_TRUE(cv::imwrite((dir / "c.jpg").string(), image));
  const ColorImage color = ReadColorImage(dir / "c.jpg");
  EXPECT_EQ(color.width, 20);
  EXPECT_EQ(color.height, 12);
  std::string jpeg = testing::ReadText(dir / "c.jpg");
  const auto sof = jpeg.find("\xFF\xC0");  // baseline start of frame: length, precision, height, width
  ASSERT_NE(sof, std::string::npos);
  jpeg.replace(sof + 5, 4, "\xEA\x60\xEA\x60");
  WriteText(dir / "huge.jpg", jpeg);
  try {
    ReadColorImage(dir / "huge.jpg");
    FAIL() << "decoded a 60000 x 60000 JPEG";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("the image is 60000x60000 pixels"), std::string::npos) << error.what();
  }
  ASSERT_TRUE(cv::imwrite((dir / "c.bmp").string(), image));
  try {
    ReadColorImage(dir / "c.bmp");
    FAIL() << "read a BMP";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("not a PNG or JPEG image"), std::string::npos) << error.what();
  }
}

TEST_F(SequenceTest, MalformedSequenceJsonNamesTheKey) {
  WriteText(folder_ / "sequence.json", R"({"camera": {"fx": -1, "fy": 1, "cx": 0, "cy": 0,
                                          "width": 64, "height": 48}})");
  EXPECT_NE(OpenError().find("key 'camera.fx'"), std::string::npos);
}

}  // namespace
}  // namespace roomslam
