#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/types/detection.h"
#include "core/io/image.h"
#include "core/io/sequence.h"
#include "core/frontend/front_end_options.h"

namespace roomslam {

// The object detectors behind one interface (paper, Section III-C): the boxes of a
// detections.txt file (the simulator writes one), YOLO through OpenCV's DNN module, or none.
class ObjectDetector {
 public:
  virtual ~ObjectDetector() = default;
  virtual std::string Name() const = 0;
  virtual std::vector<Detection> Detect(const SequenceFrame& frame, const ColorImage& image) = 0;
};

// Reads the boxes that the sequence's detections.txt gives for the frame.
class FileDetector final : public ObjectDetector {
 public:
  std::string Name() const override { return "detections.txt"; }
  std::vector<Detection> Detect(const SequenceFrame& frame, const ColorImage&) override {
    return frame.detections;
  }
};

class NoDetector final : public ObjectDetector {
 public:
  std::string Name() const override { return "none"; }
  std::vector<Detection> Detect(const SequenceFrame&, const ColorImage&) override { return {}; }
};

// YOLO (v3/v4 Darknet cfg + weights, or a YOLOv5/YOLOv8 ONNX export) through cv::dnn: the
// image is fitted to input_size as the model was trained (stretched for Darknet's, letterboxed on
// grey for the ONNX exports), outputs are decoded (Darknet's [N, 5 + C], YOLOv5's [1, N, 5 + C],
// YOLOv8's [1, 4 + C, N]), boxes below score_threshold dropped, and non-maximum suppression runs
// per class. Loading errors throw InputError naming the file.
class YoloDetector final : public ObjectDetector {
 public:
  explicit YoloDetector(const DetectorOptions& options);
  ~YoloDetector() override;
  std::string Name() const override { return "yolo"; }
  std::vector<Detection> Detect(const SequenceFrame& frame, const ColorImage& image) override;
  // The same on an image alone (for tests and tools).
  std::vector<Detection> Detect(const ColorImage& image);
  const std::vector<std::string>& class_names() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The detector the options ask for. "file" on a sequence without detections.txt gives none,
// with a warning on stderr.
std::unique_ptr<ObjectDetector> MakeObjectDetector(const DetectorOptions& options,
                                                   const Sequence& sequence);

}  // namespace roomslam
