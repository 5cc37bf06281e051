#include "core/sim/raycaster.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/common/object_class.h"
#include "core/io/tum_trajectory.h"

namespace roomslam {
namespace {

constexpr double kEpsilon = 1e-9;
constexpr int kBearingBins = 2048;
constexpr double kBinWidth = 4.0 / kBearingBins;  // of pseudo-bearing (PseudoBearing below)

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

struct Shade {
  std::uint8_t r, g, b;
};

Shade Scale(const std::uint8_t* color, double factor) {
  auto channel = [factor](std::uint8_t c) {
    return static_cast<std::uint8_t>(std::clamp(c * factor, 0.0, 255.0));
  };
  return {channel(color[0]), channel(color[1]), channel(color[2])};
}

// Lambert-like shading of a vertical face by its horizontal normal, against a fixed light.
double FaceLight(const Eigen::Vector2d& normal) {
  const Eigen::Vector2d light = Eigen::Vector2d(0.6, 0.8);
  return 0.68 + 0.32 * std::fabs(normal.normalized().dot(light));
}

constexpr std::uint8_t kWallColor[3] = {214, 206, 192};
constexpr std::uint8_t kSkirtingColor[3] = {120, 108, 96};
constexpr std::uint8_t kGlassColor[3] = {168, 212, 232};
constexpr std::uint8_t kFloorDark[3] = {146, 116, 86};
constexpr std::uint8_t kFloorLight[3] = {178, 146, 108};
constexpr std::uint8_t kCeilingColor[3] = {238, 238, 232};

}  // namespace

struct Raycaster::SurfaceHit {
  double t;
  const Prism* surface = nullptr;
  bool top_face = false;
  int entry_axis = 0;
};

Raycaster::Raycaster(const World& world, const SensorSetup& sensor)
    : sensor_(sensor), ceiling_(world.CeilingHeight()) {
  for (const WorldWall& wall : world.walls) {
    Prism p;
    p.from = wall.from;
    p.to = wall.to;
    p.height = wall.height;
    p.glass = wall.glass;
    const Eigen::Vector2d along = wall.to - wall.from;
    const Eigen::Vector2d normal(-along.y(), along.x());
    p.normal = normal.normalized();
    const double light = FaceLight(normal);
    const Shade s = Scale(wall.glass ? kGlassColor : kWallColor, wall.glass ? 1.0 : light);
    p.color[0] = s.r, p.color[1] = s.g, p.color[2] = s.b;
    prisms_.push_back(p);
  }
  for (std::size_t i = 0; i < world.objects.size(); ++i) {
    prisms_.push_back(BoxPrism(world.objects[i], static_cast<int>(i)));
  }
  movers_from_ = static_cast<int>(world.objects.size());
}

Raycaster::Prism Raycaster::BoxPrism(const WorldObject& object, int index) {
  Prism p;
  p.center = object.position;
  p.half_extent = 0.5 * object.size.head<2>();
  const double c = std::cos(object.yaw), s = std::sin(object.yaw);
  p.world_to_box << c, s, -s, c;
  p.height = object.size.z();
  p.object = index;
  // Clutter in a muted tone of its own: no class colour to mistake it for.
  const Rgb color = object.clutter ? Rgb{150, 140, 128} : ObjectClassColor(object.class_name);
  p.color[0] = color.r, p.color[1] = color.g, p.color[2] = color.b;
  return p;
}

namespace {

// A stand-in for the bearing of (x, y) in [0, 4), increasing with it counter-clockwise from +x,
// without trigonometry: p(a + pi) = p(a) + 2, so a span under half a turn stays under 2.
double PseudoBearing(double x, double y) {
  const double sum = std::fabs(x) + std::fabs(y);
  if (sum == 0.0) return 0.0;
  if (y >= 0.0) return x >= 0.0 ? y / sum : 1.0 - x / sum;
  return x < 0.0 ? 2.0 - y / sum : 3.0 + x / sum;
}

}  // namespace

// A prism as seen from the camera position: what every ray of a frame shares.
struct Raycaster::Seen {
  const Prism* prism = nullptr;
  double near = 0.0;                                 // horizontal distance to its nearest point
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();  // walls: from - origin; boxes: origin in the box frame
  double offset_cross_edge = 0.0;                    // walls
};

struct Raycaster::View {
  std::vector<Seen> seen;              // nearest first
  std::vector<std::vector<int>> bins;  // indices into `seen`, nearest first
};

void Raycaster::Prepare(const Eigen::Vector2d& origin, const std::vector<Prism>& extra, View* view) const {
  view->seen.clear();
  std::vector<std::pair<Seen, std::pair<double, double>>> seen_spans;  // spans of pseudo-bearing
  std::vector<Eigen::Vector2d> corners;
  std::vector<const Prism*> prisms;
  for (const Prism& prism : prisms_) prisms.push_back(&prism);
  for (const Prism& prism : extra) prisms.push_back(&prism);
  for (const Prism* each : prisms) {
    const Prism& prism = *each;
    Seen seen;
    seen.prism = &prism;
    corners.clear();
    bool surrounds = false;  // the origin is on the wall's line or inside the box: every bearing
    if (prism.object < 0) {
      const Eigen::Vector2d edge = prism.to - prism.from;
      seen.offset = prism.from - origin;
      seen.offset_cross_edge = Cross(seen.offset, edge);
      const double along = std::clamp(-seen.offset.dot(edge) / edge.squaredNorm(), 0.0, 1.0);
      seen.near = (seen.offset + along * edge).norm();
      corners = {prism.from, prism.to};
      surrounds = std::fabs(seen.offset_cross_edge) < 1e-9;
    } else {
      seen.offset = prism.world_to_box * (origin - prism.center);
      seen.near = (seen.offset.cwiseAbs() - prism.half_extent).cwiseMax(0.0).norm();
      surrounds = seen.near == 0.0;
      const Eigen::Matrix2d box_to_world = prism.world_to_box.transpose();
      for (const double sx : {-1.0, 1.0}) {
        for (const double sy : {-1.0, 1.0}) {
          corners.push_back(prism.center + box_to_world * Eigen::Vector2d(sx * prism.half_extent.x(),
                                                                          sy * prism.half_extent.y()));
        }
      }
    }
    std::pair<double, double> span{0.0, 4.0};
    if (!surrounds) {
      // Seen from outside, a segment or a convex box spans less than half a turn: its bearings
      // lie within 2 of the first corner's.
      const double reference = PseudoBearing(corners[0].x() - origin.x(), corners[0].y() - origin.y());
      span = {reference, reference};
      for (const Eigen::Vector2d& corner : corners) {
        const double bearing = reference + std::remainder(PseudoBearing(corner.x() - origin.x(),
                                                                        corner.y() - origin.y()) - reference, 4.0);
        span = {std::min(span.first, bearing), std::max(span.second, bearing)};
      }
    }
    seen_spans.emplace_back(seen, span);
  }
  std::sort(seen_spans.begin(), seen_spans.end(),
            [](const auto& a, const auto& b) { return a.first.near < b.first.near; });
  view->bins.assign(kBearingBins, {});
  for (const auto& [seen, span] : seen_spans) {
    const auto [low, high] = span;
    // One bin of margin each side keeps the rounding of the bearings on the safe side.
    const bool all = high - low >= 4.0;
    const int first = all ? 0 : static_cast<int>(std::floor(low / kBinWidth)) - 1;
    const int last = all ? kBearingBins - 1 : static_cast<int>(std::floor(high / kBinWidth)) + 1;
    for (int b = first; b <= last; ++b) {
      view->bins[static_cast<std::size_t>((b % kBearingBins + kBearingBins) % kBearingBins)].push_back(
          static_cast<int>(view->seen.size()));
    }
    view->seen.push_back(seen);
  }
}

void Raycaster::Intersect(const Seen& seen, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                          SurfaceHit* first) const {
  const Prism& prism = *seen.prism;
  const Eigen::Vector2d d = direction.head<2>();
  if (prism.object < 0) {
    const Eigen::Vector2d edge = prism.to - prism.from;
    const double denominator = Cross(d, edge);
    if (std::fabs(denominator) < kEpsilon) return;
    // along = Cross(offset, d) / denominator must lie in [0, 1]: checked before dividing.
    const double along_scaled = denominator > 0.0 ? Cross(seen.offset, d) : -Cross(seen.offset, d);
    if (along_scaled < 0.0 || along_scaled > std::fabs(denominator)) return;
    const double t = seen.offset_cross_edge / denominator;
    if (!(t > 1e-6 && t < first->t)) return;
    const double z = origin.z() + direction.z() * t;
    if (z >= 0.0 && z <= prism.height) *first = {t, &prism, false, 0};
    return;
  }
  // Slab test in the box frame.
  const Eigen::Vector2d& ob = seen.offset;
  const Eigen::Vector2d db = prism.world_to_box * d;
  double t_in = -std::numeric_limits<double>::infinity();
  double t_out = std::numeric_limits<double>::infinity();
  int axis_in = 0;
  for (int axis = 0; axis < 2; ++axis) {
    if (std::fabs(db[axis]) < kEpsilon) {
      if (std::fabs(ob[axis]) > prism.half_extent[axis]) return;
      continue;
    }
    double t0 = (-prism.half_extent[axis] - ob[axis]) / db[axis];
    double t1 = (prism.half_extent[axis] - ob[axis]) / db[axis];
    if (t0 > t1) std::swap(t0, t1);
    if (t0 > t_in) t_in = t0, axis_in = axis;
    t_out = std::min(t_out, t1);
  }
  if (!(t_in <= t_out && t_in > 1e-6 && t_in < first->t)) return;
  const double z_in = origin.z() + direction.z() * t_in;
  if (z_in >= 0.0 && z_in <= prism.height) {
    *first = {t_in, &prism, false, axis_in};
  } else if (z_in > prism.height && direction.z() < 0.0) {
    const double t_top = (prism.height - origin.z()) / direction.z();
    if (t_top <= t_out + 1e-9 && t_top < first->t) *first = {t_top, &prism, true, 0};  // grazing the far edge: on it
  }
}

void Raycaster::Render(const Pose2& base, RaycastImage* image, const std::vector<WorldObject>& movers) const {
  const CameraIntrinsics& k = sensor_.camera;
  const int width = k.width, height = k.height;
  image->width = width;
  image->height = height;
  image->depth.assign(static_cast<std::size_t>(width) * height, 0.0f);
  image->rgb.assign(static_cast<std::size_t>(width) * height * 3, 0);
  image->object.assign(static_cast<std::size_t>(width) * height, -1);
  image->surface.assign(static_cast<std::size_t>(width) * height, RaycastImage::kNothing);
  image->incidence.assign(static_cast<std::size_t>(width) * height, 0.0f);

  const Eigen::Isometry3d camera = ToIsometry(base) * sensor_.camera_in_base;
  const Eigen::Vector3d origin = camera.translation();
  const Eigen::Vector3d right = camera.rotation().col(0), down = camera.rotation().col(1),
                        forward = camera.rotation().col(2);
  std::vector<Prism> extra;
  for (std::size_t i = 0; i < movers.size(); ++i) extra.push_back(BoxPrism(movers[i], movers_from_ + static_cast<int>(i)));
  View view;
  Prepare(origin.head<2>(), extra, &view);

  for (int v = 0; v < height; ++v) {
    const Eigen::Vector3d row = forward + ((v - k.cy) / k.fy) * down;
    for (int u = 0; u < width; ++u) {
      // Parametrised by t = depth along the optical axis: the ray reaches optical depth t.
      const Eigen::Vector3d direction = row + ((u - k.cx) / k.fx) * right;
      const double slope = direction.z();  // height gained per unit of t
      double t_plane = std::numeric_limits<double>::infinity();
      if (slope < -kEpsilon) t_plane = -origin.z() / slope;
      if (slope > kEpsilon) t_plane = (ceiling_ - origin.z()) / slope;
      SurfaceHit hit{t_plane};
      // Candidates come nearest first: none beyond the first hit can come before it.
      const double run = direction.head<2>().norm();  // horizontal distance per unit of t
      const int bin = std::min(static_cast<int>(PseudoBearing(direction.x(), direction.y()) / kBinWidth),
                               kBearingBins - 1);
      for (const int i : view.bins[static_cast<std::size_t>(bin)]) {
        const Seen& seen = view.seen[static_cast<std::size_t>(i)];
        if (seen.near > hit.t * run + 1e-9) break;
        Intersect(seen, origin, direction, &hit);
      }
      const double t_hit = hit.t;
      const Prism* surface = hit.surface;

      const std::size_t pixel = static_cast<std::size_t>(v) * width + u;
      std::uint8_t* rgb = &image->rgb[pixel * 3];
      Shade color{0, 0, 0};
      const double length = direction.norm();
      if (surface == nullptr) {
        if (!std::isfinite(t_hit)) continue;  // the exact horizon with nothing in the way
        image->depth[pixel] = static_cast<float>(t_hit);
        image->surface[pixel] = slope < 0.0 ? RaycastImage::kFloor : RaycastImage::kCeiling;
        image->incidence[pixel] = static_cast<float>(std::fabs(slope) / length);
        if (slope < 0.0) {
          const Eigen::Vector2d floor = origin.head<2>() + t_hit * direction.head<2>();
          const bool dark = (static_cast<long>(std::floor(floor.x() / 0.5)) +
                             static_cast<long>(std::floor(floor.y() / 0.5))) % 2 == 0;
          color = Scale(dark ? kFloorDark : kFloorLight, 1.0);
        } else {
          color = Scale(kCeilingColor, 1.0);
        }
      } else if (surface->object < 0) {
        const double z = origin.z() + slope * t_hit;
        image->depth[pixel] = surface->glass ? 0.0f : static_cast<float>(t_hit);
        image->surface[pixel] = RaycastImage::kWall;
        image->incidence[pixel] = static_cast<float>(std::fabs(surface->normal.dot(direction.head<2>())) / length);
        color = (z < 0.08 && !surface->glass) ? Scale(kSkirtingColor, 1.0) : Scale(surface->color, 1.0);
      } else {
        image->depth[pixel] = static_cast<float>(t_hit);
        image->object[pixel] = surface->object;
        image->surface[pixel] = RaycastImage::kObject;
        if (hit.top_face) {
          image->incidence[pixel] = static_cast<float>(std::fabs(slope) / length);
          color = Scale(surface->color, 1.12);
        } else {
          const Eigen::Vector2d in_box = surface->world_to_box * direction.head<2>();
          image->incidence[pixel] = static_cast<float>(std::fabs(in_box[hit.entry_axis]) / length);
          Eigen::Vector2d normal = Eigen::Vector2d::Zero();
          normal[hit.entry_axis] = 1.0;
          color = Scale(surface->color, FaceLight(surface->world_to_box.transpose() * normal));
        }
      }
      // A little darkening with distance helps the eye read depth in the colour image.
      const double fog = std::clamp(1.0 - 0.035 * t_hit, 0.7, 1.0);
      rgb[0] = static_cast<std::uint8_t>(color.r * fog);
      rgb[1] = static_cast<std::uint8_t>(color.g * fog);
      rgb[2] = static_cast<std::uint8_t>(color.b * fog);
    }
  }
}

}  // namespace roomslam
