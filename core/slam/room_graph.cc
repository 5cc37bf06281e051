#include "core/slam/room_graph.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <initializer_list>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <stdexcept>
#include <unordered_set>
#include <vector>

#include "core/common/polygon.h"
#include "core/slam/internal/residuals.h"

namespace roomslam {

// The problem and its parameter blocks, which live as long as the job; the methods build it.
struct GraphJob::Data {
  explicit Data(const GraphOptions& options);

  // A parameter block, set from the map's estimate when first asked for.
  double* PoseBlock(const SlamMap& map, int k);
  double* WallBlock(const SlamMap& map, int w);
  double* ObjectBlock(const SlamMap& map, int o);
  // The thickness of wall w, with its prior, for a measurement from the side opposite `face`.
  double* ThicknessBlock(const SlamMap& map, int w, int face);
  // Each returns the number of edges it added.
  int AddPoseEdges(const SlamMap& map, const GraphSelection& selection, const std::unordered_set<int>& in);
  int AddObservations(const SlamMap& map, int k, const std::unordered_set<int>& walls,
                      const std::unordered_set<int>& objects);
  int AddLandmarkPriors(const SlamMap& map, const GraphSelection& selection);
  int AddSquareWalls(const SlamMap& map);

  // Every parameter block lives in `buffer`, reserved (Reserve) before the first is made, in the
  // order they are made: Ceres orders a covariance computation's blocks by their addresses, and
  // blocks scattered over the heap (a map's nodes) made the marginals, and so the map, differ in
  // their last digits from one run to the next.
  std::vector<double> buffer;
  void Reserve(std::size_t values) { buffer.reserve(values); }
  // The block of `id` in `index`, made in `buffer` from `initial` the first time it is asked for.
  double* Block(std::map<int, double*>* index, int id, std::initializer_list<double> initial);
  std::map<int, double*> poses;           // x, y, theta
  std::map<int, double*> walls, objects;  // rho, theta; x, y
  std::map<int, double*> room_directions;  // by room id: what its square walls are square to
  std::map<int, double*> scalars;          // one: the odometry scale (GraphSelection::odometry_scale_sigma)
  std::map<int, double*> thicknesses;      // by wall id: walls measured from both sides
  std::map<int, int> faces;                // by wall id: the side of its first measurement
  double* odometry_scale = nullptr;
  std::unordered_set<int> constant_poses;  // context keyframes: never written back
  ceres::Problem problem;

