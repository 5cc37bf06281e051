// The YOLO path on networks this test writes itself: a Darknet cfg and weights, and ONNX graphs
// with YOLOv5's and YOLOv8's output layouts, small enough to reason about, so that loading,
// letterboxing, decoding and non-maximum suppression run for real.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <set>
#include <utility>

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

// A white image with a red rectangle over columns u0..u1-1 and rows v0..v1-1.
ColorImage RedRectangle(int width, int height, int u0, int u1, int v0, int v1) {
  ColorImage image;
  image.width = width;
  image.height = height;
  image.rgb.assign(static_cast<std::size_t>(width) * height * 3, 255);
  for (int v = v0; v < v1; ++v) {
    for (int u = u0; u < u1; ++u) {
      std::uint8_t* p = &image.rgb[(static_cast<std::size_t>(v) * width + u) * 3];
      p[1] = 0, p[2] = 0;
    }
  }
  return image;
}

// A white 128x96 image with a red rectangle in the middle. Resized to the 64x64 input it spans
// pixels 16 to 47; Darknet's max-pool windows (padded by size - 1, as OpenCV follows Darknet)
// cover pixels 8c - 3 to 8c + 4, so the cells 3, 4 and 5 of both axes see only red: 9 cells fire.
ColorImage RedSquareImage() { return RedRectangle(128, 96, 32, 96, 24, 72); }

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

// OpenCV opens the network's files by their paths: a FIFO there would block it for ever, so each
// file is refused first, by name.
TEST_F(YoloTest, FilesThatAreNoRegularFilesAreRefused) {
  ASSERT_EQ(::mkfifo((dir_ / "fifo").c_str(), 0644), 0);
  const auto expect_refused = [&](DetectorOptions options, const std::string& what) {
    try {
      YoloDetector detector(options);
      ADD_FAILURE() << what << " was read";
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find("fifo: is not a regular file"), std::string::npos) << error.what();
    }
  };
  DetectorOptions model = options_, cfg = options_, names = options_;
  model.model = (dir_ / "fifo").string();
  cfg.model_config = (dir_ / "fifo").string();
  names.class_names = (dir_ / "fifo").string();
  expect_refused(model, "the model");
  expect_refused(cfg, "the cfg");
  expect_refused(names, "the class names");
  DetectorOptions device = options_;
  device.model = "/dev/zero";
  EXPECT_THROW(YoloDetector{device}, InputError);
}

// Protocol buffers' wire format, enough of it to write an ONNX model (onnx.proto's field
// numbers below): varints (wire type 0) and length-delimited fields (wire type 2).
class Proto {
 public:
  Proto& Varint(int field, std::uint64_t value) {
    Key(field, 0);
    Raw(value);
    return *this;
  }
  Proto& Bytes(int field, const std::string& bytes) {
    Key(field, 2);
    Raw(bytes.size());
    data_ += bytes;
    return *this;
  }
  Proto& Message(int field, const Proto& message) { return Bytes(field, message.data_); }
  const std::string& bytes() const { return data_; }

 private:
  void Key(int field, int wire_type) { Raw((static_cast<std::uint64_t>(field) << 3) | static_cast<std::uint64_t>(wire_type)); }
  void Raw(std::uint64_t value) {
    for (; value >= 0x80; value >>= 7) data_ += static_cast<char>((value & 0x7f) | 0x80);
    data_ += static_cast<char>(value);
  }
  std::string data_;
};

template <typename T>
std::string RawBytes(const std::vector<T>& values) {  // little-endian, as the machine
  std::string bytes(values.size() * sizeof(T), '\0');
  std::memcpy(bytes.data(), values.data(), bytes.size());
  return bytes;
}

// TensorProto: dims 1, data_type 2 (1 float, 7 int64), name 8, raw_data 9.
Proto Tensor(const std::string& name, const std::vector<std::int64_t>& dims, int type, const std::string& raw) {
  Proto tensor;
  for (const std::int64_t d : dims) tensor.Varint(1, static_cast<std::uint64_t>(d));
  tensor.Varint(2, static_cast<std::uint64_t>(type)).Bytes(8, name).Bytes(9, raw);
  return tensor;
}

// ValueInfoProto: name 1, type 2 (TypeProto: tensor_type 1 (elem_type 1, shape 2 (dim 1 (dim_value 1)))).
Proto Value(const std::string& name, const std::vector<std::int64_t>& dims) {
  Proto shape;
  for (const std::int64_t d : dims) shape.Message(1, Proto().Varint(1, static_cast<std::uint64_t>(d)));
  Proto value;
  value.Bytes(1, name).Message(2, Proto().Message(1, Proto().Varint(1, 1).Message(2, shape)));
  return value;
}

// NodeProto: input 1, output 2, op_type 4, attribute 5 (AttributeProto: name 1, ints 8, type 20 = INTS).
Proto Node(const std::string& op, const std::vector<std::string>& inputs, const std::string& output,
           const std::vector<std::pair<std::string, std::vector<std::int64_t>>>& attributes = {}) {
  Proto node;
  for (const auto& input : inputs) node.Bytes(1, input);
  node.Bytes(2, output).Bytes(4, op);
  for (const auto& [name, values] : attributes) {
    Proto attribute;
    attribute.Bytes(1, name);
    for (const std::int64_t v : values) attribute.Varint(8, static_cast<std::uint64_t>(v));
    attribute.Varint(20, 7);
    node.Message(5, attribute);
  }
  return node;
}

enum class OnnxLayout { kYolov5, kYolov8 };

