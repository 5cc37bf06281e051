#include "core/sim/sensor_models.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/common/object_class.h"
#include "core/sim/simulator.h"

namespace roomslam {
namespace {

// Independent random streams (the odometry and detection ones are those of the default models).
constexpr std::uint64_t kOdometryStream = 0x6f646f6dULL;
constexpr std::uint64_t kOdometryBiasStream = 0x6f626961ULL;
constexpr std::uint64_t kDetectionStream = 0x64657465ULL;
constexpr std::uint64_t kMissStream = 0x6d697373ULL;
constexpr std::uint64_t kConfusionStream = 0x636f6e66ULL;
constexpr std::uint64_t kFalseBoxStream = 0x66616c73ULL;
constexpr std::uint64_t kClutterStream = 0x636c7574ULL;
constexpr std::uint64_t kCrowdStream = 0x63726f77ULL;

int Poisson(double mean, Random* random) {  // Knuth's method: the means here are small
  if (mean <= 0.0) return 0;
  const double limit = std::exp(-mean);
  int k = 0;
  for (double p = random->Uniform(); p > limit; p *= random->Uniform()) ++k;
  return k;
}

// A depth step this large between neighbours is an edge (metres, at depth z).
double EdgeJump(double z) { return 0.04 + 0.02 * z; }

// Unit-variance noise shared by neighbouring pixels: Gaussian values on a grid of `spacing`
// pixels, interpolated bilinearly and rescaled to unit variance at every pixel.
void SharedNoise(int width, int height, double spacing, Random* random, std::vector<double>* nodes_out,
                 std::vector<double>* noise_out) {
  const int nx = static_cast<int>(std::ceil((width - 1) / spacing)) + 2;
  const int ny = static_cast<int>(std::ceil((height - 1) / spacing)) + 2;
  std::vector<double>& nodes = *nodes_out;
  nodes.resize(static_cast<std::size_t>(nx) * ny);
  for (double& node : nodes) node = random->Gaussian(1.0);
  std::vector<double>& noise = *noise_out;
  noise.resize(static_cast<std::size_t>(width) * height);
  for (int v = 0; v < height; ++v) {
    const double gy = v / spacing;
    const int j = static_cast<int>(gy);
    const double fy = gy - j, wy = (1 - fy) * (1 - fy) + fy * fy;
    for (int u = 0; u < width; ++u) {
      const double gx = u / spacing;
      const int i = static_cast<int>(gx);
      const double fx = gx - i, wx = (1 - fx) * (1 - fx) + fx * fx;
      auto node = [&](int a, int b) { return nodes[static_cast<std::size_t>(b) * nx + a]; };
      const double value = (1 - fy) * ((1 - fx) * node(i, j) + fx * node(i + 1, j)) +
                           fy * ((1 - fx) * node(i, j + 1) + fx * node(i + 1, j + 1));
      noise[static_cast<std::size_t>(v) * width + u] = value / std::sqrt(wx * wy);
    }
  }
}

std::uint16_t Store(double z, const DepthModel& model, double depth_factor) {
  if (!(z >= model.min_range_m && z <= model.max_range_m)) return 0;
  return static_cast<std::uint16_t>(std::lround(std::min(z * depth_factor, 65535.0)));
}

}  // namespace

double DepthNoiseSigma(double z, const DepthModel& model) {
  return model.sigma_base_m + model.sigma_quadratic * (z - model.sigma_offset_m) * (z - model.sigma_offset_m);
}

void SenseDepth(const RaycastImage& truth, const DepthModel& model, double scale, double fx,
                double depth_factor, Random* random, DepthImage* depth, DepthScratch* scratch) {
  DepthScratch local;
  DepthScratch& buffers = scratch ? *scratch : local;
  const int width = truth.width, height = truth.height;
  const std::size_t n = truth.depth.size();
  std::vector<double>& z = buffers.z;
  z.assign(truth.depth.begin(), truth.depth.end());
  auto at = [&](int u, int v) -> double { return truth.depth[static_cast<std::size_t>(v) * width + u]; };

  // Flying pixels: an edge pixel reads somewhere between its own surface and its neighbour's.
  if (model.flying_pixel_rate > 0.0) {
    for (int v = 0; v < height; ++v) {
      for (int u = 0; u < width; ++u) {
        const double here = at(u, v);
        if (here <= 0.0) continue;
        const int neighbours[4][2] = {{u - 1, v}, {u + 1, v}, {u, v - 1}, {u, v + 1}};
        for (const auto& [nu, nv] : neighbours) {
          if (nu < 0 || nv < 0 || nu >= width || nv >= height) continue;
          const double there = at(nu, nv);
          if (there <= 0.0 || std::fabs(there - here) <= EdgeJump(std::min(here, there))) continue;
          if (random->Uniform() < model.flying_pixel_rate) {
            z[static_cast<std::size_t>(v) * width + u] = here + random->Uniform(0.15, 0.85) * (there - here);
          }
          break;
        }
      }
    }
  }
  // Shadows: the projector sits `baseline` beside the camera, so the background just left of a
  // near edge gets no pattern, over fx b (1/z_near - 1/z_far) pixels.
  if (model.baseline_m > 0.0) {
    for (int v = 0; v < height; ++v) {
      for (int u = 1; u < width; ++u) {
        const double near = at(u, v), far = at(u - 1, v);
        if (near <= 0.0 || far <= near + EdgeJump(near)) continue;
        const int band = static_cast<int>(std::ceil(fx * model.baseline_m * (1.0 / near - 1.0 / far)));
        for (int k = 1; k <= band && u - k >= 0; ++k) {
          const double behind = at(u - k, v);
          if (behind > 0.0 && behind <= near + EdgeJump(near)) break;
          z[static_cast<std::size_t>(v) * width + u - k] = 0.0;
        }
      }
    }
  }
  if (model.max_incidence_deg < 90.0) {
    const double min_cos = std::cos(model.max_incidence_deg * std::numbers::pi / 180.0);
    for (std::size_t i = 0; i < n; ++i) {
      if (truth.incidence[i] < min_cos) z[i] = 0.0;
    }
  }
  if (scale > 0.0) {
    const double shared = model.correlated_fraction;
    if (shared > 0.0) {
      SharedNoise(width, height, std::max(1.0, model.correlation_px * width / 640.0), random, &buffers.nodes,
                  &buffers.noise);
    }
    const std::vector<double>& field = buffers.noise;
    for (std::size_t i = 0; i < n; ++i) {
      if (z[i] <= 0.0) continue;
      const double sigma = scale * DepthNoiseSigma(z[i], model);
      z[i] += shared > 0.0 ? sigma * std::sqrt(shared) * field[i] + random->Gaussian(sigma * std::sqrt(1.0 - shared))
                           : random->Gaussian(sigma);
    }
  }
  if (model.disparity_step > 0.0) {
    for (double& value : z) {
      if (value > 0.0) value = 1.0 / (std::max(1.0, std::round(1.0 / (value * model.disparity_step))) * model.disparity_step);
    }
  }
  for (int blob = Poisson(model.dropouts_per_frame, random); blob > 0; --blob) {
    const double cu = random->Uniform(0.0, width), cv = random->Uniform(0.0, height);
    const double radius = model.dropout_radius_px * width / 640.0;
    const double ru = radius * random->Uniform(0.5, 1.5), rv = radius * random->Uniform(0.5, 1.5);
    for (int v = std::max(0, static_cast<int>(cv - rv)); v <= std::min(height - 1, static_cast<int>(cv + rv)); ++v) {
      for (int u = std::max(0, static_cast<int>(cu - ru)); u <= std::min(width - 1, static_cast<int>(cu + ru)); ++u) {
        const double du = (u - cu) / ru, dv = (v - cv) / rv;
        if (du * du + dv * dv <= 1.0) z[static_cast<std::size_t>(v) * width + u] = 0.0;
      }
    }
  }
  depth->width = width;
  depth->height = height;
  depth->pixels.resize(n);
  for (std::size_t i = 0; i < n; ++i) depth->pixels[i] = z[i] > 0.0 ? Store(z[i], model, depth_factor) : 0;
}

namespace {

// Classes a YOLO-class detector mixes up, in groups; a class in several groups may become any
// class of them.
const std::vector<std::vector<const char*>>& ConfusableGroups() {
  static const std::vector<std::vector<const char*>> groups = {
      {"chair", "sofa", "bench"}, {"tvmonitor", "laptop"},   {"dining table", "bench"}, {"bed", "sofa"},
      {"bottle", "cup", "vase"},  {"pottedplant", "vase"},   {"refrigerator", "oven"},  {"sink", "toilet"},
  };
  return groups;
}

std::vector<std::string> ConfusableWith(const std::string& name) {
  const std::string key = ObjectClassKey(name);
  std::vector<std::string> others;
  for (const auto& group : ConfusableGroups()) {
    if (std::none_of(group.begin(), group.end(), [&](const char* c) { return ObjectClassKey(c) == key; })) continue;
    for (const char* c : group) {
      if (ObjectClassKey(c) != key && std::find(others.begin(), others.end(), c) == others.end()) others.push_back(c);
    }
  }
  return others;
}

// The classes false boxes are given: what an indoor scene makes a detector see.
constexpr const char* kFalseClasses[] = {"chair",       "sofa",   "bench", "dining table", "tvmonitor",
                                         "laptop",      "bottle", "cup",   "pottedplant",  "bed",
                                         "refrigerator", "sink",  "book",  "clock"};

}  // namespace

DetectionSimulator::DetectionSimulator(const DetectionModel& model, double noise_scale, double fx, std::uint64_t seed)
    : model_(model),
      noise_scale_(noise_scale),
      fx_(fx),
      boxes_(seed ^ kDetectionStream),
      misses_(seed ^ kMissStream),
      confusions_(seed ^ kConfusionStream),
      false_boxes_(seed ^ kFalseBoxStream) {}

std::vector<Detection> DetectionSimulator::Detect(const std::vector<const WorldObject*>& objects,
                                                  const RaycastImage& image) {
  struct Extent {
    int count = 0, u0 = 1 << 30, v0 = 1 << 30, u1 = -1, v1 = -1;
  };
  std::vector<Extent> extents(objects.size());
  for (int v = 0; v < image.height; ++v) {
    for (int u = 0; u < image.width; ++u) {
      const int object = image.object[static_cast<std::size_t>(v) * image.width + u];
      if (object < 0) continue;
      Extent& e = extents[static_cast<std::size_t>(object)];
      ++e.count;
      e.u0 = std::min(e.u0, u), e.v0 = std::min(e.v0, v);
      e.u1 = std::max(e.u1, u), e.v1 = std::max(e.v1, v);
    }
  }
  const double effect = std::min(1.0, noise_scale_);  // detection noise 0: perfect boxes
  // Runs of misses: every object's state moves on every frame, in view or not.
  const bool runs = model_.miss_run_frames > 1.0;
  if (runs) {
    missing_.resize(objects.size(), false);
    const double miss = model_.miss_rate * effect;
    const double leave = 1.0 / model_.miss_run_frames, enter = std::min(1.0, miss / (1.0 - miss) * leave);
    for (std::size_t i = 0; i < objects.size(); ++i) {
      missing_[i] = misses_.Uniform() < (missing_[i] ? 1.0 - leave : enter);
    }
  }
  const int min_pixels = std::max(40, static_cast<int>(0.0015 * image.width * image.height));
  const double jitter = model_.jitter_px * image.width / 640.0 * noise_scale_;
  auto clamped = [&](double x_min, double y_min, double x_max, double y_max, Detection* d) {
    d->x_min = std::clamp(std::min(x_min, x_max), 0.0, image.width - 1.0);
    d->x_max = std::clamp(std::max(x_min, x_max), 0.0, image.width - 1.0);
    d->y_min = std::clamp(std::min(y_min, y_max), 0.0, image.height - 1.0);
    d->y_max = std::clamp(std::max(y_min, y_max), 0.0, image.height - 1.0);
  };
  std::vector<Detection> detections;
  for (std::size_t i = 0; i < extents.size(); ++i) {
    const Extent& e = extents[i];
    if (objects[i]->clutter || e.count < min_pixels) continue;
    const bool missed = runs ? missing_[i] : boxes_.Uniform() < model_.miss_rate * effect;
    const double score = boxes_.Uniform(0.55, 0.99);
    double box[4] = {e.u0 - 0.5, e.v0 - 0.5, e.u1 + 0.5, e.v1 + 0.5};
    const double sigma_u = jitter + model_.jitter_fraction * (box[2] - box[0]) * noise_scale_;
    const double sigma_v = jitter + model_.jitter_fraction * (box[3] - box[1]) * noise_scale_;
    for (int k = 0; k < 4; ++k) box[k] += boxes_.Gaussian(k % 2 == 0 ? sigma_u : sigma_v);
    if (missed) continue;
    Detection d;
    d.class_name = objects[i]->class_name;
    if (model_.confusion_rate > 0.0 && confusions_.Uniform() < model_.confusion_rate * effect) {
      const std::vector<std::string> others = ConfusableWith(d.class_name);
      if (!others.empty()) d.class_name = others[static_cast<std::size_t>(confusions_.Uniform() * others.size())];
    }
    d.score = score;
    clamped(box[0], box[1], box[2], box[3], &d);
    detections.push_back(d);
    if (boxed_frames_.size() < objects.size()) boxed_frames_.resize(objects.size(), 0);
    ++boxed_frames_[i];
  }
  // False boxes, centred on a wall or a piece of furniture, of a size such things have.
  for (int k = Poisson(model_.false_per_frame * effect, &false_boxes_); k > 0; --k) {
    for (int attempt = 0; attempt < 20; ++attempt) {
      const int u = std::min(image.width - 1, static_cast<int>(false_boxes_.Uniform() * image.width));
      const int v = std::min(image.height - 1, static_cast<int>(false_boxes_.Uniform() * image.height));
      const std::size_t pixel = static_cast<std::size_t>(v) * image.width + u;
      const auto surface = image.surface[pixel];
      const double z = image.depth[pixel];
      if ((surface != RaycastImage::kWall && surface != RaycastImage::kObject) || z <= 0.0) continue;
      Detection d;
      d.class_name = kFalseClasses[static_cast<std::size_t>(false_boxes_.Uniform() * std::size(kFalseClasses))];
      const double half_u = 0.5 * fx_ * false_boxes_.Uniform(0.3, 1.2) / z;
      const double half_v = 0.5 * fx_ * false_boxes_.Uniform(0.3, 1.2) / z;
      d.score = false_boxes_.Uniform() < model_.false_high_score ? false_boxes_.Uniform(0.5, 0.8)
                                                                 : false_boxes_.Uniform(0.2, 0.5);
      clamped(u - half_u, v - half_v, u + half_u, v + half_v, &d);
      if (d.x_max - d.x_min >= 4.0 && d.y_max - d.y_min >= 4.0) detections.push_back(d);
      break;
    }
  }
  return detections;
}

SimulatedOdometry SimulateOdometry(const RobotPath& path, const std::vector<Pose2>& frame_poses,
                                   const std::vector<double>& frame_times, const OdometryModel& model,
                                   double noise_scale, std::uint64_t seed) {
  Random noise(seed ^ kOdometryStream);
  Random draws(seed ^ kOdometryBiasStream);
  SimulatedOdometry out;
  auto symmetric = [&draws](double bound) { return bound > 0.0 ? draws.Uniform(-bound, bound) : 0.0; };
  out.wheel_radius_error = symmetric(model.wheel_radius_error);
  out.wheelbase_error = symmetric(model.wheelbase_error);
  out.time_offset_s = symmetric(model.max_time_offset_s);

  std::vector<double> times = frame_times;
  std::vector<Pose2> truth = frame_poses;
  if (model.rate_hz > 0.0) {  // its own clock, starting before the first frame, ending after the last
    const double period = 1.0 / model.rate_hz, start = -period + draws.Uniform(0.0, period);
    const double end = frame_times.empty() ? 0.0 : frame_times.back() + period;
    times.clear();
    truth.clear();
    for (long k = 0; start + k * period <= end; ++k) {
      times.push_back(start + k * period);
      truth.push_back(path.PoseAt(times.back()));
    }
  }
  struct Burst {
    double start, end, extra, heading;
  };
  std::vector<Burst> bursts;
  if (model.slips_per_minute > 0.0 && !times.empty()) {
    for (double t = 0.0;;) {
      t += -std::log(1.0 - draws.Uniform()) * 60.0 / model.slips_per_minute;
      if (t > times.back()) break;
      const double duration = model.slip_duration_s * draws.Uniform(0.5, 1.5);
      bursts.push_back({t, t + duration, draws.Uniform(0.0, model.slip_extra), draws.Gaussian(model.slip_heading_sigma_rad)});
    }
  }
  out.slip_bursts = static_cast<int>(bursts.size());

  Pose2 pose = truth.empty() ? Pose2() : truth.front();
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (i > 0) {
      const Pose2 step = truth[i - 1].inverse() * truth[i];
      const double radius = 1.0 + out.wheel_radius_error, turns = radius * (1.0 + out.wheelbase_error);
      Eigen::Vector2d translation = radius * step.translation();
      double rotation = turns * step.theta();
      for (const Burst& b : bursts) {
        if (times[i] < b.start || times[i - 1] >= b.end) continue;
        const double inside = std::min(times[i], b.end) - std::max(times[i - 1], b.start);
        translation *= 1.0 + b.extra;
        rotation += b.heading * inside / (b.end - b.start);
      }
      const Pose2 measured = model.rate_hz > 0.0 || out.wheel_radius_error != 0.0 || out.wheelbase_error != 0.0 ||
                                     !bursts.empty()
                                 ? Pose2(translation, rotation)
                                 : step;
      pose = pose * NoisyOdometryStep(measured, noise_scale, &noise);
    }
    out.poses.push_back({times[i] + out.time_offset_s, ToIsometry(pose)});
  }
  return out;
}

