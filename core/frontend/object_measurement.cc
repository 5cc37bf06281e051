#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/frontend/internal/organized_cloud.h"

namespace roomslam::frontend_internal {
namespace {

double Percentile(std::vector<double> values, double q) {
  const std::size_t k = static_cast<std::size_t>(q * static_cast<double>(values.size() - 1));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

// The pixel spacing of the grid a box is read on: a fixed angle (sample_spacing_deg), so that
// the count of points, and so min_points, means the same at any image size.
int SampleStep(const CameraIntrinsics& camera, const ObjectMeasurementOptions& options) {
  return std::max(1, static_cast<int>(std::lround(camera.PixelsForAngle(options.sample_spacing_deg * kDegree))));
}

bool InBox(const Detection& box, int u, int v) {
  return u >= box.x_min && u <= box.x_max && v >= box.y_min && v <= box.y_max;
}

// The median depth of the readings in columns [u_from, u_to] and rows [v_from, v_to] that lie
// within `candidate`'s cuboid; 0 if there are none.
double DepthInColumns(const Frame& frame, const ObjectCandidate& candidate, int u_from, int u_to, int v_from,
                      int v_to) {
  const int width = frame.width, height = frame.height;
  std::vector<double> depths;
  for (int v = std::max(0, v_from); v <= std::min(height - 1, v_to); ++v) {
    for (int u = std::max(0, u_from); u <= std::min(width - 1, u_to); ++u) {
      const float z = frame.Depth(static_cast<std::size_t>(v) * width + u);
      if (z >= candidate.front - 0.05 && z <= candidate.front + candidate.depth_m) depths.push_back(z);
    }
  }
  return depths.empty() ? 0.0 : Percentile(std::move(depths), 0.5);
}

}  // namespace

double HiddenBeside(const Frame& frame, const ObjectCandidate& candidate,
                    const std::vector<const ObjectCandidate*>& others) {
  const Detection& box = candidate.box;
  const double box_width = box.x_max - box.x_min, box_height = box.y_max - box.y_min;
  if (box_width <= 0.0 || box_height <= 0.0) return 0.0;
  const double metres_per_pixel = candidate.width_m / box_width;
  const int probe = std::max(3, frame.width / 60);
  const int border = static_cast<int>(std::ceil(candidate.border_px));
  double hidden_px = 0.0;
  for (const int side : {-1, 1}) {
    const int edge = static_cast<int>(std::lround(side < 0 ? box.x_min : box.x_max));
    const double outside = edge + side * border;
    double widest = 0.0;
    for (const ObjectCandidate* other : others) {
      const Detection& o = other->box;
      const int v_from = static_cast<int>(std::ceil(std::max(o.y_min, box.y_min)));
      const int v_to = static_cast<int>(std::floor(std::min(o.y_max, box.y_max)));
      if (o.x_min > outside || o.x_max < outside || v_to - v_from < 0.3 * box_height) continue;
      // Where the two boxes meet, the other object hides this one unless it lies clearly behind.
      const int inner = edge - side * border, outer = edge + side * border;
      const double own = DepthInColumns(frame, candidate, std::min(inner, inner - side * probe),
                                        std::max(inner, inner - side * probe), v_from, v_to);
      const double beside = DepthInColumns(frame, *other, std::min(outer, outer + side * probe),
                                           std::max(outer, outer + side * probe), v_from, v_to);
      if (own <= 0.0 || beside <= 0.0 || beside > own + 0.1) continue;
      widest = std::max(widest, side < 0 ? box.x_min - o.x_min : o.x_max - box.x_max);
    }
    hidden_px += widest;
  }
  return hidden_px * metres_per_pixel;
}

std::optional<ObjectCandidate> CollectObjectPoints(const Frame& frame, const Detection& box,
                                                   const CameraIntrinsics& camera,
                                                   const std::vector<WallMeasurement>& walls,
                                                   const std::vector<const Detection*>& others,
                                                   const ObjectMeasurementOptions& options) {
  if (box.score < options.min_score) return std::nullopt;
  const int width = frame.width, height = frame.height;
  const double min_box = camera.PixelsForAngle(options.min_box_deg * kDegree);
  if (box.x_max - box.x_min < min_box || box.y_max - box.y_min < min_box) return std::nullopt;
  // The box's inner part: its jittered sides and the background around the object stay out.
  // Little is trimmed at the top, where the far part of a table or bench top appears.
  const double margin_u = options.box_margin * (box.x_max - box.x_min);
  const double margin_v = 0.3 * options.box_margin * (box.y_max - box.y_min);
  ObjectCandidate c;
  c.box = box;
  c.border_px = camera.PixelsForAngle(options.border_margin_deg * kDegree);
  // A box cut by the left or right image border shows part of the object's width: its points
  // would place the object off-centre. A box cut at the bottom or the top still spans the
  // object's width (a near object's foot or a tall one's top leaves the view): it is measured,
  // without reading the top it may not show. Not in the paper.
  const double border = c.border_px;
  c.measurable = box.x_min >= border && box.x_max <= width - 1 - border;
  c.top_cut = box.y_min < border;
  c.bottom_cut = box.y_max > height - 1 - border;
  c.u0 = std::clamp(static_cast<int>(std::ceil(box.x_min + margin_u)), 0, width - 1);
  c.u1 = std::clamp(static_cast<int>(std::floor(box.x_max - margin_u)), 0, width - 1);
  c.v0 = std::clamp(static_cast<int>(std::ceil(box.y_min + margin_v)), 0, height - 1);
  c.v1 = std::clamp(static_cast<int>(std::floor(box.y_max - margin_v)), 0, height - 1);
  if (c.u1 < c.u0 || c.v1 < c.v0) return std::nullopt;
  std::vector<double> own_depths;
  // The walls' normals, once: a wall's sine and cosine for every pixel cost more than the rest.
  std::vector<std::pair<Eigen::Vector2d, double>> wall_lines;
  for (const WallMeasurement& w : walls) wall_lines.emplace_back(w.line.normal(), w.line.rho);
  const int step = SampleStep(camera, options);
  for (int v = c.v0; v <= c.v1; v += step) {
    for (int u = c.u0; u <= c.u1; u += step) {
      const std::size_t i = static_cast<std::size_t>(v) * width + u;
      if (!frame.Valid(i)) continue;
      const Eigen::Vector3f p = frame.Point(i);
      if (p.z() < 0.03f) continue;  // the floor is not the object
      bool on_wall = false;         // nor is the wall behind it (not in the paper)
      const Eigen::Vector2d xy(p.x(), p.y());
      for (const auto& [normal, rho] : wall_lines) {
        on_wall = on_wall || std::fabs(normal.dot(xy) - rho) < options.wall_exclusion_m;
      }
      if (on_wall) continue;
      c.pixels.push_back(i);
      c.depths.push_back(frame.Depth(i));
      bool shared = false;
      for (const Detection* o : others) shared = shared || InBox(*o, u, v);
      if (!shared) own_depths.push_back(frame.Depth(i));
    }
  }
  if (static_cast<int>(c.pixels.size()) < options.min_points) return std::nullopt;
  // The front face: a low percentile of the depths (robust to a few stray nearer points), read
  // where no other box overlaps when enough of the box is its own: a chair before a table
  // would otherwise give the table the chair's front.
  std::vector<double> depths(c.depths.begin(), c.depths.end());
  c.front_from_own = static_cast<int>(own_depths.size()) >= options.min_points;
  c.front = Percentile(c.front_from_own ? own_depths : depths, 0.1);
  // Far away, depth noise grows and the object's back may lie beyond the sensor's range.
  c.measurable = c.measurable && c.front <= options.max_distance_m;
  c.width_m = (box.x_max - box.x_min) * c.front / camera.fx;
  // The cuboid behind the front face, deep enough for an object seen end-on.
  c.depth_m = std::clamp(2.0 * c.width_m, options.min_cuboid_depth_m, options.max_cuboid_depth_m);
  return c;
}

bool ObjectCandidate::Claims(std::size_t pixel, int width, float depth) const {
  const int u = static_cast<int>(pixel % static_cast<std::size_t>(width));
  const int v = static_cast<int>(pixel / static_cast<std::size_t>(width));
  // A detector's box sides are only known to a few pixels (about the border margin): the
  // object's fringe outside its box is still its own, not the farther object's behind it.
  const double grow_u = 0.5 * border_px + 0.1 * (box.x_max - box.x_min);
  const double grow_v = 0.5 * border_px + 0.1 * (box.y_max - box.y_min);
  return u >= box.x_min - grow_u && u <= box.x_max + grow_u && v >= box.y_min - grow_v &&
         v <= box.y_max + grow_v && depth >= front - 0.05 && depth <= front + depth_m;
}

namespace {

// Something nearer just beside the box (a door frame, a wall's end, another object) hides part
// of the object, which would pull its centre sideways, as the image border does; a detector's
// box may show only the visible part. Not in the paper. Columns from just inside each side of
// the box to a little outside it are probed, since the box's sides are only known to a few
// pixels. A nearer object inside the box is left out by CollectVisiblePoints instead.
bool SideHidden(const Frame& frame, const ObjectCandidate& candidate) {
  const int width = frame.width;
  const int probe = std::max(3, width / 60);
  for (const int side : {-1, 1}) {
    const double edge = side < 0 ? candidate.box.x_min : candidate.box.x_max;
    for (int offset = -1; offset <= 2 * probe; ++offset) {
      const int u = static_cast<int>(std::lround(edge)) + side * offset;
      if (u < 0 || u >= width) continue;
      int nearer = 0, rows = 0;
      for (int v = candidate.v0; v <= candidate.v1; ++v, ++rows) {
        const std::size_t i = static_cast<std::size_t>(v) * width + u;
        const float z = frame.Depth(i);
        nearer += z > 0.0f && z < candidate.front - 0.15;
      }
      if (rows > 0 && nearer > 0.3 * rows) return true;
    }
  }
  return false;
}

// The candidate's points within its cuboid that no nearer detected object claims.
struct VisiblePoints {
  std::vector<Eigen::Vector2d> xy;
  std::vector<double> heights;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
};

VisiblePoints CollectVisiblePoints(const Frame& frame, const ObjectCandidate& candidate,
                                   const std::vector<const ObjectCandidate*>& occluders) {
  const int width = frame.width;
  VisiblePoints visible;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (std::size_t k = 0; k < candidate.pixels.size(); ++k) {
    const float depth = candidate.depths[k];
    if (depth < candidate.front - 0.05 || depth > candidate.front + candidate.depth_m) continue;
    // A nearer detected object overlapping this box keeps its own points (a chair before a table).
    bool occluded = false;
    for (const ObjectCandidate* o : occluders) occluded = occluded || o->Claims(candidate.pixels[k], width, depth);
    if (occluded) continue;
    const Eigen::Vector3f p = frame.Point(candidate.pixels[k]);
    visible.xy.emplace_back(p.x(), p.y());
    visible.heights.push_back(p.z());
    sum += visible.xy.back();
  }
  if (!visible.xy.empty()) visible.centroid = sum / static_cast<int>(visible.xy.size());
  return visible;
}

// How deep an object showing a single face is along the view: as deep as it is wide, within
// furniture-like bounds, unless its class's typical footprint says which side faces the camera.
// A face nearer the footprint's short side than its long one is an end (a bed's foot: the bed
// reaches its length back), else a long side (a sofa's front: its width back). A face much
// narrower than the short side is no whole side of such an object (a chair's box given the
// class sofa, a sliver cut by the image border): the footprint does not apply. Not in the paper.
double LoneFaceDepth(const ObjectCandidate& candidate, const ObjectMeasurementOptions& options) {
  constexpr double kNarrowest = 0.7;  // of the short side: a whole side, however the box jitters
  const double face = candidate.width_m;
  if (candidate.footprint && face >= kNarrowest * candidate.footprint->width_m) {
    const ClassFootprint& f = *candidate.footprint;
    return face < 0.5 * (f.length_m + f.width_m) ? f.length_m : f.width_m;
  }
  return std::clamp(face, options.min_cuboid_depth_m, options.max_guessed_depth_m);
}

// Where the object's centre lies, and how deep the object is along the view.
struct PlacedCentre {
  Eigen::Vector2d centre;
  Eigen::Vector2d view;  // unit direction from the camera to the points' centroid
  double object_depth = 0.0;
  double top_resolution = 0.0;  // along the view, of a top that was read
};

// The points lie on the surfaces facing the camera, so their centroid sits in front of the
// object's centre (by about 0.25 m for a chair). The centre along the view is placed from what
// the points show instead: where the camera looks down on the top, halfway along the top;
// where two sides recede from a front corner, at the sides' far end (a box's centre lines up
// with its side corners); behind a lone face, half the depth LoneFaceDepth gives. Not in the
// paper, which takes the centroid.
PlacedCentre PlaceCentre(const VisiblePoints& visible, const ObjectCandidate& candidate,
                         const SensorSetup& sensor, const ObjectMeasurementOptions& options) {
  const Eigen::Vector3d camera_position = sensor.camera_in_base.translation();
  const Eigen::Vector2d camera_xy = camera_position.head<2>();
  PlacedCentre placed;
  const Eigen::Vector2d view = (visible.centroid - camera_xy).normalized();
  placed.view = view;
  const Eigen::Vector2d side(-view.y(), view.x());
  std::vector<double> along, across;
  for (const auto& p : visible.xy) {
    along.push_back((p - camera_xy).dot(view));
    across.push_back((p - camera_xy).dot(side));
  }
  const double near = Percentile(along, 0.03), far = Percentile(along, 0.97);
  const double top = Percentile(visible.heights, 0.98);
  std::vector<double> top_along;
  for (std::size_t k = 0; k < visible.xy.size(); ++k) {
    if (visible.heights[k] > top - 0.04) top_along.push_back(along[k]);
  }
  double centre_along = 0.0;
  // The top is read on sample rows a fixed angle apart: where the camera looks down on it from
  // `drop` above, one row spans about along^2 angle / drop of it, and the far edge is known to
  // about a row. At a shallow view (a low top seen from afar, a camera close to the top's height)
  // a row spans so much that the top says little: it is read only where a row spans at most
  // max_top_resolution_m, and the row's span adds to the uncertainty along the view. Not in the
  // paper.
  const double drop = camera_position.z() - top;
  double top_depth = 0.0;
  if (!candidate.top_cut && drop > 0.0 && top_along.size() >= 15) {
    const double far_top = Percentile(top_along, 0.97);
    const double row_angle = SampleStep(sensor.camera, options) / sensor.camera.fy;
    const double resolution = far_top * far_top * row_angle / drop;
    if (resolution <= options.max_top_resolution_m) {
      top_depth = far_top - Percentile(top_along, 0.03);
      placed.top_resolution = resolution;
    }
  }
  if (top_depth >= 0.15) {
    placed.object_depth = top_depth;
    centre_along = near + 0.5 * top_depth;
  } else if (far - near >= 0.3 * candidate.width_m) {
    placed.object_depth = 2.0 * (far - near);
    centre_along = far;
  } else {
    placed.object_depth = LoneFaceDepth(candidate, options);
    centre_along = near + 0.5 * placed.object_depth;
  }
  // Sideways, the centre lies on the bearing of the box's middle column, which a detected object
  // hiding part of this one inside its box does not move, unlike the points' median.
  const CameraIntrinsics& camera = sensor.camera;
  const double u_mid = 0.5 * (candidate.box.x_min + candidate.box.x_max);
  const double v_mid = 0.5 * (candidate.box.y_min + candidate.box.y_max);
  const Eigen::Vector3d ray = sensor.camera_in_base.linear() *
                              Eigen::Vector3d((u_mid - camera.cx) / camera.fx, (v_mid - camera.cy) / camera.fy, 1.0);
  Eigen::Vector2d bearing = ray.head<2>();
  placed.centre = camera_xy + centre_along * view + Percentile(across, 0.5) * side;
  if (bearing.norm() > 1e-6 && bearing.normalized().dot(view) > 0.5) {
    bearing.normalize();
    placed.centre = camera_xy + (centre_along / bearing.dot(view)) * bearing;
  }
  return placed;
}

}  // namespace

std::optional<ObjectMeasurement> MeasureObject(const Frame& frame, const ObjectCandidate& candidate,
                                               const std::vector<const ObjectCandidate*>& occluders,
                                               const SensorSetup& sensor,
                                               const ObjectMeasurementOptions& options) {
  if (SideHidden(frame, candidate)) return std::nullopt;
  const VisiblePoints visible = CollectVisiblePoints(frame, candidate, occluders);
  const int count = static_cast<int>(visible.xy.size());
  if (count < options.min_points) return std::nullopt;
  const PlacedCentre placed = PlaceCentre(visible, candidate, sensor, options);

  Eigen::Matrix2d spread = Eigen::Matrix2d::Zero();
  for (const auto& p : visible.xy) spread += (p - visible.centroid) * (p - visible.centroid).transpose();
  spread /= count;

  ObjectMeasurement m;
  m.class_name = candidate.box.class_name;
  m.score = candidate.box.score;
  m.box = candidate.box;
  m.points = count;
  m.width_m = candidate.width_m;
  m.position = placed.centre;
  // Floor the spread: a flat face seen edge-on would otherwise claim certainty along the view;
  // the guess of the depth behind the front adds its own uncertainty along the view.
  const double floor = options.min_sigma_m * options.min_sigma_m;
  Eigen::Matrix2d covariance = 0.5 * (spread + spread.transpose());
  covariance += (std::pow(0.25 * placed.object_depth, 2) + std::pow(0.5 * placed.top_resolution, 2)) * placed.view *
                placed.view.transpose();
  covariance.diagonal() = covariance.diagonal().cwiseMax(floor);
  if (covariance.determinant() < floor * floor) covariance += floor * Eigen::Matrix2d::Identity();
  m.point_covariance = covariance;
  // Paper, Section III-C: dimensions twice the point standard deviation, variances twice the
  // dimensions, no correlation.
  const Eigen::Vector2d dimensions = 2.0 * covariance.diagonal().cwiseSqrt();
  m.rigid_covariance = (2.0 * dimensions).asDiagonal();
  // A box cut at the top or bottom shows the object only in part, and a near one at that: its
  // centre is placed less surely than from a whole view (off by 0.1 to 0.2 m in simulated
  // runs). It still finds and maps objects seen only from close by, but weighs little in the
  // optimisation. Not in the paper.
  if (candidate.top_cut || candidate.bottom_cut) {
    m.point_covariance *= options.cut_box_sigma_scale * options.cut_box_sigma_scale;
  }
  // What a box beside the object may hide moves the centre by up to half of it, either way: the
  // measurement weighs less in the optimisation, but is associated as any other (a wider gate
  // would take in the next chair along a table).
  m.point_covariance += std::pow(0.5 * options.hidden_beside_sigma_scale * candidate.hidden_beside_m, 2) *
                        Eigen::Matrix2d::Identity();
  return m;
}

}  // namespace roomslam::frontend_internal