  MotionOptions motion;
  double huber_delta, sigma_rho, sigma_theta, square_sigma, square_gate, thickness_sigma;
  int without_loop_from = -1;  // GraphSelection::without_loop_from
  bool LeftOut(int k, const std::vector<int>& observers) const {
    return without_loop_from >= 0 && k >= without_loop_from && !observers.empty() &&
           observers.front() < without_loop_from;
  }
  Eigen::Vector3d entry_prior_sigma;
};

Eigen::Vector3d OdometrySigma(const Pose2& motion, const MotionOptions& o) {
  const double d = motion.translation().norm();
  const double a = std::fabs(motion.theta());
  const double translation = std::max(o.min_translation_sigma_m, o.translation_sigma_per_m * d);
  const double rotation =
      std::max(o.min_rotation_sigma_rad, o.rotation_sigma_per_rad * a + o.rotation_sigma_per_m * d);
  return {translation, translation, rotation};
}

std::optional<SquareWalls> FindSquareWalls(const SlamMap& map, const std::vector<int>& walls, double gate) {
  constexpr double kQuarter = std::numbers::pi / 2.0;
  const auto off_square = [](double a, double b) { return std::fabs(std::remainder(a - b, kQuarter)); };
  const auto weight = [&](int w) { return std::max(map.walls[w].SeenLength(), 0.1); };
  // The direction most of the seen length lies within the gate of, then the mean of that part.
  double best_support = 0.0, best_theta = 0.0;
  for (const int i : walls) {
    double support = 0.0;
    for (const int j : walls) {
      if (off_square(map.walls[j].line.theta, map.walls[i].line.theta) <= gate) support += weight(j);
    }
    if (support > best_support) best_support = support, best_theta = map.walls[i].line.theta;
  }
  QuarterTurnMean mean;
  for (const int w : walls) {
    if (off_square(map.walls[w].line.theta, best_theta) <= gate) mean.Add(map.walls[w].line.theta, weight(w));
  }
  const std::optional<double> direction = mean.Mean();
  if (!direction) return std::nullopt;
  SquareWalls square{*direction, {}};
  for (const int w : walls) {
    if (off_square(map.walls[w].line.theta, *direction) <= gate) square.walls.push_back(w);
  }
  if (square.walls.size() < 2) return std::nullopt;
  return square;
}

namespace {

// Each room's walls that `in_graph` takes and that are square to each other, by room id.
template <typename InGraph>
std::map<int, SquareWalls> SquareGroups(const SlamMap& map, InGraph in_graph, double gate) {
  std::map<int, SquareWalls> groups;
  for (const Room& room : map.rooms) {
    if (room.merged_into >= 0) continue;
    std::vector<int> members;
    for (const int w : room.walls) {
      if (in_graph(w)) members.push_back(w);
    }
    for (const int w : room.free_walls) {
      if (in_graph(w) && std::find(members.begin(), members.end(), w) == members.end()) members.push_back(w);
    }
    if (auto square = FindSquareWalls(map, members, gate)) groups.emplace(room.id, std::move(*square));
  }
  return groups;
}

}  // namespace

GraphSummary MeasureGraph(const SlamMap& map, const GraphSelection& selection, const GraphOptions& options) {
  GraphSummary summary;
  const std::unordered_set<int> in(selection.keyframes.begin(), selection.keyframes.end());
  const std::unordered_set<int> walls(selection.walls.begin(), selection.walls.end());
  const std::unordered_set<int> objects(selection.objects.begin(), selection.objects.end());
  std::unordered_set<int> measured_walls;  // selected walls that enter the graph
  summary.nodes = static_cast<int>(selection.keyframes.size() + walls.size() + objects.size());
  for (const int k : selection.keyframes) {
    const Keyframe& kf = map.keyframes[k];
    summary.edges += in.count(k - 1) > 0 || !selection.fixed_keyframes.count(k);
    for (const auto& o : kf.walls) {
      if (!walls.count(o.wall)) continue;
      ++summary.edges;
      measured_walls.insert(o.wall);
    }
    for (const auto& o : kf.objects) summary.edges += objects.count(o.object) > 0;
  }
  if (selection.landmark_priors) {
    for (const int w : walls) {
      if (map.walls[w].prior_information.trace() <= 0.0) continue;
      ++summary.edges;
      measured_walls.insert(w);
    }
    for (const int o : objects) summary.edges += map.objects[o].prior_information.trace() > 0.0;
  }
  if (options.backend.square_sigma_deg > 0.0) {
    const auto groups = SquareGroups(map, [&](int w) { return measured_walls.count(w) > 0; },
                                     options.backend.square_gate_deg * kDegree);
    for (const auto& [room, square] : groups) summary.edges += static_cast<int>(square.walls.size());
  }
  return summary;
}

GraphJob::Data::Data(const GraphOptions& options)
    : motion(options.motion),
      huber_delta(options.backend.huber_delta),
      sigma_rho(options.wall_sigma_rho_m),
      sigma_theta(options.wall_sigma_theta_deg * kDegree),
      square_sigma(options.backend.square_sigma_deg * kDegree),
      square_gate(options.backend.square_gate_deg * kDegree),
      thickness_sigma(options.backend.wall_thickness_sigma_m),
      entry_prior_sigma(options.backend.entry_prior_sigma_m, options.backend.entry_prior_sigma_m,
                        options.backend.entry_prior_sigma_deg * kDegree) {}

double* GraphJob::Data::Block(std::map<int, double*>* index, int id, std::initializer_list<double> initial) {
  auto [it, added] = index->try_emplace(id, nullptr);
  if (added) {
    // Within the capacity reserved, growing moves nothing: the blocks made before stay where they are.
    if (buffer.size() + initial.size() > buffer.capacity()) {
      throw std::logic_error("GraphJob: more parameter blocks than reserved");
    }
    it->second = buffer.data() + buffer.size();
    buffer.insert(buffer.end(), initial);
  }
  return it->second;
}

double* GraphJob::Data::PoseBlock(const SlamMap& map, int k) {
  const Pose2& p = map.keyframes[k].pose;
  return Block(&poses, k, {p.x(), p.y(), p.theta()});
}

double* GraphJob::Data::WallBlock(const SlamMap& map, int w) {
  return Block(&walls, w, {map.walls[w].line.rho, map.walls[w].line.theta});
}

double* GraphJob::Data::ObjectBlock(const SlamMap& map, int o) {
  return Block(&objects, o, {map.objects[o].position.x(), map.objects[o].position.y()});
}

double* GraphJob::Data::ThicknessBlock(const SlamMap& map, int w, int face) {
  const bool added = !thicknesses.count(w);
  const Wall& wall = map.walls[w];
  double* t = Block(&thicknesses, w, {wall.thickness_face == face ? wall.thickness_m : 0.0});
  if (added) {
    faces[w] = face;
    problem.AddResidualBlock(backend::ScalarPriorResidual::Create(0.0, thickness_sigma), nullptr, t);
    problem.SetParameterLowerBound(t, 0, 0.0);
  }
  return t;
}

namespace {

// The side a wall's first measurement came from (WallObservation::sign); 0 if none.
int FaceSign(const SlamMap& map, int w) {
  const Wall& wall = map.walls[w];
  if (wall.observers.empty()) return 0;
  for (const WallObservation& o : map.keyframes[wall.observers.front()].walls) {
    if (o.wall == w) return o.sign;
  }
  return 0;
}

}  // namespace

// Odometry between consecutive keyframes; where the one before is not in the selection, the
// prior that holds a visit's first pose where the previous room left it.
int GraphJob::Data::AddPoseEdges(const SlamMap& map, const GraphSelection& selection,
                                 const std::unordered_set<int>& in) {
  int edges = 0;
  if (selection.odometry_scale_sigma > 0.0) {
    odometry_scale = Block(&scalars, 0, {1.0});
    problem.AddResidualBlock(backend::ScalarPriorResidual::Create(1.0, selection.odometry_scale_sigma), nullptr,
                             odometry_scale);
    ++edges;
  }
  for (const int k : selection.keyframes) {
    const Keyframe& kf = map.keyframes[k];
    double* pose = PoseBlock(map, k);
    if (in.count(k - 1)) {
      const Pose2 step = odometry_scale ? map.keyframes[k - 1].raw_odometry.inverse() * kf.raw_odometry
                                        : map.keyframes[k - 1].odometry.inverse() * kf.odometry;
      const Eigen::Vector3d sigma = OdometrySigma(step, motion);
      if (odometry_scale) {
        problem.AddResidualBlock(backend::OdometryResidual::CreateScaled(step, sigma), nullptr,
                                 PoseBlock(map, k - 1), pose, odometry_scale);
      } else {
        problem.AddResidualBlock(backend::OdometryResidual::Create(step, sigma), nullptr, PoseBlock(map, k - 1),
                                 pose);
      }
      ++edges;
    } else if (!selection.fixed_keyframes.count(k)) {
      const Pose2 prior = kf.entry ? kf.entry_prior : kf.pose;
      problem.AddResidualBlock(backend::PosePriorResidual::Create(prior, entry_prior_sigma), nullptr, pose);
      ++edges;
    }
  }
  return edges;
}

// Keyframe k's measurements of the given landmarks, under a robust loss (one loss object per
// residual block; the problem owns and deletes them).
int GraphJob::Data::AddObservations(const SlamMap& map, int k, const std::unordered_set<int>& selected_walls,
                                    const std::unordered_set<int>& selected_objects) {
  int edges = 0;
  const Keyframe& kf = map.keyframes[k];
  for (const WallObservation& o : kf.walls) {
    if (!selected_walls.count(o.wall) || LeftOut(k, map.walls[o.wall].observers)) continue;
    const int face = thickness_sigma > 0.0 ? FaceSign(map, o.wall) : 0;
    if (face != 0 && o.sign != face) {
      problem.AddResidualBlock(backend::OtherFaceResidual::Create(o.measured, o.sign, sigma_rho, sigma_theta),
                               new ceres::HuberLoss(huber_delta), PoseBlock(map, k), WallBlock(map, o.wall),
                               ThicknessBlock(map, o.wall, face));
      ++edges;
      continue;
    }
    problem.AddResidualBlock(backend::WallResidual::Create(o.measured, o.sign, sigma_rho, sigma_theta),
                             new ceres::HuberLoss(huber_delta), PoseBlock(map, k), WallBlock(map, o.wall));
    ++edges;
  }
  for (const ObjectObservation& o : kf.objects) {
    if (!selected_objects.count(o.object) || LeftOut(k, map.objects[o.object].observers)) continue;
    problem.AddResidualBlock(backend::ObjectResidual::Create(o.position, map.ObservationCovariance(kf, o)),
                             new ceres::HuberLoss(huber_delta), PoseBlock(map, k), ObjectBlock(map, o.object));
    ++edges;
  }
  return edges;
}

// The priors that retired visits left on the selected walls and objects.
int GraphJob::Data::AddLandmarkPriors(const SlamMap& map, const GraphSelection& selection) {
  int edges = 0;
  for (const int w : selection.walls) {
    const Wall& wall = map.walls[w];
    if (wall.prior_information.trace() <= 0.0) continue;
    problem.AddResidualBlock(backend::WallPriorResidual::Create(wall.prior, wall.prior_information), nullptr,
                             WallBlock(map, w));
    ++edges;
  }
  for (const int o : selection.objects) {
    const Object& object = map.objects[o];
    if (object.prior_information.trace() <= 0.0) continue;
    problem.AddResidualBlock(backend::PointPriorResidual::Create(object.prior, object.prior_information),
                             nullptr, ObjectBlock(map, o));
    ++edges;
  }
  return edges;
}

// Each room's walls in the problem (measured or with a prior) that are square to each other,
// held square to a direction of the room's (SquareWallResidual, under the robust loss).
int GraphJob::Data::AddSquareWalls(const SlamMap& map) {
  if (square_sigma <= 0.0) return 0;
  constexpr double kQuarter = std::numbers::pi / 2.0;
  int edges = 0;
  const auto groups = SquareGroups(map, [&](int w) { return walls.count(w) > 0; }, square_gate);
  for (const auto& [room, square] : groups) {
    double* direction = Block(&room_directions, room, {square.direction});
    for (const int w : square.walls) {
      double* wall = WallBlock(map, w);
      const double offset = std::round((wall[1] - *direction) / kQuarter) * kQuarter;
      problem.AddResidualBlock(backend::SquareWallResidual::Create(offset, square_sigma),
                               new ceres::HuberLoss(huber_delta), wall, direction);
      ++edges;
    }
  }
  return edges;
}

GraphJob::GraphJob(const SlamMap& map, const GraphSelection& selection, const GraphOptions& options)
    : data_(std::make_unique<Data>(options)), max_iterations_(options.backend.max_iterations) {
  if (selection.keyframes.empty()) return;
  Data& d = *data_;
  d.without_loop_from = selection.without_loop_from;
  const std::unordered_set<int> in(selection.keyframes.begin(), selection.keyframes.end());
  const std::unordered_set<int> selected_walls(selection.walls.begin(), selection.walls.end());
  const std::unordered_set<int> selected_objects(selection.objects.begin(), selection.objects.end());
  newest_keyframe_ = *std::max_element(selection.keyframes.begin(), selection.keyframes.end());
  newest_before_ = map.keyframes[newest_keyframe_].pose;

  // Other keyframes that observed a selected landmark, found through the landmarks' observer
  // lists so that building the job does not grow with the length of the run.
  // Each landmark contributes its newest kMaxContext observers from outside the selection: a
  // wall seen on every pass along a corridor would otherwise bring the whole run with it.
  constexpr std::size_t kMaxContext = 60;
  std::set<int> observers;
  auto add_context = [&](const std::vector<int>& list) {
    std::size_t taken = 0;
    for (auto it = list.rbegin(); it != list.rend() && taken < kMaxContext; ++it) {
      if (in.count(*it)) continue;
      observers.insert(*it);
      ++taken;
    }
  };
  for (const int w : selection.walls) add_context(map.walls[w].observers);
  for (const int o : selection.objects) add_context(map.objects[o].observers);
  // Poses: the selection's and the context's; walls and objects: the selection's; a direction
  // for each room at most (rooms can outnumber walls: a 3 x 3 grid of rooms has 8 lines), and
  // the odometry scale.
  d.Reserve(3 * (selection.keyframes.size() + observers.size()) + 3 * selection.walls.size() +
            2 * selection.objects.size() + map.rooms.size() + 1);
  summary_.edges += d.AddPoseEdges(map, selection, in);
  for (const int k : selection.keyframes) summary_.edges += d.AddObservations(map, k, selected_walls, selected_objects);
  if (selection.landmark_priors) {
    summary_.edges += d.AddLandmarkPriors(map, selection);
    summary_.edges += d.AddSquareWalls(map);
    summary_.nodes = static_cast<int>(selection.keyframes.size() + d.walls.size() + d.objects.size());
    return;
  }
  for (const int k : observers) {
    summary_.edges += d.AddObservations(map, k, selected_walls, selected_objects);
    if (!d.poses.count(k)) continue;  // none of its measurements entered
    d.constant_poses.insert(k);
    d.problem.SetParameterBlockConstant(d.poses.at(k));
  }
  for (const int k : selection.fixed_keyframes) {
    if (d.poses.count(k)) d.problem.SetParameterBlockConstant(d.poses.at(k));
  }
  summary_.edges += d.AddSquareWalls(map);
  summary_.nodes = static_cast<int>(selection.keyframes.size() + d.walls.size() + d.objects.size());
}

GraphJob::~GraphJob() = default;

void GraphJob::Solve() {
  const auto start = std::chrono::steady_clock::now();
  if (data_->poses.empty()) return;
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.max_num_iterations = max_iterations_;
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &data_->problem, &summary);
  summary_.iterations = static_cast<int>(summary.iterations.size());
  summary_.initial_cost = summary.initial_cost;
  summary_.final_cost = summary.final_cost;
  if (data_->odometry_scale) summary_.odometry_scale = *data_->odometry_scale;
  summary_.milliseconds =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

LandmarkCovariances GraphJob::Covariances(int anchor, const std::vector<int>& poses) {
  LandmarkCovariances result;
  Data& d = *data_;
  if (d.poses.count(anchor)) d.problem.SetParameterBlockConstant(d.poses.at(anchor));
  std::vector<std::pair<const double*, const double*>> blocks;
  for (const auto& [w, p] : d.walls) blocks.emplace_back(p, p);
  for (const auto& [o, p] : d.objects) blocks.emplace_back(p, p);
  std::vector<int> wanted;  // the asked-for poses the problem holds and may vary
  for (const int k : poses) {
    if (k == anchor || !d.poses.count(k) || d.constant_poses.count(k)) continue;
    wanted.push_back(k);
    blocks.emplace_back(d.poses.at(k), d.poses.at(k));
  }
  if (blocks.empty()) return result;
  ceres::Covariance::Options options;
  options.algorithm_type = ceres::SPARSE_QR;
  options.num_threads = 1;
  ceres::Covariance covariance(options);
  if (!covariance.Compute(blocks, &d.problem)) return result;
  const auto get = [&](const double* p) {
    Eigen::Matrix<double, 2, 2, Eigen::RowMajor> c;
    covariance.GetCovarianceBlock(p, p, c.data());
    return Eigen::Matrix2d(c);
  };
  for (const auto& [w, p] : d.walls) result.walls[w] = get(p);
  for (const auto& [o, p] : d.objects) result.objects[o] = get(p);
  for (const int k : wanted) {
    Eigen::Matrix<double, 3, 3, Eigen::RowMajor> c;
    covariance.GetCovarianceBlock(d.poses.at(k), d.poses.at(k), c.data());
    result.poses[k] = c;
  }
  return result;
}

void GraphJob::Apply(SlamMap* map) const {
  for (const auto& [k, p] : data_->poses) {
    if (!data_->constant_poses.count(k)) map->keyframes[k].pose = Pose2(p[0], p[1], p[2]);
  }
  for (const auto& [w, p] : data_->walls) map->walls[w].line = {p[0], WrapAngle(p[1])};
  for (const auto& [w, t] : data_->thicknesses) {
    map->walls[w].thickness_m = *t;
    map->walls[w].thickness_face = data_->faces.at(w);
  }
  for (const auto& [o, p] : data_->objects) map->objects[o].position = Eigen::Vector2d(p[0], p[1]);
}

GraphSummary OptimiseGraph(SlamMap* map, const GraphSelection& selection, const GraphOptions& options) {
  GraphJob job(*map, selection, options);
  job.Solve();
  job.Apply(map);
  return job.summary();
}

}  // namespace roomslam
