#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/common/pose2.h"
#include "core/types/detection.h"
#include "core/io/bag_topics.h"
#include "core/io/image.h"
#include "core/io/sensor.h"
#include "core/io/tum_trajectory.h"

namespace roomslam {

// How to open a sequence folder that lacks some of roomslam's own files (a real TUM sequence).
struct SequenceOptions {
  std::string camera_preset;                  // used when there is no sequence.json
  std::filesystem::path odometry_file;        // replaces odometry.txt when set
  std::filesystem::path detections_file;      // replaces detections.txt when set
  // Replaces groundtruth.txt when set: TUM format (the camera, as TUM's files describe it) or MIT
  // Stata's `t_us,x,y,theta` (the robot base).
  std::filesystem::path groundtruth_file;
  BagTopics topics;                           // a bag's topics, where not found by layout
  std::optional<Eigen::Isometry3d> extrinsics;  // the camera's mounting, over sequence.json or tf
  double association_tolerance_s = 0.02;      // rgb/depth and pose look-ups, as TUM's tools
  double interpolation_max_gap_s = 0.2;       // poses are interpolated across shorter gaps
};

// One frame: a colour image and the depth image nearest in time, with the robot's odometry at
// the depth image's time and (when the sequence has it) ground truth at the colour image's.
struct SequenceFrame {
  int index = 0;
  double timestamp = 0.0;       // of the colour image
  double depth_timestamp = 0.0;
  std::filesystem::path rgb_path, depth_path;
  Pose2 odometry;               // planar odometry reading z_r|i, in the odometry's frame
  std::optional<Pose2> groundtruth_base;  // planar ground-truth pose of the robot base
  std::vector<Detection> detections;      // from detections.txt, when present
};

class BagFrames;

// A sequence: a folder in the TUM RGB-D layout (docs: formats.md), or a ROS1 bag. Open() reads
// and checks every index file (a bag's every message header) up front, so that bad input fails
// before any output is written; images are read one frame at a time by the caller.
class Sequence {
 public:
  // A folder, or a file that is a bag.
  static Sequence Open(const std::filesystem::path& folder_or_bag, const SequenceOptions& options);
  static Sequence OpenBag(const std::filesystem::path& bag, const SequenceOptions& options);

  // The folder, or the bag file.
  const std::filesystem::path& folder() const { return folder_; }
  bool is_bag() const { return bag_ != nullptr; }
  const SensorSetup& sensor() const { return sensor_; }
  const std::vector<SequenceFrame>& frames() const { return frames_; }
  // groundtruth.txt as read (empty when absent), in the frame sensor().groundtruth_frame says.
  const std::vector<StampedPose>& groundtruth() const { return groundtruth_; }
  bool has_detections() const { return has_detections_; }
  // Number of colour images dropped: no depth within the tolerance, or outside the odometry.
  int dropped_frames() const { return dropped_frames_; }
  // Of those, the ones with a depth partner but no odometry reading near their time.
  int dropped_without_odometry() const { return dropped_without_odometry_; }
  // Detector boxes dropped beyond kMaxBoxesPerFrame (detections_file.h), the lowest scored of their
  // frames, and the number of frames that had too many.
  long dropped_boxes() const { return dropped_boxes_; }
  int frames_with_dropped_boxes() const { return frames_with_dropped_boxes_; }

  // Replaces the camera's mounting on the base (calibrated from the floor, say); `source` says
  // where it came from, for messages and file headers.
  void SetMounting(const Eigen::Isometry3d& camera_in_base, const std::string& source);

  // Reads and checks the frame's images (bit depth, size against the intrinsics).
  DepthImage ReadDepth(const SequenceFrame& frame) const;
  ColorImage ReadColor(const SequenceFrame& frame) const;
  // The same into images whose buffers are reused from frame to frame.
  void ReadDepth(const SequenceFrame& frame, DepthImage* depth) const;
  void ReadColor(const SequenceFrame& frame, ColorImage* color) const;

 private:
  // Reads options.groundtruth_file, setting the sensor's groundtruth_frame to what it describes.
  void LoadGroundTruthFile(const SequenceOptions& options);
  // Gives each detection in the file to the frame nearest in time, within the tolerance.
  void AttachDetections(const std::filesystem::path& path, double tolerance_s);
  // Throws InputError naming the image when it is not of the camera's size.
  void CheckImageSize(const SequenceFrame& frame, bool depth, int width, int height) const;
  std::vector<std::pair<std::size_t, std::size_t>> AddFrames(const std::vector<double>& rgb_times,
                                                             const std::vector<double>& depth_times,
                                                             const std::vector<StampedPose>& odometry,
                                                             const SequenceOptions& options);

  std::filesystem::path folder_;
  std::shared_ptr<const BagFrames> bag_;  // a bag's images, by frame
  SensorSetup sensor_;
  std::vector<SequenceFrame> frames_;
  std::vector<StampedPose> groundtruth_;
  bool has_detections_ = false;
  int dropped_frames_ = 0;
  int dropped_without_odometry_ = 0;
  long dropped_boxes_ = 0;
  int frames_with_dropped_boxes_ = 0;
};

// One `timestamp path` line of rgb.txt or depth.txt.
struct ImageIndexEntry {
  double timestamp = 0.0;
  std::string path;
  int line = 0;
};
// The entries of a sequence folder that roomslam writes (simulate, import): an existing folder
// holding anything else is not replaced.
const std::vector<std::string>& SequenceFolderEntries();

// Reads rgb.txt or depth.txt; timestamps must increase, and image paths must stay inside the
// folder.
std::vector<ImageIndexEntry> ReadImageIndex(const std::filesystem::path& path);

// TUM's associate.py: pairs (first index, second index) whose timestamps differ by less than
// `tolerance`, each entry used at most once, closest pairs first; sorted by the first index.
std::vector<std::pair<std::size_t, std::size_t>> AssociateTimestamps(
    const std::vector<double>& first, const std::vector<double>& second, double tolerance);

// The pose at time `t` from a sorted trajectory: interpolated between neighbours less than
// `max_gap` apart, else the nearest sample within `tolerance`; nullopt when neither exists.
std::optional<Eigen::Isometry3d> PoseAtTime(const std::vector<StampedPose>& trajectory, double t,
                                            double tolerance, double max_gap);

}  // namespace roomslam