namespace {

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

bool SegmentsCross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                   const Eigen::Vector2d& d) {
  const double d1 = Cross(b - a, c - a), d2 = Cross(b - a, d - a);
  const double d3 = Cross(d - c, a - c), d4 = Cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

struct Footprint {
  Eigen::Vector2d center, half;
  double yaw;
  Eigen::Vector2d Local(const Eigen::Vector2d& p) const {
    return Eigen::Rotation2Dd(-yaw) * (p - center);
  }
  std::vector<Eigen::Vector2d> Corners() const {
    std::vector<Eigen::Vector2d> corners;
    for (const auto& [sx, sy] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
      corners.push_back(center + Eigen::Rotation2Dd(yaw) * Eigen::Vector2d(sx * half.x(), sy * half.y()));
    }
    return corners;
  }
  double Distance(const Eigen::Vector2d& p) const {
    return (Local(p).cwiseAbs() - half).cwiseMax(0.0).norm();
  }
  bool Crosses(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
    if (Distance(a) == 0.0 || Distance(b) == 0.0) return true;
    const auto c = Corners();
    for (std::size_t i = 0; i < 4; ++i) {
      if (SegmentsCross(a, b, c[i], c[(i + 1) % 4])) return true;
    }
    return false;
  }
};

bool PointInPolygon(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& polygon) {
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}

// The smallest distance from the path to the footprint, on samples 5 cm apart.
double PathClearance(const std::vector<Eigen::Vector2d>& path, const Footprint& box) {
  double clearance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Eigen::Vector2d d = path[i + 1] - path[i];
    const int steps = std::max(1, static_cast<int>(std::ceil(d.norm() / 0.05)));
    for (int s = 0; s <= steps; ++s) clearance = std::min(clearance, box.Distance(path[i] + (double(s) / steps) * d));
  }
  return clearance;
}

}  // namespace

