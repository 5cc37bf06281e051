#include "core/slam/room_slam.h"

#include <Eigen/Cholesky>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <map>
#include <mutex>
#include <set>
#include <numbers>
#include <thread>

#include "core/common/object_class.h"
#include "core/frontend/front_end.h"
#include "core/slam/data_association.h"
#include "core/slam/room_graph.h"
#include "core/slam/rooms.h"
#include "core/slam/slam_map.h"

namespace roomslam {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
using Clock = std::chrono::steady_clock;

double Milliseconds(Clock::time_point since) {
  return std::chrono::duration<double, std::milli>(Clock::now() - since).count();
}

// Keyframes after re-entering a known room during which walls are matched with the wider
// relocalisation gate, and the evidence needed before the loop is closed.
constexpr int kRelocalisationKeyframes = 8;
constexpr int kLoopEvidence = 3;

}  // namespace

// Optimises one job at a time in a worker thread (backend.background, the viewer's mode).
class BackgroundSolver {
 public:
  BackgroundSolver() : thread_([this] { Loop(); }) {}
  ~BackgroundSolver() {
    {
      std::lock_guard lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }
  bool Idle() {
    std::lock_guard lock(mutex_);
    return !queued_ && !running_ && !finished_;
  }
  void Submit(std::unique_ptr<GraphJob> job) {
    {
      std::lock_guard lock(mutex_);
      queued_ = std::move(job);
    }
    wake_.notify_all();
  }
  // The finished job, if any; with `wait`, blocks until the submitted one is done.
  std::unique_ptr<GraphJob> TakeFinished(bool wait) {
    std::unique_lock lock(mutex_);
    if (wait) done_.wait(lock, [this] { return !queued_ && !running_; });
    return std::move(finished_);
  }

 private:
  void Loop() {
    std::unique_lock lock(mutex_);
    while (true) {
      wake_.wait(lock, [this] { return stop_ || queued_; });
      if (stop_) return;
      std::unique_ptr<GraphJob> job = std::move(queued_);
      running_ = true;
      lock.unlock();
      job->Solve();
      lock.lock();
      running_ = false;
      finished_ = std::move(job);
      done_.notify_all();
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::unique_ptr<GraphJob> queued_, finished_;
  bool running_ = false, stop_ = false;
  std::thread thread_;
};

struct RoomSlam::Impl {
  Impl(const SlamOptions& o, const SensorSetup& s, std::unique_ptr<ObjectDetector> d)
      : options(o), sensor(s), detector(std::move(d)), front_end(o, s) {
    if (o.backend.background) solver = std::make_unique<BackgroundSolver>();
  }

  // One processed frame: its odometry and the keyframe its pose hangs from.
  struct FrameAnchor {
    Pose2 odometry;
    int keyframe = -1;
  };

  // A known room entered again: the loop is closed once the robot has re-observed enough of
  // the room's old landmarks.
  struct PendingLoop {
    int room = -1;
    int from_room = -1;
    int start_keyframe = -1;   // the room's last keyframe of its previous visit
    int entry_keyframe = -1;
    int frame = 0;
    int evidence = 0;
  };

  SlamOptions options;
  SensorSetup sensor;
  std::unique_ptr<ObjectDetector> detector;
  FrontEnd front_end;
  SlamMap map;
  std::unique_ptr<BackgroundSolver> solver;

  std::vector<FrameAnchor> frames;
  Pose2 pose, last_odometry;
  int current_room = -1;
  int keyframes_since_optimisation = 0;
  int relocalising = 0;
  std::optional<PendingLoop> pending_loop;
  std::vector<LoopClosureSnapshot> loop_closures;
  GraphSummary room_graph;
  RoomSlamStepInfo info;
  FrontEndOutput last_front_end;

  Pose2 PoseOf(const FrameAnchor& f) const {
    const Keyframe& kf = map.keyframes[f.keyframe];
    return kf.pose * (kf.odometry.inverse() * f.odometry);
  }

  GraphSelection RoomSelection(int room_id) const {
    if (options.backend.graph == "global") return GlobalSelection();
    const Room& room = map.rooms[room_id];
    GraphSelection selection;
    selection.landmark_priors = true;
    selection.keyframes.assign(room.keyframes.begin() + static_cast<std::ptrdiff_t>(room.active_from),
                               room.keyframes.end());
    for (const int w : room.walls) {
      if (map.walls[w].real) selection.walls.push_back(w);
    }
    selection.objects = room.objects;
    return selection;
  }

  // The baseline: every graph pose, real wall and object in one graph, the first pose fixed.
  GraphSelection GlobalSelection() const {
    GraphSelection selection;
    for (const Keyframe& kf : map.keyframes) selection.keyframes.push_back(kf.id);
    for (const Wall& wall : map.walls) {
      if (wall.real) selection.walls.push_back(wall.id);
    }
    for (const Object& object : map.objects) {
      if (object.room >= 0) selection.objects.push_back(object.id);
    }
    if (!selection.keyframes.empty()) selection.fixed_keyframes.insert(0);
    return selection;
  }

  int AddKeyframe(int frame, double timestamp, const Pose2& odometry, bool entry) {
    Keyframe kf;
    kf.id = static_cast<int>(map.keyframes.size());
    kf.frame = frame;
    kf.timestamp = timestamp;
    kf.pose = pose;
    kf.odometry = odometry;
    kf.room = current_room;
    kf.entry = entry;
    kf.entry_prior = pose;
    map.keyframes.push_back(kf);
    map.rooms[current_room].keyframes.push_back(kf.id);
    return kf.id;
  }

  bool NeedsKeyframe(const Pose2& odometry) const {
    if (map.keyframes.empty()) return true;
    const Pose2 motion = map.keyframes.back().odometry.inverse() * odometry;
    return motion.translation().norm() >= options.keyframes.distance_m ||
           std::fabs(motion.theta()) >= options.keyframes.angle_deg * kDegree;
  }

  // The first room: made from the nearest measured wall, or of four virtual walls.
  void CreateFirstRoom(const FrontEndOutput& measured) {
    const WallMeasurement* nearest = nullptr;
    for (const WallMeasurement& w : measured.walls) {
      if (!nearest || w.line.rho < nearest->line.rho) nearest = &w;
    }
    if (nearest) {
      const int wall = map.AddWall(WallInWorldFrame(nearest->line, pose), true);
      current_room = CreateRoom(&map, pose, wall, options.rooms);
    } else {
      current_room = CreateVirtualRoom(&map, pose, options.rooms);
    }
    map.rooms[current_room].visits = 1;
  }

  // A virtual wall about to turn real may already exist as a real wall of a neighbouring room
  // (the two rooms share it); reusing it keeps rooms from overlapping. Not in the paper.
  std::optional<int> SharedWall(const WallMeasurement& m, int room_id) const {
    const WallGates gates{options.association.wall_rho_m, options.association.wall_theta_deg * kDegree};
    const Room& room = map.rooms[room_id];
    std::optional<int> best;
    double best_cost = 1e18;
    for (const Room& other : map.rooms) {
      if (other.id == room_id || other.merged_into >= 0) continue;
      for (const int w : other.walls) {
        const Wall& wall = map.walls[w];
        if (!wall.real) continue;
        bool already = false;
        for (const int own : room.walls) already = already || own == w;
        if (already) continue;
        const WallLine predicted = WallInRobotFrame(wall.line, pose).Canonical();
        const double d_rho = std::fabs(predicted.rho - m.line.rho);
        const double d_theta = AngleDistance(predicted.theta, m.line.theta);
        if (d_rho >= gates.rho_m || d_theta >= gates.theta_rad) continue;
        const double cost = d_rho / gates.rho_m + d_theta / gates.theta_rad;
        if (cost < best_cost) best_cost = cost, best = w;
      }
    }
    return best;
  }

  // Counts a measured line towards turning a virtual wall real: the same line (within the wall
  // gates) in confirm_keyframes graph poses. Returns true when the wall has turned real.
  bool ConfirmVirtualWall(Wall* wall, const WallLine& measured) const {
    const WallLine m = measured.Canonical();
    const WallLine c = wall->candidate.Canonical();
    const bool same = wall->candidate_count > 0 &&
                      std::fabs(m.rho - c.rho) < options.association.wall_rho_m &&
                      AngleDistance(m.theta, c.theta) < options.association.wall_theta_deg * kDegree;
    if (same) {
      const double n = wall->candidate_count;
      wall->candidate = {(n * c.rho + m.rho) / (n + 1), c.theta + WrapAngle(m.theta - c.theta) / (n + 1)};
      ++wall->candidate_count;
    } else {
      wall->candidate = m;
      wall->candidate_count = 1;
    }
    if (wall->candidate_count < options.rooms.confirm_keyframes) return false;
    wall->line = wall->candidate;  // the virtual wall turns real
    wall->real = true;
    return true;
  }

  void AssociateWalls(Keyframe* kf, const std::vector<WallMeasurement>& walls) {
    Room& room = map.rooms[current_room];
    const WallGates gates{relocalising > 0 ? options.loop_closure.relocalise_rho_m
                                           : options.association.wall_rho_m,
                          options.association.wall_theta_deg * kDegree};
    std::array<const WallMeasurement*, 4> chosen{};
    for (const WallMeasurement& m : walls) {
      if (m.beyond_wall) continue;
      // A wall seen beyond a real wall of this room belongs to another room.
      const Eigen::Vector2d middle = pose * (0.5 * (m.from + m.to));
      if (!map.InsideRealWalls(room, middle, options.rooms.outside_margin_m)) continue;
      const auto k = AssociateWall(map, room, pose, m, gates);
      if (!k) continue;
      if (!chosen[*k] || m.points > chosen[*k]->points) chosen[*k] = &m;
    }
    for (int k = 0; k < 4; ++k) {
      const WallMeasurement* m = chosen[k];
      if (!m) continue;
      ++info.walls_associated;
      int id = room.walls[k];
      if (!map.walls[id].real) {
        const auto shared = options.rooms.share_walls ? SharedWall(*m, current_room) : std::nullopt;
        if (shared) {
          room.walls[k] = id = *shared;
        } else if (!ConfirmVirtualWall(&map.walls[id], WallInWorldFrame(m->line, pose))) {
          continue;  // not yet seen often enough to turn real
        }
      } else if (pending_loop && !map.walls[id].observers.empty() &&
                 map.walls[id].observers.front() < pending_loop->entry_keyframe) {
        ++pending_loop->evidence;
      }
      Wall& wall = map.walls[id];
      const int sign = WallInRobotFrame(wall.line, pose).rho >= 0.0 ? 1 : -1;
      kf->walls.push_back({id, m->line, sign});
      wall.observers.push_back(kf->id);
      ++wall.observations;
    }
  }

  void AssociateObjects(Keyframe* kf, const std::vector<ObjectMeasurement>& objects) {
    Room& room = map.rooms[current_room];
    const Eigen::Matrix2d rotation = pose.rotation();
    for (const ObjectMeasurement& m : objects) {
      if (m.beyond_wall) continue;
      const Eigen::Vector2d world = pose * m.position;
      if (!map.InsideRealWalls(room, world, options.rooms.outside_margin_m)) continue;
      const Eigen::Matrix2d covariance = rotation * m.point_covariance * rotation.transpose();
      const Eigen::Matrix2d information = covariance.inverse();
      auto id = AssociateObject(map, room, pose, m, options.association.object_chi2);
      if (id) {
        ++info.objects_associated;
        if (pending_loop && map.objects[*id].observers.front() < pending_loop->entry_keyframe) {
          ++pending_loop->evidence;
        }
      } else {
        Object object;
        object.id = static_cast<int>(map.objects.size());
        object.class_name = m.class_name;
        object.class_key = ObjectClassKey(m.class_name);
        object.position = world;
        object.room = room.id;
        map.objects.push_back(object);
        room.objects.push_back(object.id);
        id = object.id;
      }
      Object& object = map.objects[*id];
      // Information-weighted running mean until the next optimisation refines it.
      const Eigen::Matrix2d total = object.information + information;
      object.position = total.ldlt().solve(object.information * object.position + information * world);
      object.information = total;
      object.covariance = total.inverse();
      object.observers.push_back(kf->id);
      ++object.observations;
      kf->objects.push_back({*id, m.position, m.point_covariance});
    }
  }

  // After an optimisation moved keyframe `newest` from `before` to its new pose, keyframes made
  // since (while a worker was solving) follow it rigidly.
  void CarryCorrection(int newest, const Pose2& before) {
    const Pose2 correction = map.keyframes[newest].pose * before.inverse();
    for (std::size_t k = newest + 1; k < map.keyframes.size(); ++k) {
      map.keyframes[k].pose = correction * map.keyframes[k].pose;
      map.keyframes[k].entry_prior = correction * map.keyframes[k].entry_prior;
    }
  }

  void ApplyFinished(bool wait) {
    if (!solver) return;
    if (auto job = solver->TakeFinished(wait)) {
      job->Apply(&map);
      CarryCorrection(job->newest_keyframe(), job->newest_keyframe_before());
    }
  }

  // Optimises the current room's graph; returns the back-end time spent in this thread.
  double OptimiseRoom(bool force_synchronous) {
    const GraphSelection selection = RoomSelection(current_room);
    if (selection.keyframes.empty()) return 0.0;
    const auto start = Clock::now();
    if (solver && !force_synchronous) {
      if (!solver->Idle()) return 0.0;  // one job at a time; the next keyframe tries again
      solver->Submit(std::make_unique<GraphJob>(map, selection, options));
      return Milliseconds(start);
    }
    OptimiseGraph(&map, selection, options);
    info.optimised = true;
    return Milliseconds(start);
  }

  // Loop closure (paper, Section III-H): one optimisation across every keyframe from the
  // revisited room's previous visit to now, the oldest held fixed; priors of the visits in
  // between are re-anchored to the corrected poses.
  double CloseLoop(const PendingLoop& loop) {
    ApplyFinished(/*wait=*/true);
    const auto start = Clock::now();
    GraphSelection selection;
    std::set<int> walls, objects;
    for (int k = loop.start_keyframe; k < static_cast<int>(map.keyframes.size()); ++k) {
      selection.keyframes.push_back(k);
      for (const auto& o : map.keyframes[k].walls) walls.insert(o.wall);
      for (const auto& o : map.keyframes[k].objects) objects.insert(o.object);
    }
    selection.walls.assign(walls.begin(), walls.end());
    selection.objects.assign(objects.begin(), objects.end());
    selection.fixed_keyframes.insert(loop.start_keyframe);
    OptimiseGraph(&map, selection, options);
    for (const int k : selection.keyframes) {
      if (map.keyframes[k].entry) map.keyframes[k].entry_prior = map.keyframes[k].pose;
    }
    map.RecentrePriors();
    loop_closures.push_back({loop.frame, loop.from_room, loop.room});
    info.loop_closed = info.optimised = true;
    return Milliseconds(start);
  }

  // The room's last keyframe before its current visit began, or -1.
  int PreviousVisitEnd(int room_id, int before_keyframe) const {
    const auto& kfs = map.rooms[room_id].keyframes;
    for (auto it = kfs.rbegin(); it != kfs.rend(); ++it) {
      if (*it < before_keyframe) return *it;
    }
    return -1;
  }

  // A room that has just become a corridor may be a known corridor entered again with a drifted
  // pose (paper, Section III-H): same direction, centre lines close, overlapping along the axis.
  std::optional<int> KnownCorridor(int room_id) const {
    const Room& room = map.rooms[room_id];
    const auto pair = CorridorWalls(map, room, options.loop_closure);
    if (!pair) return std::nullopt;
    const WallLine a = map.walls[room.walls[pair->first]].line.Canonical();
    const Eigen::Vector2d axis(-std::sin(a.theta), std::cos(a.theta));
    const WallLine b = map.walls[room.walls[pair->second]].line.Canonical();
    // The centre line, as a line parallel to a, halfway to b.
    const double offset = a.SignedDistance(b.rho * b.normal());
    const WallLine centre{a.rho + 0.5 * offset, a.theta};
    for (const Room& other : map.rooms) {
      if (other.id == room_id || other.merged_into >= 0 || !other.corridor) continue;
      const auto other_pair = CorridorWalls(map, other, options.loop_closure);
      if (!other_pair) continue;
      const WallLine c = map.walls[other.walls[other_pair->first]].line.Canonical();
      const WallLine d = map.walls[other.walls[other_pair->second]].line.Canonical();
      const double angle = std::min(AngleDistance(c.theta, a.theta), AngleDistance(c.theta, a.theta + std::numbers::pi));
      if (angle > options.loop_closure.corridor_angle_deg * kDegree) continue;
      const Eigen::Vector2d other_middle = 0.5 * (c.rho * c.normal() + d.rho * d.normal());
      if (std::fabs(centre.SignedDistance(other_middle)) > options.loop_closure.corridor_distance_m) continue;
      // Overlap along the axis: the robot lies within the other corridor's extent.
      const auto corners = map.Corners(other);
      double low = 1e18, high = -1e18;
      for (const auto& p : corners) low = std::min(low, p.dot(axis)), high = std::max(high, p.dot(axis));
      const double here = pose.translation().dot(axis);
      if (here < low - 1.0 || here > high + 1.0) continue;
      return other.id;
    }
    return std::nullopt;
  }

  // Folds room `from` into the known corridor `into`: its keyframes, observations and objects
  // move over, its two corridor walls become the known corridor's walls on the same sides.
  void MergeInto(int from, int into) {
    Room& source = map.rooms[from];
    Room& target = map.rooms[into];
    const auto source_pair = CorridorWalls(map, source, options.loop_closure);
    const auto target_pair = CorridorWalls(map, target, options.loop_closure);
    std::map<int, int> wall_map;
    for (const int s : {source.walls[source_pair->first], source.walls[source_pair->second]}) {
      const WallLine ls = WallInRobotFrame(map.walls[s].line, pose).Canonical();
      for (const int t : {target.walls[target_pair->first], target.walls[target_pair->second]}) {
        const WallLine lt = WallInRobotFrame(map.walls[t].line, pose).Canonical();
        if (AngleDistance(ls.theta, lt.theta) < options.loop_closure.corridor_angle_deg * kDegree) wall_map[s] = t;
      }
    }
    for (const int k : source.keyframes) {
      Keyframe& kf = map.keyframes[k];
      kf.room = into;
      for (WallObservation& o : kf.walls) {
        const auto it = wall_map.find(o.wall);
        if (it == wall_map.end()) continue;
        o.wall = it->second;
        o.sign = WallInRobotFrame(map.walls[o.wall].line, kf.pose).rho >= 0.0 ? 1 : -1;
        map.walls[o.wall].observers.push_back(k);
        ++map.walls[o.wall].observations;
      }
      target.keyframes.push_back(k);
    }
    std::sort(target.keyframes.begin(), target.keyframes.end());
    for (const int o : source.objects) {
      map.objects[o].room = into;
      target.objects.push_back(o);
    }
    ++target.visits;
    source.merged_into = into;
  }

  void UpdateCorridorFlag(int room_id) {
    map.rooms[room_id].corridor = CorridorWalls(map, map.rooms[room_id], options.loop_closure).has_value();
  }
};

RoomSlam::RoomSlam(const SlamOptions& options, const SensorSetup& sensor,
                   std::unique_ptr<ObjectDetector> detector)
    : impl_(std::make_unique<Impl>(options, sensor, std::move(detector))) {}

RoomSlam::~RoomSlam() = default;

StepResult RoomSlam::Step(const FrameInput& input) {
  Impl& s = *impl_;
  const auto start = Clock::now();
  s.info = {};
  s.ApplyFinished(/*wait=*/false);
  const SequenceFrame& frame = *input.frame;
  const Pose2& odometry = frame.odometry;
  const bool first = s.frames.empty();
  if (!first) {
    // Eq. (3), from the best estimate of the previous frame.
    s.pose = s.PoseOf(s.frames.back());
    s.pose = ApplyOdometry(s.pose, s.last_odometry, odometry);
  }
  const std::vector<Detection> detections = s.detector->Detect(frame, *input.color);
  s.last_front_end = s.front_end.Process(*input.depth, *input.color, detections, 4);
  const FrontEndOutput& measured = s.last_front_end;
  s.info.walls_measured = static_cast<int>(measured.walls.size());
  s.info.objects_measured = static_cast<int>(measured.objects.size());
  StepResult result;
  result.frontend_ms = Milliseconds(start);
  double backend_ms = 0.0;

  bool entry = first;
  if (first) {
    s.CreateFirstRoom(measured);
    s.info.room_event = "created";
  } else {
    const Pose2 before = s.PoseOf(s.frames.back());
    const RoomChange change = DetectRoom(&s.map, s.current_room, before, s.pose, s.options.rooms);
    if (change.kind == RoomChange::Kind::kPushedVirtualWall) s.info.room_event = "pushed";
    if (change.kind == RoomChange::Kind::kEnteredKnownRoom || change.kind == RoomChange::Kind::kCreatedRoom) {
      // Leaving a room: a last optimisation of its graph, an open loop closed or dropped, and
      // the visit retired into its landmarks' priors.
      s.ApplyFinished(/*wait=*/true);
      backend_ms += s.OptimiseRoom(/*force_synchronous=*/true);
      if (s.pending_loop && s.pending_loop->evidence > 0) backend_ms += s.CloseLoop(*s.pending_loop);
      s.pending_loop.reset();
      if (s.options.backend.graph == "room") {
        s.map.RetireVisit(s.current_room, s.options.walls.sigma_rho_m, s.options.walls.sigma_theta_deg * kDegree);
      }
      const int from = s.current_room;
      s.current_room = change.room;
      ++s.map.rooms[s.current_room].visits;
      entry = true;
      s.keyframes_since_optimisation = 0;
      if (change.kind == RoomChange::Kind::kEnteredKnownRoom) {
        s.info.room_event = "entered";
        const int start_kf = s.PreviousVisitEnd(s.current_room, static_cast<int>(s.map.keyframes.size()));
        if (s.options.loop_closure.enabled && s.options.loop_closure.any_room && start_kf >= 0) {
          s.pending_loop = Impl::PendingLoop{s.current_room, from, start_kf,
                                             static_cast<int>(s.map.keyframes.size()), frame.index, 0};
        }
        s.relocalising = kRelocalisationKeyframes;
      } else {
        s.info.room_event = "created";
      }
    }
  }

  int anchor = s.map.keyframes.empty() ? -1 : s.map.keyframes.back().id;
  if (entry || s.NeedsKeyframe(odometry)) {
    anchor = s.AddKeyframe(frame.index, frame.timestamp, odometry, entry);
    s.info.keyframe = anchor;
    Keyframe& kf = s.map.keyframes[anchor];
    s.AssociateWalls(&kf, measured.walls);
    s.AssociateObjects(&kf, s.last_front_end.objects);
    if (s.relocalising > 0) --s.relocalising;
    const bool was_corridor = s.map.rooms[s.current_room].corridor;
    s.UpdateCorridorFlag(s.current_room);
    if (!was_corridor && s.map.rooms[s.current_room].corridor && s.options.loop_closure.enabled) {
      // Paper, Section III-H: a new corridor that is a known corridor again closes a loop.
      if (const auto known = s.KnownCorridor(s.current_room)) {
        const int from = s.current_room;
        const int start_kf = s.PreviousVisitEnd(*known, s.map.rooms[from].keyframes.front());
        s.MergeInto(from, *known);
        s.current_room = *known;
        s.info.room_event = "merged";
        if (start_kf >= 0) {
          backend_ms += s.CloseLoop({*known, from, start_kf, s.map.rooms[from].keyframes.front(), frame.index, 0});
        }
        s.pending_loop.reset();
      }
    }
    if (s.pending_loop && s.pending_loop->evidence >= kLoopEvidence) {
      backend_ms += s.CloseLoop(*s.pending_loop);
      s.pending_loop.reset();
    }
    // A long visit (a long corridor) keeps a window of its newest poses in the room's graph.
    const int window = s.options.backend.max_room_poses;
    if (s.options.backend.graph == "room" && static_cast<int>(s.RoomSelection(s.current_room).keyframes.size()) > window + window / 4) {
      s.ApplyFinished(/*wait=*/true);
      s.map.RetireVisit(s.current_room, s.options.walls.sigma_rho_m, s.options.walls.sigma_theta_deg * kDegree,
                        static_cast<std::size_t>(window));
    }
    if (++s.keyframes_since_optimisation >= s.options.backend.optimise_every_keyframes) {
      backend_ms += s.OptimiseRoom(/*force_synchronous=*/false);
      s.keyframes_since_optimisation = 0;
    }
    s.room_graph = MeasureGraph(s.map, s.RoomSelection(s.current_room));
  }
  s.frames.push_back({odometry, anchor});
  s.last_odometry = odometry;
  s.pose = s.PoseOf(s.frames.back());
  result.pose = s.pose;
  result.room = s.current_room;
  result.nodes = s.room_graph.nodes;
  result.edges = s.room_graph.edges;
  result.backend_ms = backend_ms;
  return result;
}

void RoomSlam::Finish() {
  Impl& s = *impl_;
  s.ApplyFinished(/*wait=*/true);
  if (s.pending_loop && s.pending_loop->evidence > 0) s.CloseLoop(*s.pending_loop);
  s.pending_loop.reset();
  if (s.current_room >= 0) s.OptimiseRoom(/*force_synchronous=*/true);
}

MapSnapshot RoomSlam::Snapshot() const {
  MapSnapshot snapshot = impl_->map.Snapshot(
      impl_->current_room, impl_->options.backend.graph == "global" ? "RoomSLAM front-end, one global graph"
                                                                     : "RoomSLAM (per-room graphs)",
      impl_->options.association.min_object_observations);
  snapshot.loop_closures = impl_->loop_closures;
  return snapshot;
}

std::vector<Pose2> RoomSlam::Trajectory() const {
  std::vector<Pose2> trajectory;
  trajectory.reserve(impl_->frames.size());
  for (const auto& f : impl_->frames) trajectory.push_back(impl_->PoseOf(f));
  return trajectory;
}

const RoomSlamStepInfo& RoomSlam::last_step() const { return impl_->info; }
const FrontEndOutput& RoomSlam::last_front_end() const { return impl_->last_front_end; }
const SlamMap& RoomSlam::map() const { return impl_->map; }
int RoomSlam::current_room() const { return impl_->current_room; }

}  // namespace roomslam
