#include "core/frontend/front_end.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include "core/common/object_class.h"
#include "core/common/text.h"

#include "core/frontend/internal/organized_cloud.h"

namespace roomslam {
namespace {

// Whether the sight line from the robot (the base origin) to `point` passes through the seen
// extent of `wall` before reaching it: the point lies beyond the wall, seen through a gap in it.
bool SeenThrough(const WallMeasurement& wall, const Eigen::Vector2d& point) {
  const double beyond = wall.line.SignedDistance(point);  // > 0: farther than the wall
  if (beyond < 0.15) return false;
  const double at = wall.line.rho / wall.line.normal().dot(point);  // fraction along the sight line
  const Eigen::Vector2d crossing = at * point;
  const Eigen::Vector2d direction = (wall.to - wall.from).normalized();
  const double s = (crossing - wall.from).dot(direction);
  return s > 0.0 && s < (wall.to - wall.from).norm();
}

// The fraction of box a's area that box b covers.
double Overlap(const Detection& a, const Detection& b) {
  const double w = std::min(a.x_max, b.x_max) - std::max(a.x_min, b.x_min);
  const double h = std::min(a.y_max, b.y_max) - std::max(a.y_min, b.y_min);
  const double area = (a.x_max - a.x_min) * (a.y_max - a.y_min);
  return w > 0.0 && h > 0.0 && area > 0.0 ? w * h / area : 0.0;
}

// The farthest reading (on the floor plane) of every column a degree apart, read every fifth of
// a degree down the column. Read row by row, in memory order: column by column, every reading
// was a cache miss.
std::vector<Eigen::Vector2d> FarPoints(const frontend_internal::Frame& frame, const CameraIntrinsics& camera) {
  const int width = frame.width, height = frame.height;
  const int column_step = std::max(1, static_cast<int>(std::lround(camera.PixelsForAngle(kDegree))));
  const int row_step = std::max(1, static_cast<int>(std::lround(camera.PixelsForAngle(0.2 * kDegree))));
  const int columns = width > column_step / 2 ? (width - 1 - column_step / 2) / column_step + 1 : 0;
  std::vector<double> farthest(static_cast<std::size_t>(columns), -1.0);
  std::vector<Eigen::Vector2d> far(static_cast<std::size_t>(columns), Eigen::Vector2d::Zero());
  for (int v = 0; v < height; v += row_step) {
    for (int c = 0; c < columns; ++c) {
      const std::size_t i = static_cast<std::size_t>(v) * width + column_step / 2 + c * column_step;
      if (!frame.Valid(i)) continue;
      const Eigen::Vector3f p = frame.Point(i);
      const double d = static_cast<double>(p.x()) * p.x() + static_cast<double>(p.y()) * p.y();
      if (d > farthest[c]) farthest[c] = d, far[c] = {p.x(), p.y()};
    }
  }
  std::vector<Eigen::Vector2d> points;
  for (int c = 0; c < columns; ++c) {
    if (farthest[c] > 0.0) points.push_back(far[c]);
  }
  return points;
}

// The class keys of a comma-separated list of class names.
std::set<std::string> ClassKeys(const std::string& list) {
  std::set<std::string> keys;
  for (const std::string& name : SplitAtCommas(list)) {
    const std::string key = ObjectClassKey(name);
    if (!key.empty()) keys.insert(key);
  }
  return keys;
}

}  // namespace

struct FrontEnd::Impl {
  Impl(const FrontEndOptions& o, const SensorSetup& s)
      : options(o),
        sensor(s),
        builder(s, o.cloud),
        ignored(ClassKeys(o.objects.ignore_classes)),
        footprints(ParseClassFootprints(o.objects.footprints)) {}