int AddClutter(const SceneModel& model, std::uint64_t seed, World* world) {
  if (model.clutter_per_wall_m <= 0.0) return 0;
  Random random(seed ^ kClutterStream);
  std::vector<Footprint> taken;
  for (const WorldObject& o : world->objects) taken.push_back({o.position, 0.5 * o.size.head<2>(), o.yaw});
  const std::vector<WorldWall> walls = world->walls;
  int placed = 0;
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const Eigen::Vector2d along = walls[w].to - walls[w].from;
    const double length = along.norm();
    const Eigen::Vector2d unit = along / length, normal(-unit.y(), unit.x());
    for (int count = Poisson(model.clutter_per_wall_m * length, &random); count > 0; --count) {
      const double width = random.Uniform(0.4, 1.2), depth = random.Uniform(0.3, 0.6);
      const double height = random.Uniform(0.5, 2.0), at = random.Uniform(0.0, 1.0);
      const double side = random.Uniform() < 0.5 ? 1.0 : -1.0;
      if (length < width + 0.2) continue;
      const double s = 0.1 + 0.5 * width + at * (length - width - 0.2);
      const Footprint box{walls[w].from + s * unit + side * (0.5 * depth + 0.02) * normal,
                          Eigen::Vector2d(0.5 * width, 0.5 * depth), std::atan2(unit.y(), unit.x())};
      // Inside a room (when the world says where they are), clear of the other walls, the
      // furniture and the robot's way.
      if (!world->rooms.empty() && std::none_of(world->rooms.begin(), world->rooms.end(), [&](const WorldRoom& r) {
            return PointInPolygon(box.center, r.polygon);
          })) {
        continue;
      }
      bool clear = true;
      for (std::size_t o = 0; o < walls.size() && clear; ++o) clear = o == w || !box.Crosses(walls[o].from, walls[o].to);
      for (const Footprint& other : taken) {
        for (const Eigen::Vector2d& corner : other.Corners()) clear = clear && box.Distance(corner) > 0.05;
        for (const Eigen::Vector2d& corner : box.Corners()) clear = clear && other.Distance(corner) > 0.05;
        clear = clear && box.Distance(other.center) > 0.05;
      }
      if (!clear || PathClearance(world->path, box) < 0.6) continue;
      taken.push_back(box);
      WorldObject object;
      object.class_name = height > 1.2 ? "cupboard" : "cartons";
      object.clutter = true;
      object.position = box.center;
      object.size = Eigen::Vector3d(width, depth, height);
      object.yaw = box.yaw;
      world->objects.push_back(object);
      ++placed;
    }
  }
  return placed;
}

