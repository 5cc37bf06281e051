#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Eigenvalues>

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

// Whether pixel (u, v) lies in `box` or its fringe: a detector's box sides are only known to a
// few pixels (about the border margin, `border_px`), so the object's fringe outside its box is
// still its own.
bool InBoxOrFringe(const Detection& box, int u, int v, double border_px) {
  const double grow_u = 0.5 * border_px + 0.1 * (box.x_max - box.x_min);
  const double grow_v = 0.5 * border_px + 0.1 * (box.y_max - box.y_min);
  return u >= box.x_min - grow_u && u <= box.x_max + grow_u && v >= box.y_min - grow_v && v <= box.y_max + grow_v;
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

ObjectCandidate::HiddenSides HiddenBeside(const Frame& frame, const ObjectCandidate& candidate,
                                          const std::vector<const ObjectCandidate*>& others) {
  const Detection& box = candidate.box;
  const double box_width = box.x_max - box.x_min, box_height = box.y_max - box.y_min;
  ObjectCandidate::HiddenSides hidden;
  if (box_width <= 0.0 || box_height <= 0.0) return hidden;
  const double metres_per_pixel = candidate.width_m / box_width;
  const int probe = std::max(3, frame.width / 60);
  const int border = static_cast<int>(std::ceil(candidate.border_px));
  for (const int side : {-1, 1}) {
    const int edge = static_cast<int>(std::lround(side < 0 ? box.x_min : box.x_max));
    double widest = 0.0;
    for (const ObjectCandidate* other : others) {
      const Detection& o = other->box;
      const int v_from = static_cast<int>(std::ceil(std::max(o.y_min, box.y_min)));
      const int v_to = static_cast<int>(std::floor(std::min(o.y_max, box.y_max)));
      if (v_to - v_from < 0.3 * box_height) continue;
      // A box reaching past this side, or starting within the slack of box sides beyond it
      // (both boxes' sides are drawn a few pixels off).
      const double near_side = side < 0 ? o.x_max : o.x_min, far_side = side < 0 ? o.x_min : o.x_max;
      if (side * (far_side - edge) < border || side * (near_side - edge) > candidate.slack_px) continue;
      // Where the two boxes meet, the other object hides this one unless it lies clearly behind.
      const double start = side < 0 ? std::min<double>(o.x_max, edge) : std::max<double>(o.x_min, edge);
      const int inner = edge - side * border, outer = static_cast<int>(std::lround(start)) + side * border;
      const double own = DepthInColumns(frame, candidate, std::min(inner, inner - side * probe),
                                        std::max(inner, inner - side * probe), v_from, v_to);
      const double beside = other->pixels.empty()
                                ? other->front
                                : DepthInColumns(frame, *other, std::min(outer, outer + side * probe),
                                                 std::max(outer, outer + side * probe), v_from, v_to);
      if (own <= 0.0 || beside <= 0.0 || beside > own + 0.1) continue;
      widest = std::max(widest, side < 0 ? box.x_min - o.x_min : o.x_max - box.x_max);
    }
    (side < 0 ? hidden.left_m : hidden.right_m) = widest * metres_per_pixel;
  }
  return hidden;
}

std::optional<ObjectCandidate> UnreadObject(const Detection& box, const SensorSetup& sensor) {
  const CameraIntrinsics& camera = sensor.camera;
  const Eigen::Vector3d pixel_ray((0.5 * (box.x_min + box.x_max) - camera.cx) / camera.fx,
                                  (box.y_max - camera.cy) / camera.fy, 1.0);
  const Eigen::Vector3d ray = sensor.camera_in_base.linear() * pixel_ray;
  const double height = sensor.camera_in_base.translation().z();
  if (ray.z() >= -1e-3 || height <= 0.0) return std::nullopt;
  ObjectCandidate c;
  c.box = box;
  c.front = height / -ray.z();  // the pixel ray's optical-axis depth is its scale
  c.measurable = false;
  return c;
}

// Whether a point lies within `exclusion_m` of one of `walls` (normal, rho).
bool OnWall(const Eigen::Vector2d& xy, const std::vector<std::pair<Eigen::Vector2d, double>>& walls,
            double exclusion_m) {
  for (const auto& [normal, rho] : walls) {
    if (std::fabs(normal.dot(xy) - rho) < exclusion_m) return true;
  }
  return false;
}

// Whether the surface at a side of the box (`side` -1: its left) runs on, unbroken and off the
// floor and the walls seen in the frame (`walls`: normal, rho), from just inside the side to the
// image's border in at least half the rows between v0 and v1 that show it: the object leaves the
// view there, though its box ends short of the border. A cupboard against a wall meets the wall
// without a step in depth, and the wall runs on. Not in the paper.
bool RunsOutOfView(const Frame& frame, const Detection& box, int v0, int v1, int side,
                   const std::vector<std::pair<Eigen::Vector2d, double>>& walls, double wall_exclusion_m) {
  const auto on_object = [&](std::size_t i) {
    const Eigen::Vector3f p = frame.Point(i);
    return p.z() >= 0.05f && !OnWall(Eigen::Vector2d(p.x(), p.y()), walls, wall_exclusion_m);
  };
  constexpr int kLongestGap = 2;  // readings missing in a row
  const int width = frame.width;
  const int side_column = static_cast<int>(std::lround(side < 0 ? box.x_min : box.x_max));
  const int edge = std::clamp(side_column - side, 0, width - 1);
  const int border = side < 0 ? 0 : width - 1;
  int rows = 0, running = 0;
  for (int v = v0; v <= v1; ++v) {
    const std::size_t row = static_cast<std::size_t>(v) * width;
    if (!frame.Valid(row + edge) || !on_object(row + edge)) continue;
    ++rows;
    float last = frame.Depth(row + edge);
    int gap = 0;
    bool runs = true;
    for (int u = edge + side; runs && u != border + side; u += side) {
      const std::size_t i = row + u;
      if (!frame.Valid(i)) {
        runs = ++gap <= kLongestGap;
        continue;
      }
      const float z = frame.Depth(i);
      runs = std::fabs(z - last) <= 0.05f + 0.03f * last * (gap + 1) && on_object(i);
      last = z;
      gap = 0;
    }
    running += runs;
  }
  return rows > 0 && 2 * running >= rows;
}

namespace {

// Something undetected before the object (a kitchen island before a television) hides the lower
// part of its box, and the box's top rows see past it: to the object, the box's depths breaking,
// with an empty stretch of more than kGapM, between the near thing and what the top rows see; or
// to nothing within the depth's reach, the object lying beyond it. The depth from which the
// object's own points begin (infinity: none of them are), or nullopt. A near thing that reaches
// the top rows too (a plant's leaves before the wall behind it, a chair's back before a table) is
// taken to be the object. Not in the paper.
std::optional<float> OccluderCut(const ObjectCandidate& c, int width) {
  constexpr double kGapM = 0.5, kTopRows = 0.2, kNearInTop = 0.05;
  const int top_until = c.v0 + static_cast<int>(kTopRows * (c.v1 - c.v0));
  std::vector<float> top, sorted = c.depths;
  for (std::size_t k = 0; k < c.pixels.size(); ++k) {
    if (static_cast<int>(c.pixels[k] / width) <= top_until) top.push_back(c.depths[k]);
  }
  if (top.empty()) return std::numeric_limits<float>::infinity();
  std::nth_element(top.begin(), top.begin() + static_cast<std::ptrdiff_t>(top.size() / 2), top.end());
  const float top_depth = top[top.size() / 2];
  std::sort(sorted.begin(), sorted.end());
  // The widest empty stretch of depths nearer than what the top rows see.
  float gap = 0.0f, cut = 0.0f;
  for (std::size_t k = 1; k < sorted.size() && sorted[k] <= top_depth; ++k) {
    if (sorted[k] - sorted[k - 1] > gap) gap = sorted[k] - sorted[k - 1], cut = sorted[k];
  }
  if (gap <= kGapM) return std::nullopt;
  const auto near_in_top = std::count_if(top.begin(), top.end(), [&](float d) { return d < cut; });
  if (near_in_top > kNearInTop * static_cast<double>(top.size())) return std::nullopt;
  return cut;
}

}  // namespace

std::optional<ObjectCandidate> CollectObjectPoints(const Frame& frame, const Detection& box,
                                                   const CameraIntrinsics& camera,
                                                   const std::vector<WallMeasurement>& walls,
                                                   const std::vector<const Detection*>& others,
                                                   const ObjectMeasurementOptions& options,
                                                   const std::vector<const ObjectCandidate*>& movers) {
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
  // A detector's box sides are known to a fraction of the box (a side cut by the border may be
  // drawn well inside it): a side that near the border may be cut. Not in the paper.
  c.slack_px = border + options.border_box_fraction * (box.x_max - box.x_min);
  const double to_border = std::min(box.x_min, width - 1 - box.x_max);
  c.near_border = std::clamp((c.slack_px - to_border) / std::max(c.slack_px - border, 1.0), 0.0, 1.0);
  if (c.near_border > 0.0) c.near_border_side = box.x_min < width - 1 - box.x_max ? -1 : 1;
  c.top_cut = box.y_min < border;
  c.bottom_cut = box.y_max > height - 1 - border;
  c.u0 = std::clamp(static_cast<int>(std::ceil(box.x_min + margin_u)), 0, width - 1);
  c.u1 = std::clamp(static_cast<int>(std::floor(box.x_max - margin_u)), 0, width - 1);
  c.v0 = std::clamp(static_cast<int>(std::ceil(box.y_min + margin_v)), 0, height - 1);
  c.v1 = std::clamp(static_cast<int>(std::floor(box.y_max - margin_v)), 0, height - 1);
  if (c.u1 < c.u0 || c.v1 < c.v0) return std::nullopt;
  // The walls' normals, once: a wall's sine and cosine for every pixel cost more than the rest.
  std::vector<std::pair<Eigen::Vector2d, double>> wall_lines;
  for (const WallMeasurement& w : walls) wall_lines.emplace_back(w.line.normal(), w.line.rho);
  // A side further in than that, up to twice the fraction, may still be cut where the object's
  // surface runs on to the border.
  const double reach = border + 2.0 * options.border_box_fraction * (box.x_max - box.x_min);
  for (const int side : {-1, 1}) {
    const bool within_reach = side < 0 ? box.x_min < reach : box.x_max > width - 1 - reach;
    if (c.measurable && c.near_border < 1.0 && within_reach &&
        RunsOutOfView(frame, box, c.v0, c.v1, side, wall_lines, options.wall_exclusion_m)) {
      c.near_border = 1.0;
      c.near_border_side = side;
    }
  }
  std::vector<double> own_depths;
  const int step = SampleStep(camera, options);
  for (int v = c.v0; v <= c.v1; v += step) {
    for (int u = c.u0; u <= c.u1; u += step) {
      const std::size_t i = static_cast<std::size_t>(v) * width + u;
      if (!frame.Valid(i)) continue;
      const Eigen::Vector3f p = frame.Point(i);
      if (p.z() < 0.03f) continue;  // the floor is not the object
      // Nor is the wall behind it (not in the paper).
      if (OnWall(Eigen::Vector2d(p.x(), p.y()), wall_lines, options.wall_exclusion_m)) continue;
      if (std::any_of(movers.begin(), movers.end(),
                      [&](const ObjectCandidate* m) { return m->Claims(i, width, frame.Depth(i)); })) {
        continue;
      }
      c.pixels.push_back(i);
      c.depths.push_back(frame.Depth(i));
      bool shared = false;
      for (const Detection* o : others) shared = shared || InBox(*o, u, v);
      if (!shared) own_depths.push_back(frame.Depth(i));
    }
  }
  if (static_cast<int>(c.pixels.size()) < options.min_points) return std::nullopt;
  if (const auto cut = OccluderCut(c, width)) {
    std::size_t kept = 0;
    for (std::size_t k = 0; k < c.pixels.size(); ++k) {
      if (c.depths[k] < *cut) continue;
      c.pixels[kept] = c.pixels[k];
      c.depths[kept++] = c.depths[k];
    }
    c.pixels.resize(kept);
    c.depths.resize(kept);
    std::erase_if(own_depths, [&](double d) { return d < *cut; });
    if (static_cast<int>(c.pixels.size()) < options.min_points) return std::nullopt;
  }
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

bool ObjectCandidate::Sliver() const { return footprint && width_m < 0.5 * footprint->width_m; }

double ObjectCandidate::ShareClaimedBy(const ObjectCandidate& other, int width) const {
  int inside = 0, claimed = 0;
  for (std::size_t k = 0; k < pixels.size(); ++k) {
    if (depths[k] < front - 0.05 || depths[k] > front + depth_m) continue;
    ++inside;
    claimed += other.Claims(pixels[k], width, depths[k]);
  }
  return inside > 0 ? static_cast<double>(claimed) / inside : 0.0;
}

bool ObjectCandidate::Claims(std::size_t pixel, int width, float depth) const {
  const int u = static_cast<int>(pixel % static_cast<std::size_t>(width));
  const int v = static_cast<int>(pixel / static_cast<std::size_t>(width));
  // The object's fringe outside its box is its own, not the farther object's behind it.
  return InBoxOrFringe(box, u, v, border_px) && depth >= front - 0.05 && depth <= front + depth_m;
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

// How deep an object showing a single face `face` wide is behind it: as deep as it is wide,
// within furniture-like bounds, unless its class's typical footprint says which side faces the
// camera. A face nearer the footprint's short side than its long one is an end (a bed's foot: the
// bed reaches its length back), else a long side (a sofa's front: its width back). A face much
// narrower than the short side is no whole side of such an object (a chair's box given the class
// sofa): the footprint does not apply. Not in the paper.
constexpr double kNarrowest = 0.8;  // of a footprint's short side: a whole side, however the box jitters

double LoneFaceDepth(double face, const ObjectCandidate& candidate, const ObjectMeasurementOptions& options) {
  if (candidate.footprint) {
    const ClassFootprint& f = *candidate.footprint;
    // A face that may run on past the image's border or behind a box beside it is at least as
    // wide as seen: wider than the mean of the sides, it is a long side (the object reaches its
    // width back); else it says neither which side it is nor, by its width, that it is no whole
    // side: the object reaches back the mean of its sides, off by at most a quarter of their
    // difference.
    if (candidate.near_border > 0.0 || candidate.hidden_beside.total_m() > 0.0) {
      return face > f.MeanSide() ? f.width_m : f.MeanSide();
    }
    if (face >= kNarrowest * f.width_m) return face < f.MeanSide() ? f.length_m : f.width_m;
  }
  return std::clamp(face, options.min_cuboid_depth_m, options.max_guessed_depth_m);
}

// The visible surface as seen from above: the median point of each of a few strips across the
// view, ordered from the view's right to its left. A median per strip is not moved by the flying
// pixels at the object's outline, nor by the noise of single readings. Not in the paper.
std::vector<Eigen::Vector2d> ProfileAcross(const std::vector<Eigen::Vector2d>& xy, const std::vector<double>& across) {
  constexpr int kStrips = 8, kMinPoints = 3;
  std::vector<Eigen::Vector2d> strips;
  const double lo = Percentile(across, 0.02), hi = Percentile(across, 0.98);
  if (hi - lo < 1e-3) return strips;
  std::vector<std::vector<double>> strip_x(kStrips), strip_y(kStrips);
  for (std::size_t k = 0; k < xy.size(); ++k) {
    const int s = static_cast<int>(std::floor((across[k] - lo) / (hi - lo) * kStrips));
    if (s < 0 || s >= kStrips) continue;
    strip_x[s].push_back(xy[k].x());
    strip_y[s].push_back(xy[k].y());
  }
  for (int s = 0; s < kStrips; ++s) {
    if (static_cast<int>(strip_x[s].size()) < kMinPoints) continue;
    strips.emplace_back(Percentile(strip_x[s], 0.5), Percentile(strip_y[s], 0.5));
  }
  return strips;
}

// A straight stretch of the profile: the total least-squares line through strips [from, to].
struct Face {
  Eigen::Vector2d point = Eigen::Vector2d::Zero(), direction = Eigen::Vector2d::UnitX();
  double squared_error = 0.0;  // of the strips, across the line
};

Face FitFace(const std::vector<Eigen::Vector2d>& strips, std::size_t from, std::size_t to) {
  Face face;
  const double n = static_cast<double>(to - from + 1);
  for (std::size_t k = from; k <= to; ++k) face.point += strips[k];
  face.point /= n;
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (std::size_t k = from; k <= to; ++k) scatter += (strips[k] - face.point) * (strips[k] - face.point).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(scatter);
  face.direction = eigen.eigenvectors().col(1);
  face.squared_error = std::max(0.0, eigen.eigenvalues()(0));
  return face;
}

// Where the ray from `origin` along `ray` meets the face's line, if ahead and not at a grazing angle.
std::optional<Eigen::Vector2d> Meet(const Eigen::Vector2d& origin, const Eigen::Vector2d& ray, const Face& face) {
  const Eigen::Vector2d normal(-face.direction.y(), face.direction.x());
  const double towards = normal.dot(ray);
  if (std::fabs(towards) < 0.1 * ray.norm()) return std::nullopt;  // within 6 degrees of the face
  const double s = normal.dot(face.point - origin) / towards;
  if (s <= 0.0) return std::nullopt;
  return origin + s * ray;
}

// Whether the object may run on past its box's side `side` (-1: the left): the side may be cut
// by the image's border (near_border_side) or hidden behind a box beside it.
bool MayRunOn(const ObjectCandidate& candidate, int side) {
  if (side < 0) return candidate.near_border_side < 0 || candidate.hidden_beside.left_m > 0.0;
  return candidate.near_border_side > 0 || candidate.hidden_beside.right_m > 0.0;
}

// Where the lines of two faces meet, unless they are nearly parallel.
std::optional<Eigen::Vector2d> Intersect(const Face& a, const Face& b) {
  const double cross = a.direction.x() * b.direction.y() - a.direction.y() * b.direction.x();
  if (std::fabs(cross) < 0.1) return std::nullopt;
  const Eigen::Vector2d d = b.point - a.point;
  const double s = (d.x() * b.direction.y() - d.y() * b.direction.x()) / cross;
  return a.point + s * a.direction;
}

// What the profile shows: one face (square on or at a slant), or two faces meeting at a front
// corner, the strips right of the corner on one, the rest on the other. One face unless two fit
// it far better than one and one does not fit it within the depth noise at that range.
struct Faces {
  Face first, second;  // second: the left one of a corner
  bool corner = false;
};

Faces SplitProfile(const std::vector<Eigen::Vector2d>& strips, double range) {
  Faces one;
  one.first = FitFace(strips, 0, strips.size() - 1);
  const double noise = 0.01 + 0.003 * range * range;  // of a strip's median, m
  const double tolerated = noise * noise * static_cast<double>(strips.size());
  if (strips.size() < 4 || one.first.squared_error <= tolerated) return one;
  Faces two;
  double best = 0.25 * one.first.squared_error;  // two faces must fit four times better
  for (std::size_t split = 1; split + 2 < strips.size(); ++split) {
    const Face right = FitFace(strips, 0, split), left = FitFace(strips, split + 1, strips.size() - 1);
    const double error = right.squared_error + left.squared_error;
    // Sides of a box meet at about a right angle; a bend of under 45 degrees is no corner.
    if (error < best && std::fabs(right.direction.dot(left.direction)) < std::cos(std::numbers::pi / 4)) {
      best = error;
      two = {right, left, true};
    }
  }
  return two.corner ? two : one;
}

// How far behind `middle`, along `normal`, the nearest wall seen in the frame lies: where the
// line meets it within its seen extent (a little beyond, since the object hides part of it);
// infinity if it meets none. Not in the paper.
double WallBehind(const Eigen::Vector2d& middle, const Eigen::Vector2d& normal,
                  const std::vector<WallMeasurement>& walls) {
  constexpr double kBeyondSeen = 0.5;  // m past the seen extent's ends
  double nearest = std::numeric_limits<double>::infinity();
  for (const WallMeasurement& w : walls) {
    const Eigen::Vector2d n = w.line.normal();
    const double towards = n.dot(normal);
    if (std::fabs(towards) < 0.5) continue;  // beyond 60 degrees from square on: not behind
    const double t = (w.line.rho - n.dot(middle)) / towards;
    if (t <= 0.0 || t >= nearest) continue;
    const Eigen::Vector2d hit = middle + t * normal;
    const Eigen::Vector2d along = w.to - w.from;
    const double length = along.norm();
    if (length < 1e-6) continue;
    const double s = (hit - w.from).dot(along) / length;
    if (s >= -kBeyondSeen && s <= length + kBeyondSeen) nearest = t;
  }
  return nearest;
}

// How far along `view` the object's top reaches, column by column: from the first pixel at
// the top's height (`top`) found up a column of the box, on up the image, pixel by pixel and
// past the box's top side, while each pixel is still on the top, a little farther than the one
// below it. A detector draws a box's top side a few pixels off, and a few rows are trimmed from
// it, which cuts a top seen at a shallow angle well short of its far end (a bed's head, 0.66 m
// beyond the box's top row seen from 1 m up): only a pixel at another height, a jump farther
// than the next row can reach, or `reach` along the view ends the top. The farthest top pixel
// of each column that has one. Not in the paper.
std::vector<double> TopFarEdges(const Frame& frame, const ObjectCandidate& candidate, double top, double reach,
                                const Eigen::Vector2d& camera_xy, const Eigen::Vector2d& view,
                                double camera_height, double fy, int step) {
  constexpr double kBand = 0.04;  // m about the top's height
  constexpr int kMostGap = 3;     // rows without a reading within a top
  const double drop = camera_height - top;
  std::vector<double> edges;
  if (drop <= 0.0) return edges;
  const int width = frame.width;
  for (int u = candidate.u0; u <= candidate.u1; u += step) {
    bool on_top = false;
    double last = 0.0;
    int gap = 0;
    for (int v = candidate.v1; v >= 0; --v) {
      const std::size_t i = static_cast<std::size_t>(v) * width + u;
      if (!frame.Valid(i)) {
        if (on_top && ++gap > kMostGap) break;
        continue;
      }
      const Eigen::Vector3f p = frame.Point(i);
      const double along = (p.head<2>().cast<double>() - camera_xy).dot(view);
      const bool level = std::fabs(p.z() - top) <= kBand;
      if (!on_top) {
        if (v < candidate.v0) break;  // no top within the box in this column
        if (level && along <= reach) {
          on_top = true;
          last = along;
        }
        continue;
      }
      // A row up, the top lies about along^2 / (fy drop) farther, give or take the depth noise.
      const double noise = 0.01 + 0.003 * last * last;
      const double next = last * last / (fy * drop) * static_cast<double>(gap + 1);
      if (!level || along < last - noise || along > last + 3.0 * next + noise || along > reach) break;
      last = std::max(last, along);
      gap = 0;
    }
    if (on_top) edges.push_back(last);
  }
  return edges;
}

// Where the object's centre lies, and how deep the object is, along which direction.
struct PlacedCentre {
  Eigen::Vector2d centre;
  Eigen::Vector2d depth_direction;  // unit: along which the object's depth was read or guessed
  double object_depth = 0.0;
  double top_resolution = 0.0;  // along the view, of a top that was read
};

// The points lie on the surfaces facing the camera, so their centroid sits in front of the
// object's centre (by about 0.25 m for a chair). The centre is placed from what the points show
// instead: where the camera looks down on the top, halfway along the top; where two sides recede
// from a front corner, halfway between their far ends (a box's diagonal); behind a lone face,
// half the depth LoneFaceDepth gives, square to the face, which may be seen at a slant (a sofa's
// end seen from beside it), and no deeper than the wall behind it, if one was seen (furniture
// stands in front of walls). Not in the paper, which takes the centroid.
PlacedCentre PlaceCentre(const Frame& frame, const VisiblePoints& visible, const ObjectCandidate& candidate,
                         const std::vector<WallMeasurement>& walls, const SensorSetup& sensor,
                         const ObjectMeasurementOptions& options) {
  const Eigen::Vector3d camera_position = sensor.camera_in_base.translation();
  const Eigen::Vector2d camera_xy = camera_position.head<2>();
  PlacedCentre placed;
  const Eigen::Vector2d view = (visible.centroid - camera_xy).normalized();
  placed.depth_direction = view;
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
  // The top's far end is read pixel row by pixel row (TopFarEdges): where the camera looks down
  // on it from `drop` above, one row spans about along^2 angle / drop of it, and the far end is
  // known to about a row. At a shallow view (a low top seen from afar, a camera close to the
  // top's height) a row spans so much that the top says little: it is read only where a row
  // spans at most max_top_resolution_m, and the row's span adds to the uncertainty along the
  // view. A top seen within a few degrees of edge-on (a bed's, level with the camera) is read
  // only near its front, where a depth sensor still returns from so slanted a surface: where its
  // readings stop is not its far end. Not in the paper.
  constexpr double kMostSlantedTop = 85.0 * kDegree;  // from the vertical, at its far end
  constexpr int kLeastColumns = 3;
  const double drop = camera_position.z() - top;
  double top_depth = 0.0;
  // A class with a footprint cut at the image's border (its box within the border margin of it,
  // or its surface running on to it) or with a box beside it that may hide part of it shows only
  // part of its top, and the box's middle is not the object's: it is placed from its faces and
  // the footprint below. A box merely near the border (within the slack of a box's sides) most
  // often shows the whole top.
  const bool part_of_top =
      candidate.footprint && (candidate.near_border >= 1.0 || candidate.hidden_beside.total_m() > 0.0);
  if (!candidate.top_cut && !part_of_top && drop > 0.0 && top_along.size() >= 15) {
    // No farther than the cuboid reaches, or a footprint's diagonal seen end-on.
    double deepest = candidate.depth_m;
    if (const auto& f = candidate.footprint) deepest = std::max(deepest, std::hypot(f->length_m, f->width_m));
    const std::vector<double> edges =
        TopFarEdges(frame, candidate, top, near + deepest, camera_xy, view, camera_position.z(), sensor.camera.fy,
                    SampleStep(sensor.camera, options));
    const bool walked = static_cast<int>(edges.size()) >= kLeastColumns;
    const double far_top = walked ? std::max(Percentile(edges, 0.9), Percentile(top_along, 0.97))
                                  : Percentile(top_along, 0.97);
    const double row_angle = (walked ? 1.0 : SampleStep(sensor.camera, options)) / sensor.camera.fy;
    const double resolution = far_top * far_top * row_angle / drop;
    if (resolution <= options.max_top_resolution_m && far_top <= drop * std::tan(kMostSlantedTop)) {
      top_depth = far_top - Percentile(top_along, 0.03);
      placed.top_resolution = resolution;
    }
  }
  // Sideways, the centre lies on the bearing of the box's middle column, which a detected object
  // hiding part of this one inside its box does not move, unlike the points' median.
  const CameraIntrinsics& camera = sensor.camera;
  const double u_mid = 0.5 * (candidate.box.x_min + candidate.box.x_max);
  const double v_mid = 0.5 * (candidate.box.y_min + candidate.box.y_max);
  // The bearing, in the base frame, of the pixel column `u` at the box's middle row.
  const auto bearing_of = [&](double u) -> Eigen::Vector2d {
    const Eigen::Vector3d pixel_ray((u - camera.cx) / camera.fx, (v_mid - camera.cy) / camera.fy, 1.0);
    return (sensor.camera_in_base.linear() * pixel_ray).head<2>();
  };
  Eigen::Vector2d bearing = bearing_of(u_mid);
  const bool bearing_usable = bearing.norm() > 1e-6 && bearing.normalized().dot(view) > 0.5;
  if (bearing_usable) bearing.normalize();
  // The point `along` the view on the box's middle bearing (or, without one, beside the points' median).
  const auto on_bearing = [&](double centre_along) -> Eigen::Vector2d {
    if (bearing_usable) return camera_xy + (centre_along / bearing.dot(view)) * bearing;
    return camera_xy + centre_along * view + Percentile(across, 0.5) * side;
  };

  if (top_depth >= 0.15) {
    placed.object_depth = top_depth;
    placed.centre = on_bearing(near + 0.5 * top_depth);
    return placed;
  }
  // The box's sides are the bearings of the object's outline: where they meet the faces the
  // profile shows are the ends of what is seen (the points stop short of them, the box's
  // margins being trimmed).
  const std::vector<Eigen::Vector2d> strips = ProfileAcross(visible.xy, across);
  if (strips.size() < 2) {  // too few readings across to tell a face's line
    placed.object_depth = LoneFaceDepth(candidate.width_m, candidate, options);
    placed.centre = on_bearing(near + 0.5 * placed.object_depth);
    return placed;
  }
  const Faces faces = SplitProfile(strips, candidate.front);
  // Image right (the box's x_max) is the view's right, where the profile starts.
  const Eigen::Vector2d right_ray = bearing_of(candidate.box.x_max), left_ray = bearing_of(candidate.box.x_min);
  if (faces.corner) {
    // Two sides receding from a front corner: the object's centre is halfway between their far
    // ends, the two side corners (a box's diagonal), each where a side meets the box's side.
    placed.object_depth = 2.0 * (far - near);
    const auto right_end = Meet(camera_xy, right_ray, faces.first);
    const auto left_end = Meet(camera_xy, left_ray, faces.second);
    // A side's far end lies beyond the front and within the cuboid; else (a side seen so nearly
    // edge-on that its line is poorly fitted) the farthest strip of that side stands for it.
    const double reach = candidate.front + candidate.depth_m + 0.5;
    const auto plausible = [&](const std::optional<Eigen::Vector2d>& end) {
      return end && (*end - camera_xy).norm() < reach && (*end - camera_xy).dot(view) > near;
    };
    const Eigen::Vector2d a = plausible(right_end) ? *right_end : strips.front();
    const Eigen::Vector2d b = plausible(left_end) ? *left_end : strips.back();
    placed.centre = 0.5 * (a + b);
    // A side corner is not known where the side may run on past the image's border or behind a
    // box beside it, nor where the box's side meets the face at a slant of under
    // kLeastMeeting: a degree of the box's side moves it by a large part of a metre along so
    // slanted a face. Of a class with a footprint, a side whose far corner is known tells which
    // side the other is: an end (shorter than the footprint's mean side) leaves the other a long
    // side. The centre then lies half of each side from the front corner along it (the other at
    // least as long as seen, where it was seen at a fair angle but may run on). A known side
    // much shorter than the footprint's short side is no side of such an object (a chair's, its
    // box given the class sofa, was placed 1 m behind the chair): the footprint does not apply.
    // Not in the paper.
    constexpr double kLeastMeeting = 20.0 * kDegree, kLeastLoose = 10.0 * kDegree;
    const auto meets_at = [&](const Eigen::Vector2d& ray, const Face& face, double least) {
      const Eigen::Vector2d normal(-face.direction.y(), face.direction.x());
      return std::fabs(normal.dot(ray.normalized())) >= std::sin(least);
    };
    const bool right_fair = meets_at(right_ray, faces.first, kLeastMeeting);
    const bool left_fair = meets_at(left_ray, faces.second, kLeastMeeting);
    const bool right_known = plausible(right_end) && right_fair && !MayRunOn(candidate, 1);
    const bool left_known = plausible(left_end) && left_fair && !MayRunOn(candidate, -1);
    const std::optional<Eigen::Vector2d> front_corner = Intersect(faces.first, faces.second);
    if (!candidate.footprint || !front_corner) return placed;
    const ClassFootprint& f = *candidate.footprint;
    // Along a side, away from the front corner, towards the strips seen on it.
    const auto away_along = [&](const Face& face, const Eigen::Vector2d& strip) -> Eigen::Vector2d {
      return face.direction.dot(strip - *front_corner) < 0.0 ? Eigen::Vector2d(-face.direction) : face.direction;
    };
    const Eigen::Vector2d away_right = away_along(faces.first, strips.front());
    const Eigen::Vector2d away_left = away_along(faces.second, strips.back());
    const Eigen::Vector2d whole = (right_known ? a : b) - *front_corner;
    if (right_known != left_known && whole.norm() >= kNarrowest * f.width_m) {
      const Eigen::Vector2d away = right_known ? away_left : away_right;
      double other = whole.norm() < f.MeanSide() ? f.length_m : f.width_m;
      const double seen = away.dot((right_known ? b : a) - *front_corner);
      if (right_known ? left_fair : right_fair) other = std::max(other, seen);
      placed.centre = *front_corner + 0.5 * whole + 0.5 * other * away;
    } else if (!right_known && !left_known) {
      // Neither far corner known: a side is about as long as seen where its end is only placed
      // loosely (the box's side meets it at a slant of kLeastLoose to kLeastMeeting), and at
      // least as long as seen where it may run on, or is seen more nearly edge-on, or its end
      // fitted poorly. The footprint's long side goes where it fits what was seen clearly better
      // than its short side does (a table's end seen at a slant beside a chair hiding its long
      // side); else each side is taken as the mean side. At least as long as seen, each reaches
      // half its length from the front corner. Not in the paper.
      const double seen_right = away_right.dot(a - *front_corner), seen_left = away_left.dot(b - *front_corner);
      const auto at_least_seen = [&](int at, const std::optional<Eigen::Vector2d>& end, const Eigen::Vector2d& ray,
                                     const Face& face) {
        return MayRunOn(candidate, at) || !plausible(end) || !meets_at(ray, face, kLeastLoose);
      };
      const bool right_open = at_least_seen(1, right_end, right_ray, faces.first);
      const bool left_open = at_least_seen(-1, left_end, left_ray, faces.second);
      const auto misfit = [](double length, double seen, bool at_least) {
        return at_least ? std::max(0.0, seen - length) : std::fabs(length - seen);
      };
      const double long_right = misfit(f.length_m, seen_right, right_open) + misfit(f.width_m, seen_left, left_open);
      const double long_left = misfit(f.width_m, seen_right, right_open) + misfit(f.length_m, seen_left, left_open);
      const double clearly = 0.25 * (f.length_m - f.width_m);
      double right = f.MeanSide(), left = f.MeanSide();
      if (long_right < long_left - clearly) {
        right = f.length_m;
        left = f.width_m;
      } else if (long_left < long_right - clearly) {
        right = f.width_m;
        left = f.length_m;
      }
      placed.centre = *front_corner + 0.5 * std::max(right, seen_right) * away_right +
                      0.5 * std::max(left, seen_left) * away_left;
    }
    return placed;
  }
  // A lone face, square on or at a slant: the object reaches back from the face's middle, square
  // to it, as deep as LoneFaceDepth gives for the face's width, and no deeper than a wall seen
  // behind it.
  const Face& face = faces.first;
  const auto right_end = Meet(camera_xy, right_ray, face), left_end = Meet(camera_xy, left_ray, face);
  Eigen::Vector2d middle = on_bearing(near);
  double width = candidate.width_m;
  if (right_end && left_end) {
    middle = 0.5 * (*right_end + *left_end);
    width = (*right_end - *left_end).norm();
    // A class with a footprint whose face may run on past one side only (the image's border, a
    // box beside it): its middle lies half the face's length from the end that is seen, where
    // the face seen is shorter than that (a long side if wider than the footprint's mean side,
    // as LoneFaceDepth takes it; else that mean).
    const bool left_open = MayRunOn(candidate, -1);
    if (candidate.footprint && left_open != MayRunOn(candidate, 1)) {
      const Eigen::Vector2d seen = left_open ? *right_end : *left_end, open = left_open ? *left_end : *right_end;
      const ClassFootprint& f = *candidate.footprint;
      const double half = 0.5 * (width > f.MeanSide() ? f.length_m : f.MeanSide());
      if (half > 0.5 * width) middle = seen + half * (open - seen).normalized();
    }
  }
  Eigen::Vector2d normal(-face.direction.y(), face.direction.x());
  if (normal.dot(middle - camera_xy) < 0.0) normal = -normal;  // away from the camera
  placed.object_depth = LoneFaceDepth(width, candidate, options);
  placed.object_depth = std::min(placed.object_depth, std::max(WallBehind(middle, normal, walls), 0.05));
  placed.depth_direction = normal;
  placed.centre = middle + 0.5 * placed.object_depth * normal;
  return placed;
}

}  // namespace

std::optional<ObjectMeasurement> MeasureObject(const Frame& frame, const ObjectCandidate& candidate,
                                               const std::vector<const ObjectCandidate*>& occluders,
                                               const std::vector<WallMeasurement>& walls,
                                               const SensorSetup& sensor,
                                               const ObjectMeasurementOptions& options) {
  if (SideHidden(frame, candidate)) return std::nullopt;
  const VisiblePoints visible = CollectVisiblePoints(frame, candidate, occluders);
  const int count = static_cast<int>(visible.xy.size());
  if (count < options.min_points) return std::nullopt;
  const PlacedCentre placed = PlaceCentre(frame, visible, candidate, walls, sensor, options);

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
  covariance += (std::pow(0.25 * placed.object_depth, 2) + std::pow(0.5 * placed.top_resolution, 2)) *
                placed.depth_direction * placed.depth_direction.transpose();
  covariance.diagonal() = covariance.diagonal().cwiseMax(floor);
  if (covariance.determinant() < floor * floor) covariance += floor * Eigen::Matrix2d::Identity();
  m.point_covariance = covariance;
  // Paper, Section III-C: dimensions twice the point standard deviation, variances twice the
  // dimensions, no correlation.
  const Eigen::Vector2d dimensions = 2.0 * covariance.diagonal().cwiseSqrt();
  m.rigid_covariance = (2.0 * dimensions).asDiagonal();
  // A box that may run on past a side (the image's border, a box beside it) and shows less than
  // half its class's short side shows a sliver of the object: its few points tell that the object
  // is there, not where within its footprint its middle lies, anywhere within half the
  // footprint's length either way (its spread alone made one such view of a sofa outweigh the
  // close views of all of it, and the sofa was mapped 0.75 m off). It is associated as any
  // other. Not in the paper.
  if (candidate.Sliver() && (MayRunOn(candidate, -1) || MayRunOn(candidate, 1))) {
    m.point_covariance += std::pow(0.5 * candidate.footprint->length_m, 2) / 3.0 * Eigen::Matrix2d::Identity();
  }
  // A box cut at the top or bottom shows the object only in part, and a near one at that: its
  // centre is placed less surely than from a whole view (off by 0.1 to 0.2 m in simulated
  // runs). It still finds and maps objects seen only from close by, but weighs little in the
  // optimisation. Not in the paper.
  if (candidate.top_cut || candidate.bottom_cut) {
    m.point_covariance *= options.cut_box_sigma_scale * options.cut_box_sigma_scale;
  }
  // A box that may be cut at a side does not tell where the object's middle lies along the face
  // it shows: anywhere within half of what may lie beyond the border (the class's length, or the
  // cuboid's depth up to max_guessed_depth_m) either way, the more so the nearer the border.
  // Weighing the whole measurement less, as a box cut at the bottom, left objects that had been
  // placed only from such views with gates wide enough to take in their neighbours, and the
  // trajectory with fewer constraints (one realistic run's ATE 0.08 to 0.22 m). Not in the paper.
  if (candidate.near_border > 0.0) {
    const double beyond = candidate.footprint ? candidate.footprint->length_m
                                              : std::min(candidate.depth_m, options.max_guessed_depth_m);
    const Eigen::Vector2d along_face(-placed.depth_direction.y(), placed.depth_direction.x());
    // Anywhere within half of it either way, evenly: a variance of (half)^2 / 3.
    m.point_covariance += candidate.near_border * std::pow(0.5 * beyond, 2) / 3.0 * along_face * along_face.transpose();
  }
  // What a box beside the object may hide moves the centre by up to half of it, either way: the
  // measurement weighs less in the optimisation, but is associated as any other (a wider gate
  // would take in the next chair along a table).
  m.point_covariance += std::pow(0.5 * options.hidden_beside_sigma_scale * candidate.hidden_beside.total_m(), 2) *
                        Eigen::Matrix2d::Identity();
  return m;
}

}  // namespace roomslam::frontend_internal
