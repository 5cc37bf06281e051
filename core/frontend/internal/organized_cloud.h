#pragma once

// Private to the core's .cc files and tests: the front-end's PCL types.

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstdint>
#include <optional>
#include <vector>

#include "core/types/measurements.h"
#include "core/io/image.h"
#include "core/io/sensor.h"
#include "core/frontend/front_end_options.h"

namespace roomslam::frontend_internal {

// The organised cloud of one depth image, in the robot base frame; a pixel without a valid
// reading holds NaN coordinates. `depth_m` keeps the optical-axis depth of every pixel (0 = none).
struct Frame {
  pcl::PointCloud<pcl::PointXYZRGB> cloud;
  std::vector<float> depth_m;
};

class CloudBuilder {
 public:
  CloudBuilder(const SensorSetup& sensor, const CloudOptions& options);
  void Build(const DepthImage& depth, const ColorImage& color, Frame* frame) const;

 private:
  SensorSetup sensor_;
  CloudOptions options_;
  std::vector<Eigen::Vector3f> rays_;  // per pixel: the base-frame direction of depth 1 m
};

// Paper, Section III-D. `mask` marks pixels to ignore (inside object boxes); it may be empty.
std::vector<WallMeasurement> DetectWalls(const Frame& frame, const std::vector<std::uint8_t>& mask,
                                         const CameraIntrinsics& camera, const WallDetectorOptions& options);

// Paper, Section III-C, in two steps. First the points behind one detection box: the box as
// the front face of a cuboid, its front at a low percentile of the depths, floor points and
// points near a wall seen in the frame left out.
struct ObjectCandidate {
  Detection box;
  int u0 = 0, u1 = 0, v0 = 0, v1 = 0;  // the trimmed box
  std::vector<std::size_t> pixels;
  std::vector<float> depths;
  double front = 0.0;                  // optical-axis depth of the front face
  bool front_from_own = true;          // read where no other box overlaps (else from all)
  double width_m = 0.0;                // the box's width at the front
  double depth_m = 0.0;                // the cuboid's depth
  double border_px = 0.0;              // objects.border_margin_deg in this image's pixels
  // Not measured (cut by a side of the image, or too far) but still an object: its points are
  // kept out of the boxes of objects behind it.
  bool measurable = true;
  bool top_cut = false;                // the box reaches the image's top: the top is not seen
  bool bottom_cut = false;             // the box reaches the image's bottom
  // How much of the object another detected box beside it, not behind it, may hide (metres at
  // the front, both sides summed): see HiddenBeside.
  double hidden_beside_m = 0.0;
  // Whether a pixel at `depth` lies in this candidate's box and cuboid.
  bool Claims(std::size_t pixel, int width, float depth) const;
};
std::optional<ObjectCandidate> CollectObjectPoints(const Frame& frame, const Detection& box,
                                                   const CameraIntrinsics& camera,
                                                   const std::vector<WallMeasurement>& walls,
                                                   const std::vector<const Detection*>& others,
                                                   const ObjectMeasurementOptions& options);

// How much of `candidate` the boxes of `others` beside it may hide, in metres at its front: a
// box reaching past a side of the candidate's box (and overlapping it in height) whose object
// is not clearly behind the candidate where the two boxes meet. A detector's box of a partly
// hidden object covers what is visible, so a chair standing against a table cuts the table's
// box at the chair: its middle, and so the table's centre, moves away from the chair. Where the
// two touch, depth cannot tell which one hides the other, so both are taken as possibly hidden.
// Not in the paper.
double HiddenBeside(const Frame& frame, const ObjectCandidate& candidate,
                    const std::vector<const ObjectCandidate*>& others);

// Then the measurement: the points inside the cuboid not claimed by a nearer candidate
// (`occluders`), projected to the floor; the point and rigid-body covariances.
std::optional<ObjectMeasurement> MeasureObject(const Frame& frame, const ObjectCandidate& candidate,
                                               const std::vector<const ObjectCandidate*>& occluders,
                                               const SensorSetup& sensor,
                                               const ObjectMeasurementOptions& options);

}  // namespace roomslam::frontend_internal