Crowd::Crowd(const SceneModel& model, const std::vector<Eigen::Vector2d>& path, std::uint64_t seed) : path_(path) {
  along_.push_back(0.0);
  for (std::size_t i = 0; i + 1 < path_.size(); ++i) along_.push_back(along_.back() + (path_[i + 1] - path_[i]).norm());
  if (along_.back() <= 0.0) return;
  Random random(seed ^ kCrowdStream);
  for (int k = 0; k < static_cast<int>(model.people); ++k) {
    walkers_.push_back({random.Uniform(0.0, 2.0 * along_.back()), random.Uniform(-0.5, 0.5),
                        model.person_speed_m_per_s * random.Uniform(0.8, 1.2)});
  }
}

std::vector<WorldObject> Crowd::At(double t) const {
  std::vector<WorldObject> people;
  const double total = along_.back();
  for (const Walker& w : walkers_) {
    const double s = std::fmod(w.start + w.speed * t, 2.0 * total);
    const bool back = s > total;
    const double arc = back ? 2.0 * total - s : s;
    const std::size_t i = std::min<std::size_t>(
        static_cast<std::size_t>(std::upper_bound(along_.begin(), along_.end(), arc) - along_.begin()), along_.size() - 1) - 1;
    const double span = along_[i + 1] - along_[i];
    if (span <= 0.0) continue;
    const Eigen::Vector2d direction = (path_[i + 1] - path_[i]) / span;
    WorldObject person;
    person.class_name = "person";
    person.position = path_[i] + (arc - along_[i]) * direction + w.side * Eigen::Vector2d(-direction.y(), direction.x());
    person.size = Eigen::Vector3d(0.45, 0.3, 1.7);
    person.yaw = std::atan2(direction.y(), direction.x()) + (back ? std::numbers::pi : 0.0);
    people.push_back(person);
  }
  return people;
}

}  // namespace roomslam
