#pragma once

// Private to the core's .cc files and tests: the front-end's organised cloud and its steps.

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "core/common/object_class.h"
#include "core/types/measurements.h"
#include "core/io/image.h"
#include "core/io/sensor.h"
#include "core/frontend/front_end_options.h"

namespace roomslam::frontend_internal {

// The organised cloud of one depth image, in the robot base frame, read where it is asked
// for: the front-end reads a few rows, its boxes and a sparse grid, so converting a whole
// 640x480 image (and filling a 10 MB cloud) every frame cost more than everything it does with
// it. `Depth` is a pixel's optical-axis depth (0 = no valid reading), `Point` its base-frame
// point. The frame refers to the depth image it was built from, which must outlive it.
struct Frame {
  int width = 0, height = 0;
  const std::uint16_t* raw = nullptr;  // the depth image's pixels
  int valid_from = 1, valid_to = 0;    // the raw values within the cloud's depth range
  float scale = 0.0f;                  // metres per raw unit
  std::shared_ptr<const std::vector<Eigen::Vector3f>> rays;  // per pixel: the base-frame direction of depth 1 m
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();           // the camera in the base frame

  float Depth(std::size_t pixel) const {
    const int d = raw[pixel];
    return d >= valid_from && d <= valid_to ? static_cast<float>(d) * scale : 0.0f;
  }
  bool Valid(std::size_t pixel) const {
    const int d = raw[pixel];
    return d >= valid_from && d <= valid_to;
  }
  // The base-frame point of a valid pixel.
  Eigen::Vector3f Point(std::size_t pixel) const { return origin + Depth(pixel) * (*rays)[pixel]; }
};

class CloudBuilder {
 public:
  CloudBuilder(const SensorSetup& sensor, const CloudOptions& options);
  // Checks the image's size against the camera's; the frame refers to `depth`.
  void Build(const DepthImage& depth, Frame* frame) const;

 private:
  SensorSetup sensor_;
  float scale_ = 0.0f;
  int valid_from_ = 1, valid_to_ = 0;
  std::shared_ptr<const std::vector<Eigen::Vector3f>> rays_;
};

// Paper, Section III-D. `mask` marks pixels to ignore (inside object boxes); it may be empty.
// `camera_xy`: the camera's position on the floor plane (robot frame), where the rays start.
std::vector<WallMeasurement> DetectWalls(const Frame& frame, const std::vector<std::uint8_t>& mask,
                                         const CameraIntrinsics& camera, const Eigen::Vector2d& camera_xy,
                                         const WallDetectorOptions& options);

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
  // How far off the box's sides may be drawn: the border margin plus objects.border_box_fraction
  // of the box's width, px.
  double slack_px = 0.0;
  // Not measured (cut by a side of the image, or too far) but still an object: its points are
  // kept out of the boxes of objects behind it.
  bool measurable = true;
  bool top_cut = false;                // the box reaches the image's top: the top is not seen
  bool bottom_cut = false;             // the box reaches the image's bottom
  // How near a side lies to the image's border: 1 within border_px (where the box is not
  // measured), falling to 0 at slack_px; 1 where the object's surface runs on from a side to the
  // border. Where above 0, the object may run on past that side (near_border_side: -1 the box's
  // left, 1 its right).
  double near_border = 0.0;
  int near_border_side = 0;
  // How much of the object other detected boxes beside it, not behind it, may hide at each side
  // (metres at the front): see HiddenBeside.
  struct HiddenSides {
    double left_m = 0.0, right_m = 0.0;
    double total_m() const { return left_m + right_m; }
  } hidden_beside;
  // The typical footprint of the box's class, where objects.footprints gives one.
  std::optional<ClassFootprint> footprint;
  // Whether a pixel at `depth` lies in this candidate's box (or its fringe: a detector's box
  // sides are only known to a few pixels) and cuboid.
  bool Claims(std::size_t pixel, int width, float depth) const;
  // Of a class with a footprint, whether the box is less than half the footprint's short side
  // wide: it shows a sliver of its object.
  bool Sliver() const;
  // The share of this candidate's points within its cuboid that `other` claims.
  double ShareClaimedBy(const ObjectCandidate& other, int width) const;
};
// `movers`: candidates of classes never mapped (people): the points they claim are theirs, not
// the box's, wherever the box lies (a person in front of a bookcase beyond the sensor's range
// would otherwise be the bookcase).
std::optional<ObjectCandidate> CollectObjectPoints(const Frame& frame, const Detection& box,
                                                   const CameraIntrinsics& camera,
                                                   const std::vector<WallMeasurement>& walls,
                                                   const std::vector<const Detection*>& others,
                                                   const ObjectMeasurementOptions& options,
                                                   const std::vector<const ObjectCandidate*>& movers = {});

// A box whose points could not be collected (its object nearer than the sensor reads, a person
// passing the camera, or dark or glass) still hides what lies beside it: a candidate without
// pixels, its front where the box's bottom row meets the floor (objects stand on it; a box cut
// at the bottom stands nearer still). None where that row looks above the horizon. Not in the
// paper.
std::optional<ObjectCandidate> UnreadObject(const Detection& box, const SensorSetup& sensor);

// How much of `candidate` the boxes of `others` beside it may hide at its left and its right,
// in metres at its front: a box reaching past a side of the candidate's box, or starting within
// slack_px beyond it (and overlapping it in height), whose object is not clearly behind the
// candidate where the two boxes meet. A detector's box of a partly
// hidden object covers what is visible, so a chair standing against a table cuts the table's
// box at the chair: its middle, and so the table's centre, moves away from the chair. Where the
// two touch, depth cannot tell which one hides the other, so both are taken as possibly hidden.
// An other without pixels (UnreadObject) is as near as its front. Not in the paper.
ObjectCandidate::HiddenSides HiddenBeside(const Frame& frame, const ObjectCandidate& candidate,
                                          const std::vector<const ObjectCandidate*>& others);

// Then the measurement: the points inside the cuboid not claimed by a nearer candidate
// (`occluders`), projected to the floor; the point and rigid-body covariances. `walls`, those
// measured in the frame, bound how deep an object showing one face can be.
std::optional<ObjectMeasurement> MeasureObject(const Frame& frame, const ObjectCandidate& candidate,
                                               const std::vector<const ObjectCandidate*>& occluders,
                                               const std::vector<WallMeasurement>& walls,
                                               const SensorSetup& sensor,
                                               const ObjectMeasurementOptions& options);

}  // namespace roomslam::frontend_internal
