#include "core/io/sequence.h"

#include <climits>

#include <algorithm>
#include <cmath>

#include "core/common/error.h"
#include "core/common/file_roles.h"
#include "core/io/bag.h"
#include "core/io/detections_file.h"
#include "core/io/internal/bag_frames.h"
#include "core/io/text_table.h"

namespace roomslam {
namespace {

namespace fs = std::filesystem;

Eigen::Isometry3d InterpolateIsometry(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b,
                                      double s) {
  const Eigen::Quaterniond qa(a.rotation()), qb(b.rotation());
  Eigen::Isometry3d result = Eigen::Isometry3d::Identity();
  result.linear() = qa.slerp(s, qb).toRotationMatrix();
  result.translation() = (1.0 - s) * a.translation() + s * b.translation();
  return result;
}

// Whether a path written in a sequence's index names a file inside the sequence's folder: it is
// relative, and no ".." takes it above the folder (checked on the text, before any file is opened).
bool StaysInside(const std::string& relative) {
  const fs::path path(relative);
  if (path.has_root_path()) return false;
  const fs::path normal = path.lexically_normal();
  return normal.empty() || *normal.begin() != "..";
}

SensorSetup LoadSensor(const fs::path& folder, const SequenceOptions& options) {
  const fs::path json = folder / "sequence.json";
  if (fs::exists(json)) return ReadSensorSetup(json);
  if (options.camera_preset.empty()) {
    throw InputError(json.string(), 0,
                     "no such file; for a sequence without one (a real TUM sequence) choose a "
                     "camera preset with --camera fr1|fr2|fr3|ros");
  }
  if (auto preset = CameraPreset(options.camera_preset)) return *preset;
  throw InputError("--camera", 0, "unknown camera preset '" + options.camera_preset +
                                      "' (known: fr1, fr2, fr3, ros)");
}

}  // namespace

const std::vector<std::string>& SequenceFolderEntries() {
  static const std::vector<std::string> entries = {"rgb",         "depth",           "rgb.txt",
                                                   "depth.txt",   "detections.txt", "groundtruth.txt",
                                                   "odometry.txt", "world.json",     "sequence.json"};
  return entries;
}

std::vector<ImageIndexEntry> ReadImageIndex(const fs::path& path) {
  const std::string file = path.string();
  std::vector<ImageIndexEntry> entries;
  ForEachTextRow(path, [&](const TextRow& row) {
    ExpectFieldCount(file, row, 2, "timestamp path");
    ImageIndexEntry entry{ParseTimestamp(file, row, 0), row.fields[1], row.line};
    if (!StaysInside(entry.path)) {
      throw InputError(file, row.line,
                       "the image path '" + QuoteStart(entry.path) +
                           "' leaves the sequence folder (paths are relative to it, without '..' above it)");
    }
    if (!PathFitsFileSystem(entry.path)) {
      throw InputError(file, row.line,
                       "the image path '" + QuoteStart(entry.path) + "' is too long for a file system (a name at most " +
                           std::to_string(NAME_MAX) + " characters)");
    }
    if (!entries.empty() && entry.timestamp <= entries.back().timestamp) {
      throw InputError(file, row.line,
                       "timestamps must increase: " + row.fields[0] + " is not after line " +
                           std::to_string(entries.back().line));
    }
    entries.push_back(std::move(entry));
  });
  return entries;
}

std::vector<std::pair<std::size_t, std::size_t>> AssociateTimestamps(
    const std::vector<double>& first, const std::vector<double>& second, double tolerance) {
  // Candidate pairs inside the tolerance (both lists are sorted, so a sliding window suffices),
  // then greedily the closest, as associate.py does.
  struct Candidate {
    double difference;
    std::size_t i, j;
  };
  std::vector<Candidate> candidates;
  std::size_t start = 0;
  for (std::size_t i = 0; i < first.size(); ++i) {
    while (start < second.size() && second[start] < first[i] - tolerance) ++start;
    for (std::size_t j = start; j < second.size() && second[j] < first[i] + tolerance; ++j) {
      candidates.push_back({std::fabs(first[i] - second[j]), i, j});
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.difference < b.difference; });
  std::vector<bool> used_first(first.size()), used_second(second.size());
  std::vector<std::pair<std::size_t, std::size_t>> matches;
  for (const Candidate& c : candidates) {
    if (used_first[c.i] || used_second[c.j]) continue;
    used_first[c.i] = used_second[c.j] = true;
    matches.emplace_back(c.i, c.j);
  }
  std::sort(matches.begin(), matches.end());
  return matches;
}

std::optional<Eigen::Isometry3d> PoseAtTime(const std::vector<StampedPose>& trajectory, double t,
                                            double tolerance, double max_gap) {
  if (trajectory.empty()) return std::nullopt;
  const auto after = std::lower_bound(
      trajectory.begin(), trajectory.end(), t,
      [](const StampedPose& pose, double time) { return pose.timestamp < time; });
  if (after != trajectory.end() && after->timestamp == t) return after->pose;
  if (after != trajectory.begin() && after != trajectory.end()) {
    const StampedPose& before = *(after - 1);
    const double gap = after->timestamp - before.timestamp;
    if (gap <= max_gap) {
      return InterpolateIsometry(before.pose, after->pose, (t - before.timestamp) / gap);
    }
  }
  const StampedPose* nearest = nullptr;
  if (after != trajectory.end()) nearest = &*after;
  if (after != trajectory.begin()) {
    const StampedPose& before = *(after - 1);
    if (!nearest || t - before.timestamp < nearest->timestamp - t) nearest = &before;
  }
  if (nearest && std::fabs(nearest->timestamp - t) <= tolerance) return nearest->pose;
  return std::nullopt;
}

void Sequence::LoadGroundTruthFile(const SequenceOptions& options) {
  bool describes_base = false;
  groundtruth_ = ReadGroundTruthFile(options.groundtruth_file, &describes_base);
  sensor_.groundtruth_frame = describes_base ? SensorSetup::Frame::kBase : SensorSetup::Frame::kCamera;
}

void Sequence::AttachDetections(const fs::path& path, double tolerance_s) {
  has_detections_ = true;
  std::vector<double> frame_times;
  for (const auto& f : frames_) frame_times.push_back(f.timestamp);
  for (StampedDetection& d : ReadDetectionsFile(path)) {
    const auto it = std::lower_bound(frame_times.begin(), frame_times.end(), d.timestamp);
    std::size_t best = frame_times.size();
    double best_gap = tolerance_s;
    for (auto candidate : {it, it == frame_times.begin() ? it : it - 1}) {
      if (candidate == frame_times.end()) continue;
      const double gap = std::fabs(*candidate - d.timestamp);
      if (gap <= best_gap) best_gap = gap, best = static_cast<std::size_t>(candidate - frame_times.begin());
    }
    if (best < frame_times.size()) frames_[best].detections.push_back(std::move(d.detection));
  }
  for (SequenceFrame& frame : frames_) {
    if (const std::size_t dropped = KeepBestBoxes(&frame.detections)) {
      dropped_boxes_ += static_cast<long>(dropped);
      ++frames_with_dropped_boxes_;
    }
  }
}

std::vector<std::pair<std::size_t, std::size_t>> Sequence::AddFrames(const std::vector<double>& rgb_times,
                                                                    const std::vector<double>& depth_times,
                                                                    const std::vector<StampedPose>& odometry,
                                                                    const SequenceOptions& options) {
  std::vector<std::pair<std::size_t, std::size_t>> kept;
  const Eigen::Isometry3d base_in_camera = sensor_.camera_in_base.inverse();
  for (const auto& [i, j] : AssociateTimestamps(rgb_times, depth_times, options.association_tolerance_s)) {
    // At the depth image's time: the depth is what places the walls and objects.
    const auto odom = PoseAtTime(odometry, depth_times[j], options.association_tolerance_s,
                                 options.interpolation_max_gap_s);
    if (!odom) {
      ++dropped_without_odometry_;
      continue;
    }
    SequenceFrame frame;
    frame.index = static_cast<int>(frames_.size());
    frame.timestamp = rgb_times[i];
    frame.depth_timestamp = depth_times[j];
    frame.odometry = ToPose2(*odom);
    if (const auto gt = PoseAtTime(groundtruth_, frame.timestamp, options.association_tolerance_s,
                                   options.interpolation_max_gap_s)) {
      frame.groundtruth_base =
          ToPose2(sensor_.groundtruth_frame == SensorSetup::Frame::kBase ? *gt : *gt * base_in_camera);
    }
    frames_.push_back(std::move(frame));
    kept.emplace_back(i, j);
  }
  return kept;
}

Sequence Sequence::Open(const fs::path& folder, const SequenceOptions& options) {
  if (fs::is_regular_file(folder) && IsBagFile(folder)) return OpenBag(folder, options);
  if (!fs::is_directory(folder)) {
    throw InputError(folder.string(), 0,
                     fs::exists(folder) ? "is neither a sequence folder nor a ROS1 bag"
                                        : "no such sequence folder or bag");
  }
  Sequence sequence;
  sequence.folder_ = folder;
  sequence.sensor_ = LoadSensor(folder, options);
  if (options.extrinsics) {
    sequence.sensor_.camera_in_base = *options.extrinsics;
    sequence.sensor_.description += ", mounting from --extrinsics";
  }

  const fs::path rgb_txt = folder / "rgb.txt", depth_txt = folder / "depth.txt";
  const std::vector<ImageIndexEntry> rgb = ReadImageIndex(rgb_txt);
  const std::vector<ImageIndexEntry> depth = ReadImageIndex(depth_txt);

  const fs::path odometry_path =
      options.odometry_file.empty() ? folder / "odometry.txt" : options.odometry_file;
  if (!fs::exists(odometry_path)) {
    throw InputError(odometry_path.string(), 0,
                     "no such file; RoomSLAM needs the robot's odometry (pass --odometry FILE "
                     "for a sequence that keeps it elsewhere)");
  }
  const std::vector<StampedPose> odometry = ReadTumTrajectory(odometry_path);
  if (rgb.empty()) throw InputError(rgb_txt.string(), 0, "lists no images: an empty sequence");
  if (depth.empty()) throw InputError(depth_txt.string(), 0, "lists no images: no frame has a depth image");
  if (odometry.empty()) throw InputError(odometry_path.string(), 0, "holds no poses: no frame has odometry");
  if (!options.groundtruth_file.empty()) {
    sequence.LoadGroundTruthFile(options);
  } else if (fs::exists(folder / "groundtruth.txt")) {
    sequence.groundtruth_ = ReadTumTrajectory(folder / "groundtruth.txt");
  }

  std::vector<double> rgb_times, depth_times;
  for (const auto& e : rgb) rgb_times.push_back(e.timestamp);
  for (const auto& e : depth) depth_times.push_back(e.timestamp);
  const auto kept = sequence.AddFrames(rgb_times, depth_times, odometry, options);
  for (std::size_t f = 0; f < kept.size(); ++f) {
    const auto [i, j] = kept[f];
    SequenceFrame& frame = sequence.frames_[f];
    frame.rgb_path = folder / rgb[i].path;
    frame.depth_path = folder / depth[j].path;
    for (const auto& [path, entry, index] :
         {std::tuple{frame.rgb_path, &rgb[i], &rgb_txt}, std::tuple{frame.depth_path, &depth[j], &depth_txt}}) {
      if (!fs::is_regular_file(path)) {
        throw InputError(index->string(), entry->line, "image " + entry->path + " does not exist");
      }
    }
  }
  sequence.dropped_frames_ = static_cast<int>(rgb.size() - sequence.frames_.size());
  if (sequence.frames_.empty()) {
    throw InputError(folder.string(), 0,
                     "no usable frame: no colour image has a depth image and an odometry reading within " +
                         std::to_string(options.association_tolerance_s) + " s");
  }

  if (!options.detections_file.empty()) {
    sequence.AttachDetections(options.detections_file, options.association_tolerance_s);
  } else if (fs::exists(folder / "detections.txt")) {
    sequence.AttachDetections(folder / "detections.txt", options.association_tolerance_s);
  }
  return sequence;
}

void Sequence::SetMounting(const Eigen::Isometry3d& camera_in_base, const std::string& source) {
  sensor_.camera_in_base = camera_in_base;
  sensor_.description += "; mounting " + source;
}

// Both images of a frame have the camera's size: the depth is registered to the colour image,
// pixel for pixel, and the intrinsics are the camera's.
void Sequence::CheckImageSize(const SequenceFrame& frame, bool depth, int width, int height) const {
  if (width == sensor_.camera.width && height == sensor_.camera.height) return;
  const char* what = depth ? "depth" : "colour";
  throw InputError(bag_ ? folder_.string() + ": the " + what + " image at " +
                              std::to_string(depth ? frame.depth_timestamp : frame.timestamp)
                        : (depth ? frame.depth_path : frame.rgb_path).string(),
                   0,
                   "is " + std::to_string(width) + "x" + std::to_string(height) + " but the camera (" +
                       sensor_.description + ") is " + std::to_string(sensor_.camera.width) + "x" +
                       std::to_string(sensor_.camera.height));
}

void Sequence::ReadDepth(const SequenceFrame& frame, DepthImage* depth) const {
  if (bag_) {
    *depth = bag_->ReadDepth(frame.index);
  } else {
    ReadDepthPng(frame.depth_path, depth);
  }
  CheckImageSize(frame, true, depth->width, depth->height);
}

void Sequence::ReadColor(const SequenceFrame& frame, ColorImage* color) const {
  if (bag_) {
    *color = bag_->ReadColor(frame.index);
  } else {
    ReadColorImage(frame.rgb_path, color);
  }
  CheckImageSize(frame, false, color->width, color->height);
}

DepthImage Sequence::ReadDepth(const SequenceFrame& frame) const {
  DepthImage depth;
  ReadDepth(frame, &depth);
  return depth;
}

ColorImage Sequence::ReadColor(const SequenceFrame& frame) const {
  ColorImage color;
  ReadColor(frame, &color);
  return color;
}

}  // namespace roomslam
