#include "core/sim/raycaster.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/common/error.h"
#include "core/common/object_class.h"
#include "core/io/tum_trajectory.h"

namespace roomslam {
namespace {

constexpr double kEpsilon = 1e-9;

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

struct Raycaster::ColumnHit {
  double t_in, t_out;
  int prism;
  int entry_axis;  // box axis of the face entered (0 or 1); walls: 0
};

struct Raycaster::SurfaceHit {
  double t;
  const Prism* surface = nullptr;
  bool top_face = false;
  int entry_axis = 0;
};

Raycaster::Raycaster(const World& world, const SensorSetup& sensor)
    : sensor_(sensor), ceiling_(world.CeilingHeight()) {
  const Eigen::Matrix3d r = sensor.camera_in_base.rotation();
  if (std::fabs(r(2, 2)) > 1e-6 || r(2, 1) > -1.0 + 1e-6) {
    throw InputError("camera_pose", 0,
                     "the simulator renders a level, upright camera (optical axis horizontal)");
  }
  for (const WorldWall& wall : world.walls) {
    Prism p;
    p.from = wall.from;
    p.to = wall.to;
    p.height = wall.height;
    p.glass = wall.glass;
    const Eigen::Vector2d along = wall.to - wall.from;
    const Eigen::Vector2d normal(-along.y(), along.x());
    const double light = FaceLight(normal);
    const Shade s = Scale(wall.glass ? kGlassColor : kWallColor, wall.glass ? 1.0 : light);
    p.color[0] = s.r, p.color[1] = s.g, p.color[2] = s.b;
    prisms_.push_back(p);
  }
  for (std::size_t i = 0; i < world.objects.size(); ++i) {
    const WorldObject& object = world.objects[i];
    Prism p;
    p.center = object.position;
    p.half_extent = 0.5 * object.size.head<2>();
    const double c = std::cos(object.yaw), s = std::sin(object.yaw);
    p.world_to_box << c, s, -s, c;
    p.height = object.size.z();
    p.object = static_cast<int>(i);
    const Rgb color = ObjectClassColor(object.class_name);
    p.color[0] = color.r, p.color[1] = color.g, p.color[2] = color.b;
    prisms_.push_back(p);
  }
}

void Raycaster::CastColumn(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction,
                           std::vector<ColumnHit>* hits) const {
  hits->clear();
  for (std::size_t p = 0; p < prisms_.size(); ++p) {
    const Prism& prism = prisms_[p];
    if (prism.object < 0) {
      const Eigen::Vector2d edge = prism.to - prism.from;
      const double denominator = Cross(direction, edge);
      if (std::fabs(denominator) < kEpsilon) continue;
      const Eigen::Vector2d offset = prism.from - origin;
      const double t = Cross(offset, edge) / denominator;
      const double along = Cross(offset, direction) / denominator;
      if (t > 1e-6 && along >= 0.0 && along <= 1.0) hits->push_back({t, t, static_cast<int>(p), 0});
      continue;
    }
    // Slab test in the box frame.
    const Eigen::Vector2d o = prism.world_to_box * (origin - prism.center);
    const Eigen::Vector2d d = prism.world_to_box * direction;
    double t_in = -std::numeric_limits<double>::infinity();
    double t_out = std::numeric_limits<double>::infinity();
    int axis_in = 0;
    bool missed = false;
    for (int axis = 0; axis < 2 && !missed; ++axis) {
      if (std::fabs(d[axis]) < kEpsilon) {
        missed = std::fabs(o[axis]) > prism.half_extent[axis];
        continue;
      }
      double t0 = (-prism.half_extent[axis] - o[axis]) / d[axis];
      double t1 = (prism.half_extent[axis] - o[axis]) / d[axis];
      if (t0 > t1) std::swap(t0, t1);
      if (t0 > t_in) t_in = t0, axis_in = axis;
      t_out = std::min(t_out, t1);
    }
    if (!missed && t_in <= t_out && t_in > 1e-6) {
      hits->push_back({t_in, t_out, static_cast<int>(p), axis_in});
    }
  }
  std::sort(hits->begin(), hits->end(),
            [](const ColumnHit& a, const ColumnHit& b) { return a.t_in < b.t_in; });
}

Raycaster::SurfaceHit Raycaster::FirstSurface(const std::vector<ColumnHit>& hits, double camera_z,
                                              double slope, double t_plane) const {
  SurfaceHit first{t_plane};
  for (const ColumnHit& hit : hits) {
    if (hit.t_in >= first.t) break;
    const Prism& prism = prisms_[hit.prism];
    const double z_in = camera_z + slope * hit.t_in;
    if (z_in >= 0.0 && z_in <= prism.height) {
      first.t = hit.t_in, first.surface = &prism, first.entry_axis = hit.entry_axis;
      break;
    }
    if (prism.object >= 0 && z_in > prism.height && slope < 0.0) {
      const double t_top = (prism.height - camera_z) / slope;
      if (t_top <= hit.t_out && t_top < first.t) {
        first.t = t_top, first.surface = &prism, first.top_face = true;
        break;
      }
    }
  }
  return first;
}

void Raycaster::Render(const Pose2& base, RaycastImage* image) const {
  const CameraIntrinsics& k = sensor_.camera;
  const int width = k.width, height = k.height;
  image->width = width;
  image->height = height;
  image->depth.assign(static_cast<std::size_t>(width) * height, 0.0f);
  image->rgb.assign(static_cast<std::size_t>(width) * height * 3, 0);
  image->object.assign(static_cast<std::size_t>(width) * height, -1);

  const Eigen::Isometry3d camera = ToIsometry(base) * sensor_.camera_in_base;
  const Eigen::Vector2d origin = camera.translation().head<2>();
  const double camera_z = camera.translation().z();
  const Eigen::Vector2d forward = camera.rotation().col(2).head<2>();
  const Eigen::Vector2d right = camera.rotation().col(0).head<2>();

  std::vector<ColumnHit> hits;
  for (int u = 0; u < width; ++u) {
    // Parametrised by t = depth along the optical axis: the ray reaches forward distance t.
    const Eigen::Vector2d direction = forward + ((u - k.cx) / k.fx) * right;
    CastColumn(origin, direction, &hits);
    for (int v = 0; v < height; ++v) {
      const double slope = -(v - k.cy) / k.fy;  // height gained per metre of depth
      double t_plane = std::numeric_limits<double>::infinity();
      if (slope < -kEpsilon) t_plane = -camera_z / slope;
      if (slope > kEpsilon) t_plane = (ceiling_ - camera_z) / slope;
      const SurfaceHit hit = FirstSurface(hits, camera_z, slope, t_plane);
      const double t_hit = hit.t;
      const Prism* surface = hit.surface;

      const std::size_t pixel = static_cast<std::size_t>(v) * width + u;
      std::uint8_t* rgb = &image->rgb[pixel * 3];
      Shade color{0, 0, 0};
      if (surface == nullptr) {
        if (!std::isfinite(t_hit)) continue;  // the exact horizon with nothing in the way
        image->depth[pixel] = static_cast<float>(t_hit);
        if (slope < 0.0) {
          const Eigen::Vector2d floor = origin + t_hit * direction;
          const bool dark = (static_cast<long>(std::floor(floor.x() / 0.5)) +
                             static_cast<long>(std::floor(floor.y() / 0.5))) % 2 == 0;
          color = Scale(dark ? kFloorDark : kFloorLight, 1.0);
        } else {
          color = Scale(kCeilingColor, 1.0);
        }
      } else if (surface->object < 0) {
        const double z = camera_z + slope * t_hit;
        image->depth[pixel] = surface->glass ? 0.0f : static_cast<float>(t_hit);
        color = (z < 0.08 && !surface->glass) ? Scale(kSkirtingColor, 1.0) : Scale(surface->color, 1.0);
      } else {
        image->depth[pixel] = static_cast<float>(t_hit);
        image->object[pixel] = surface->object;
        if (hit.top_face) {
          color = Scale(surface->color, 1.12);
        } else {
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