// A 64x64 input cut into an 8x8 grid by an 8x8 max-pool; a 1x1 convolution and a constant grid
// make, per cell, the cell's own box (8x8 input pixels), a score R - G (1 where the
// cell is all red; white and the letterbox's grey give 0) and, for YOLOv5, a class score of 1.
// YOLOv8's output is [1, 4 + C, 64]; YOLOv5's is transposed to [1, 64, 5 + C].
void WriteOnnx(const std::filesystem::path& path, OnnxLayout layout) {
  const bool v5 = layout == OnnxLayout::kYolov5;
  const int channels = v5 ? 5 + kClasses : 4 + kClasses, score = 4, first_class = v5 ? 5 : 4;
  std::vector<float> weights(static_cast<std::size_t>(channels) * 3, 0.0f), biases(channels, 0.0f);
  weights[score * 3 + 0] = 1.0f, weights[score * 3 + 1] = -1.0f;  // R - G
  biases[2] = biases[3] = 8.0f;                                    // box width and height
  if (v5) biases[first_class] = 1.0f;                              // class 0, given objectness
  std::vector<float> grid(static_cast<std::size_t>(channels) * 64, 0.0f);
  for (int row = 0; row < 8; ++row) {
    for (int col = 0; col < 8; ++col) {
      grid[0 * 64 + row * 8 + col] = 8.0f * col + 4.0f;  // centre x, input pixels
      grid[1 * 64 + row * 8 + col] = 8.0f * row + 4.0f;  // centre y
    }
  }
  Proto graph;
  graph.Message(1, Node("MaxPool", {"images"}, "pooled", {{"kernel_shape", {8, 8}}, {"strides", {8, 8}}}))
      .Message(1, Node("Conv", {"pooled", "W", "B"}, "conv", {{"kernel_shape", {1, 1}}}))
      .Message(1, Node("Add", {"conv", "grid"}, "cells"))
      .Message(1, Node("Reshape", {"cells", "shape"}, v5 ? "flat" : "output0"));
  if (v5) graph.Message(1, Node("Transpose", {"flat"}, "output0", {{"perm", {0, 2, 1}}}));
  graph.Bytes(2, "tiny_yolo")
      .Message(5, Tensor("W", {channels, 3, 1, 1}, 1, RawBytes(weights)))
      .Message(5, Tensor("B", {channels}, 1, RawBytes(biases)))
      .Message(5, Tensor("grid", {1, channels, 8, 8}, 1, RawBytes(grid)))
      .Message(5, Tensor("shape", {3}, 7, RawBytes(std::vector<std::int64_t>{1, channels, 64})))
      .Message(11, Value("images", {1, 3, 64, 64}))
      .Message(12, Value("output0", v5 ? std::vector<std::int64_t>{1, 64, channels}
                                       : std::vector<std::int64_t>{1, channels, 64}));
  // ModelProto: ir_version 1, producer_name 2, graph 7, opset_import 8 (domain 1, version 2).
  Proto model;
  model.Varint(1, 6).Bytes(2, "roomslam-test").Message(7, graph).Message(8, Proto().Bytes(1, "").Varint(2, 11));
  std::ofstream(path, std::ios::binary) << model.bytes();
}

// A white 128x64 image with a red rectangle at u 32..95, v 16..47. Letterboxed into the 64x64
// input it is scaled by 0.5 and centred between grey bars 16 pixels high: the rectangle covers
// input x 16..47 and y 24..39, so the cells of columns 2 to 5 and rows 3 and 4 are all red.
ColorImage WideImage() { return RedRectangle(128, 64, 32, 96, 16, 48); }

TEST_F(YoloTest, OnnxExportsOfYolov5AndYolov8AreLetterboxedAndDecoded) {
  for (const OnnxLayout layout : {OnnxLayout::kYolov5, OnnxLayout::kYolov8}) {
    const bool v5 = layout == OnnxLayout::kYolov5;
    SCOPED_TRACE(v5 ? "YOLOv5 layout" : "YOLOv8 layout");
    const auto model = dir_ / (v5 ? "tiny_v5.onnx" : "tiny_v8.onnx");
    WriteOnnx(model, layout);
    DetectorOptions options = options_;
    options.model = model.string();
    options.model_config.clear();
    YoloDetector detector(options);
    const std::vector<Detection> detections = detector.Detect(WideImage());
    // Eight cells, each its own box: they touch without overlapping, nothing is suppressed.
    // Mapped back through the letterbox (x / 0.5, (y - 16) / 0.5), the cells at input x 20, 28,
    // 36, 44 and y 28, 36 are centred at image x 40, 56, 72, 88 and y 24, 40, 16 x 16 image
    // pixels. Stretched instead, the rectangle would fill rows 2 to 5.
    ASSERT_EQ(detections.size(), 8u);
    std::set<std::pair<int, int>> centres;
    for (const Detection& d : detections) {
      EXPECT_EQ(d.class_name, "chair");
      EXPECT_NEAR(d.score, 1.0, 1e-4);
      EXPECT_NEAR(d.x_max - d.x_min, 16.0, 1e-3);
      EXPECT_NEAR(d.y_max - d.y_min, 16.0, 1e-3);
      centres.insert({static_cast<int>(std::lround(0.5 * (d.x_min + d.x_max))),
                      static_cast<int>(std::lround(0.5 * (d.y_min + d.y_max)))});
    }
    const std::set<std::pair<int, int>> expected = {{40, 24}, {56, 24}, {72, 24}, {88, 24},
                                                    {40, 40}, {56, 40}, {72, 40}, {88, 40}};
    EXPECT_EQ(centres, expected);
  }
}

TEST_F(YoloTest, ABrokenOnnxFileNamesTheFile) {
  testing::WriteText(dir_ / "broken.onnx", "not a protobuf");
  DetectorOptions options = options_;
  options.model = (dir_ / "broken.onnx").string();
  try {
    YoloDetector detector(options);
    FAIL();
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("broken.onnx"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace roomslam
