#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <opencv2/core.hpp>
#include <opencv2/dnn.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "core/common/assets.h"
#include "core/common/error.h"
#include "core/common/input_file.h"
#include "core/frontend/object_detector.h"

namespace roomslam {
namespace {

std::vector<std::string> ReadClassNames(const std::string& path) {
  std::istringstream text;
  if (path.empty()) {
    text.str(std::string(BundledAsset("classes/coco.names")));
  } else {
    text.str(ReadInputFile(path, kMaxSettingsFileBytes));
  }
  std::vector<std::string> names;
  for (std::string line; std::getline(text, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!line.empty()) names.push_back(line);
  }
  if (names.empty()) throw InputError(path.empty() ? "coco.names" : path, 0, "no class names");
  return names;
}

// One candidate box in original image pixels before suppression.
struct Candidate {
  cv::Rect2d box;
  float score;
  int class_id;
};

// How the image was fitted into the network's square input: input pixel = image pixel * scale +
// pad. Darknet's models (AlexeyAB's, letter_box=0) take the image stretched; YOLOv5 and YOLOv8
// take it letterboxed: scaled to fit, its aspect kept, centred on grey (114) bars.
struct InputFit {
  double scale_x = 1.0, scale_y = 1.0, pad_x = 0.0, pad_y = 0.0;
  double ImageX(double x) const { return (x - pad_x) / scale_x; }
  double ImageY(double y) const { return (y - pad_y) / scale_y; }
};

cv::Mat FitToInput(const cv::Mat& rgb, int input, bool letterbox, InputFit* fit) {
  if (!letterbox) {
    fit->scale_x = static_cast<double>(input) / rgb.cols;
    fit->scale_y = static_cast<double>(input) / rgb.rows;
    return cv::dnn::blobFromImage(rgb, 1.0 / 255.0, cv::Size(input, input), cv::Scalar(), false, false, CV_32F);
  }
  const double scale = std::min(static_cast<double>(input) / rgb.cols, static_cast<double>(input) / rgb.rows);
  const int width = std::clamp(static_cast<int>(std::lround(rgb.cols * scale)), 1, input);
  const int height = std::clamp(static_cast<int>(std::lround(rgb.rows * scale)), 1, input);
  cv::Mat resized;
  cv::resize(rgb, resized, cv::Size(width, height), 0, 0, cv::INTER_LINEAR);
  const int left = (input - width) / 2, top = (input - height) / 2;
  cv::Mat boxed;
  cv::copyMakeBorder(resized, boxed, top, input - height - top, left, input - width - left, cv::BORDER_CONSTANT,
                     cv::Scalar(114, 114, 114));
  fit->scale_x = static_cast<double>(width) / rgb.cols;
  fit->scale_y = static_cast<double>(height) / rgb.rows;
  fit->pad_x = left, fit->pad_y = top;
  return cv::dnn::blobFromImage(boxed, 1.0 / 255.0, cv::Size(), cv::Scalar(), false, false, CV_32F);
}

// Reads the rows of one output blob. Darknet's region layers give a 2D [N, 5 + C] blob with
// normalised centre/size, objectness and objectness-weighted class scores; YOLOv5 ONNX gives
// [1, N, 5 + C] in input pixels; YOLOv8 ONNX gives [1, 4 + C, N] in input pixels, no objectness.
void Decode(const cv::Mat& blob, int classes, const InputFit& fit, int input, double threshold,
            std::vector<Candidate>* out) {
  cv::Mat rows;
  bool normalised = false, objectness = true;
  if (blob.dims == 2) {
    rows = blob;
    normalised = true;
  } else if (blob.dims == 3 && blob.size[0] == 1) {
    const cv::Mat m(blob.size[1], blob.size[2], CV_32F, const_cast<void*>(static_cast<const void*>(blob.ptr<float>())));
    if (blob.size[1] == 4 + classes && blob.size[2] != 5 + classes) {
      rows = m.t();
      objectness = false;
    } else if (blob.size[2] == 5 + classes) {
      rows = m;
    } else if (blob.size[2] == 4 + classes) {
      rows = m;
      objectness = false;
    } else {
      return;
    }
  } else {
    return;
  }
  const int first_class = objectness ? 5 : 4;
  if (rows.cols < first_class + classes) return;
  for (int r = 0; r < rows.rows; ++r) {
    const float* row = rows.ptr<float>(r);
    const cv::Mat scores(1, classes, CV_32F, const_cast<float*>(row + first_class));
    cv::Point best;
    double best_score = 0;
    cv::minMaxLoc(scores, nullptr, &best_score, nullptr, &best);
    if (objectness && !normalised) best_score *= row[4];  // YOLOv5: class x objectness
    if (best_score < threshold) continue;
    double cx = row[0], cy = row[1], w = row[2], h = row[3];
    if (normalised) cx *= input, cy *= input, w *= input, h *= input;
    const double x0 = fit.ImageX(cx - w / 2), y0 = fit.ImageY(cy - h / 2);
    out->push_back({cv::Rect2d(x0, y0, fit.ImageX(cx + w / 2) - x0, fit.ImageY(cy + h / 2) - y0),
                    static_cast<float>(best_score), best.x});
  }
}

}  // namespace

struct YoloDetector::Impl {
  DetectorOptions options;
  cv::dnn::Net net;
  std::vector<std::string> names;
  std::vector<std::string> outputs;
  bool letterbox = false;  // YOLOv5/YOLOv8 ONNX exports; Darknet's take the image stretched
};

YoloDetector::YoloDetector(const DetectorOptions& options) : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
  impl_->names = ReadClassNames(options.class_names);
  const std::string& model = options.model;
  // OpenCV opens the files by their paths: a FIFO there would block it, /dev/zero feed it for ever.
  CheckInputFile(model, kMaxModelFileBytes);
  try {
    if (model.size() > 5 && model.substr(model.size() - 5) == ".onnx") {
      impl_->net = cv::dnn::readNetFromONNX(model);
      impl_->letterbox = true;
    } else {
      if (options.model_config.empty()) {
        throw InputError(model, 0, "a Darknet .weights model needs its .cfg (detector.model_config)");
      }
      CheckInputFile(options.model_config, kMaxSettingsFileBytes);
      impl_->net = cv::dnn::readNetFromDarknet(options.model_config, model);
    }
  } catch (const cv::Exception& error) {
    throw InputError(model, 0, std::string("OpenCV cannot load this network: ") + error.err);
  }
  if (impl_->net.empty()) throw InputError(model, 0, "OpenCV loaded an empty network");
  impl_->net.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  impl_->net.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
  impl_->outputs = impl_->net.getUnconnectedOutLayersNames();
}

