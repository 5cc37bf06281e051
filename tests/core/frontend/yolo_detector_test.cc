// The YOLO path on a network this test writes itself: a Darknet cfg and weights small enough to
// reason about, so that loading, decoding and non-maximum suppression run for real.

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>

#include "core/common/error.h"
#include "core/frontend/object_detector.h"
#include "tests/test_util.h"

namespace roomslam {
namespace {

constexpr int kAnchors = 3, kClasses = 2, kOutputs = kAnchors * (5 + kClasses);

// 64x64 input, an 8x8 max-pool (an 8x8 grid of cells), a 1x1 convolution and a YOLO layer.
constexpr char kCfg[] = R"([net]
batch=1
subdivisions=1
width=64
height=64
channels=3

[maxpool]
size=8
stride=8

[convolutional]
size=1
stride=1
pad=0
filters=21
activation=linear

[yolo]
mask=0,1,2
anchors=56,56, 10,10, 10,10
classes=2
num=3
)";

// Anchor 0 fires where a cell is red (objectness logit 20 (R - G) - 10) and says class 0; the
// other anchors never fire. Box offsets and sizes are zero logits: the anchor box at the cell.
void WriteWeights(const std::filesystem::path& path) {
  std::ofstream out(path, std::ios::binary);
  const std::int32_t header[3] = {0, 2, 0};
  const std::uint64_t seen = 0;
  out.write(reinterpret_cast<const char*>(header), sizeof(header));
  out.write(reinterpret_cast<const char*>(&seen), sizeof(seen));
  std::vector<float> biases(kOutputs, 0.0f), weights(kOutputs * 3, 0.0f);
  for (int a = 0; a < kAnchors; ++a) {
    const int base = a * (5 + kClasses);
    biases[base + 4] = a == 0 ? -10.0f : -30.0f;  // objectness
    biases[base + 5] = 10.0f;                      // class 0
    biases[base + 6] = -10.0f;                     // class 1
    if (a == 0) {
      weights[(base + 4) * 3 + 0] = 20.0f;   // + red
      weights[(base + 4) * 3 + 1] = -20.0f;  // - green
    }
  }
  out.write(reinterpret_cast<const char*>(biases.data()), static_cast<std::streamsize>(biases.size() * 4));
  out.write(reinterpret_cast<const char*>(weights.data()), static_cast<std::streamsize>(weights.size() * 4));
}

// A white 128x96 image with a red rectangle in the middle. Resized to the 64x64 input it spans
// pixels 16 to 47; Darknet's max-pool windows (padded by size - 1, as OpenCV follows Darknet)
// cover pixels 8c - 3 to 8c + 4, so the cells 3, 4 and 5 of both axes see only red: 9 cells fire.
ColorImage RedSquareImage() {
  ColorImage image;
  image.width = 128;
  image.height = 96;
  image.rgb.assign(128 * 96 * 3, 255);
  for (int v = 24; v < 72; ++v) {
    for (int u = 32; u < 96; ++u) {
      std::uint8_t* p = &image.rgb[(v * 128 + u) * 3];
      p[0] = 255, p[1] = 0, p[2] = 0;
    }
  }
  return image;
}

class YoloTest : public ::testing::Test {
 protected:
  void SetUp() override {
    testing::WriteText(dir_ / "tiny.cfg", kCfg);
    WriteWeights(dir_ / "tiny.weights");
    testing::WriteText(dir_ / "tiny.names", "chair\nsofa\n");
    options_.type = DetectorType::kYolo;
    options_.model = (dir_ / "tiny.weights").string();
    options_.model_config = (dir_ / "tiny.cfg").string();
    options_.class_names = (dir_ / "tiny.names").string();
    options_.input_size = 64;
    options_.score_threshold = 0.5;
    options_.nms_threshold = 0.25;
  }
  testing::TempDir dir_;
  DetectorOptions options_;
};

TEST_F(YoloTest, DecodesAndSuppressesToOneBoxOnTheRedSquare) {
  YoloDetector detector(options_);
  EXPECT_EQ(detector.class_names().size(), 2u);
  const std::vector<Detection> detections = detector.Detect(RedSquareImage());
  // Nine red cells fire; their 56 px anchor boxes, at most 16 px apart, overlap by an IoU of
  // 0.34 or more, above the 0.25 threshold: NMS keeps one.
  ASSERT_EQ(detections.size(), 1u);
  const Detection& d = detections[0];
  EXPECT_EQ(d.class_name, "chair");
  EXPECT_GT(d.score, 0.99);
  // The anchor is 56/64 of the input: 112 x 84 pixels in the 128x96 image, centred on one of
  // the nine cells around the square's centre (64, 48), which lie 16 input pixels apart.
  EXPECT_NEAR(d.x_max - d.x_min, 112.0, 1.0);
  EXPECT_NEAR(d.y_max - d.y_min, 84.0, 1.0);
  EXPECT_NEAR(0.5 * (d.x_min + d.x_max), 64.0, 32.5);
  EXPECT_NEAR(0.5 * (d.y_min + d.y_max), 48.0, 24.5);
}

TEST_F(YoloTest, NothingOnAWhiteImageAndNothingBelowTheThreshold) {
  YoloDetector detector(options_);
  ColorImage white = RedSquareImage();
  std::fill(white.rgb.begin(), white.rgb.end(), 255);
  EXPECT_TRUE(detector.Detect(white).empty());
  options_.score_threshold = 0.99999;
  YoloDetector strict(options_);
  EXPECT_TRUE(strict.Detect(RedSquareImage()).empty());
}

TEST_F(YoloTest, WithoutSuppressionEveryRedCellIsABox) {
  options_.nms_threshold = 1.0;
  YoloDetector detector(options_);
  EXPECT_EQ(detector.Detect(RedSquareImage()).size(), 9u);
}

TEST_F(YoloTest, LoadingErrorsNameTheFile) {
  DetectorOptions missing = options_;
  missing.model = (dir_ / "absent.weights").string();
  try {
    YoloDetector detector(missing);
    FAIL();
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("absent.weights"), std::string::npos);
  }
  testing::WriteText(dir_ / "broken.cfg", "[net]\nwidth=64\n[convolutional]\nfilters=oops\n");
  DetectorOptions broken = options_;
  broken.model_config = (dir_ / "broken.cfg").string();
  EXPECT_THROW(YoloDetector{broken}, InputError);
  DetectorOptions no_cfg = options_;
  no_cfg.model_config.clear();
  EXPECT_THROW(YoloDetector{no_cfg}, InputError);
}

}  // namespace
}  // namespace roomslam