  FrontEndOptions options;
  SensorSetup sensor;
  frontend_internal::CloudBuilder builder;
  frontend_internal::Frame frame;
  std::vector<std::uint8_t> mask;
  std::set<std::string> ignored;  // class keys that are never map objects
  std::map<std::string, ClassFootprint> footprints;  // by class key
};

FrontEnd::FrontEnd(const FrontEndOptions& options, const SensorSetup& sensor)
    : impl_(std::make_unique<Impl>(options, sensor)) {}

FrontEnd::~FrontEnd() = default;

FrontEndOutput FrontEnd::Process(const DepthImage& depth, const ColorImage& color,
                                 const std::vector<Detection>& detections, int cloud_step) {
  Impl& s = *impl_;
  s.builder.Build(depth, &s.frame);
  const int width = depth.width, height = depth.height;
  FrontEndOutput out;
  for (const Detection& d : detections) {
    if (d.score >= s.options.objects.min_score) out.detected.push_back(ObjectClassKey(d.class_name));
  }

  // Object boxes are masked out of the wall rows: a tall cupboard is not a wall.
  s.mask.clear();
  if (s.options.walls.mask_detected_objects) {
    s.mask.assign(static_cast<std::size_t>(width) * height, 0);
    for (const Detection& d : detections) {
      if (d.score < s.options.objects.min_score) continue;
      const int u0 = std::clamp(static_cast<int>(std::floor(d.x_min)), 0, width - 1);
      const int u1 = std::clamp(static_cast<int>(std::ceil(d.x_max)), 0, width - 1);
      const int v0 = std::clamp(static_cast<int>(std::floor(d.y_min)), 0, height - 1);
      const int v1 = std::clamp(static_cast<int>(std::ceil(d.y_max)), 0, height - 1);
      for (int v = v0; v <= v1; ++v) {
        std::fill_n(s.mask.begin() + static_cast<std::ptrdiff_t>(v) * width + u0, u1 - u0 + 1, 1);
      }
    }
  }
  out.walls = frontend_internal::DetectWalls(s.frame, s.mask, s.sensor.camera,
                                             s.sensor.camera_in_base.translation().head<2>(), s.options.walls);
  out.far_points = FarPoints(s.frame, s.sensor.camera);
  // A wall that reaches past another wall's line (a corner is where a wall should end) or is
  // seen through a gap in it bounds another room.
  for (WallMeasurement& w : out.walls) {
    for (const WallMeasurement& nearer : out.walls) {
      if (&nearer == &w) continue;
      w.beyond_wall = w.beyond_wall || SeenThrough(nearer, 0.5 * (w.from + w.to)) ||
                      nearer.line.SignedDistance(w.from) > 0.3 || nearer.line.SignedDistance(w.to) > 0.3;
    }
  }
  auto others_than = [&](const Detection& d) {
    std::vector<const Detection*> others;
    for (const Detection& o : detections) {
      if (&o != &d && o.score >= s.options.objects.min_score) others.push_back(&o);
    }
    return others;
  };
  // Boxes of classes never mapped (people, who move) are no objects, but their points are
  // theirs: kept out of every other box. Not in the paper.
  std::vector<frontend_internal::ObjectCandidate> movers, unread;
  // A box above the score whose points could not be collected still hides what lies beside it.
  const auto note_unread = [&](const Detection& d) {
    if (d.score < s.options.objects.min_score) return;
    if (auto u = frontend_internal::UnreadObject(d, s.sensor)) unread.push_back(std::move(*u));
  };
  for (const Detection& d : detections) {
    if (!s.ignored.count(ObjectClassKey(d.class_name))) continue;
    if (auto c = frontend_internal::CollectObjectPoints(s.frame, d, s.sensor.camera, out.walls, others_than(d),
                                                        s.options.objects)) {
      movers.push_back(std::move(*c));
    } else {
      note_unread(d);
    }
  }
  std::vector<const frontend_internal::ObjectCandidate*> mover_points;
  for (const auto& m : movers) mover_points.push_back(&m);
  std::vector<frontend_internal::ObjectCandidate> candidates;
  for (const Detection& d : detections) {
    const std::string key = ObjectClassKey(d.class_name);
    if (s.ignored.count(key)) continue;
    if (auto c = frontend_internal::CollectObjectPoints(s.frame, d, s.sensor.camera, out.walls, others_than(d),
                                                        s.options.objects, mover_points)) {
      if (const auto f = s.footprints.find(key); f != s.footprints.end()) {
        c->footprint = f->second;
      }
      candidates.push_back(std::move(*c));
    } else {
      note_unread(d);
    }
  }
  // A box whose front could only be read where another box overlaps it shows the other object's
  // front if both fronts agree, however little the boxes overlap: a chair behind a table whose
  // box covers it would be placed at the table's front edge, and so would a chair beside the
  // table's far end beyond the sensor's range, whose box reads only the table's corner. Its
  // front is not known: not measured. Not in the paper.
  // So does the sliver of a class with a footprint (ObjectCandidate::Sliver) whose points are
  // mostly another box's (in the other's box or its fringe, within its cuboid), their fronts
  // agreeing: the sliver of a bed seen past a chair, its box drawn a few pixels into the chair
  // where the chair's own box was drawn a few pixels short, showed the chair and made a bed
  // where the chair stood. Not in the paper.
  for (auto& candidate : candidates) {
    for (const auto& other : candidates) {
      if (&other == &candidate || std::fabs(other.front - candidate.front) >= 0.15) continue;
      if (!candidate.front_from_own && other.front_from_own && Overlap(candidate.box, other.box) > 0.0) {
        candidate.measurable = false;
      }
      if (candidate.Sliver() && candidate.ShareClaimedBy(other, width) > 0.5) candidate.measurable = false;
    }
  }
  // A person beside a box, or an object whose points could not be read, hides the part behind
  // it as an object does.
  std::vector<const frontend_internal::ObjectCandidate*> hiders = mover_points;
  for (const auto& u : unread) hiders.push_back(&u);
  for (auto& candidate : candidates) {
    if (!candidate.measurable) continue;
    std::vector<const frontend_internal::ObjectCandidate*> occluders, others;
    for (const auto& other : candidates) {
      if (&other == &candidate) continue;
      others.push_back(&other);
      if (other.front < candidate.front - 0.1) occluders.push_back(&other);
    }
    others.insert(others.end(), hiders.begin(), hiders.end());
    candidate.hidden_beside = frontend_internal::HiddenBeside(s.frame, candidate, others);
    if (auto m = frontend_internal::MeasureObject(s.frame, candidate, occluders, out.walls,
                                                  s.sensor, s.options.objects)) {
      for (const WallMeasurement& w : out.walls) m->beyond_wall = m->beyond_wall || SeenThrough(w, m->position);
      out.objects.push_back(std::move(*m));
    }
  }
  if (cloud_step > 0) {
    const bool has_color = color.width == width && color.height == height;
    for (int v = 0; v < height; v += cloud_step) {
      for (int u = 0; u < width; u += cloud_step) {
        const std::size_t i = static_cast<std::size_t>(v) * width + u;
        if (!s.frame.Valid(i)) continue;
        out.cloud.xyz.push_back(s.frame.Point(i));
        if (has_color) {
          out.cloud.rgb.push_back({color.rgb[3 * i], color.rgb[3 * i + 1], color.rgb[3 * i + 2]});
        } else {
          out.cloud.rgb.push_back({0, 0, 0});
        }
      }
    }
  }
  return out;
}

}  // namespace roomslam