YoloDetector::~YoloDetector() = default;

const std::vector<std::string>& YoloDetector::class_names() const { return impl_->names; }

std::vector<Detection> YoloDetector::Detect(const SequenceFrame&, const ColorImage& image) {
  return Detect(image);
}

std::vector<Detection> YoloDetector::Detect(const ColorImage& image) {
  Impl& s = *impl_;
  const int input = s.options.input_size;
  const cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.rgb.data()));
  // Our images are RGB already, which is what YOLO expects: no channel swap.
  InputFit fit;
  s.net.setInput(FitToInput(rgb, input, s.letterbox, &fit));
  std::vector<cv::Mat> outputs;
  try {
    s.net.forward(outputs, s.outputs);
  } catch (const cv::Exception& error) {
    throw std::runtime_error(std::string("YOLO inference failed: ") + error.err);
  }
  std::vector<Candidate> candidates;
  for (const cv::Mat& out : outputs) {
    Decode(out, static_cast<int>(s.names.size()), fit, input, s.options.score_threshold, &candidates);
  }
  // Non-maximum suppression per class.
  std::map<int, std::vector<int>> by_class;
  for (int i = 0; i < static_cast<int>(candidates.size()); ++i) by_class[candidates[i].class_id].push_back(i);
  std::vector<Detection> detections;
  for (const auto& [class_id, members] : by_class) {
    std::vector<cv::Rect2d> boxes;
    std::vector<float> scores;
    for (const int i : members) boxes.push_back(candidates[i].box), scores.push_back(candidates[i].score);
    std::vector<int> kept;
    cv::dnn::NMSBoxes(boxes, scores, static_cast<float>(s.options.score_threshold),
                      static_cast<float>(s.options.nms_threshold), kept);
    for (const int k : kept) {
      const cv::Rect2d& b = boxes[k];
      Detection d;
      d.class_name = s.names[class_id];
      d.score = scores[k];
      d.x_min = std::max(0.0, b.x);
      d.y_min = std::max(0.0, b.y);
      d.x_max = std::min(image.width - 1.0, b.x + b.width);
      d.y_max = std::min(image.height - 1.0, b.y + b.height);
      if (d.x_max > d.x_min && d.y_max > d.y_min) detections.push_back(d);
    }
  }
  return detections;
}

std::unique_ptr<ObjectDetector> MakeObjectDetector(const DetectorOptions& options,
                                                   const Sequence& sequence) {
  if (options.type == DetectorType::kYolo) return std::make_unique<YoloDetector>(options);
  if (options.type == DetectorType::kNone) return std::make_unique<NoDetector>();
  if (!sequence.has_detections()) {
    std::fprintf(stderr,
                 "roomslam: warning: %s has no detections.txt; no objects will be mapped "
                 "(set detector.type to yolo to detect them)\n",
                 sequence.folder().string().c_str());
    return std::make_unique<NoDetector>();
  }
  return std::make_unique<FileDetector>();
}

}  // namespace roomslam
