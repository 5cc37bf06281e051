#include "core/slam/room_slam.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "core/common/error.h"
#include "core/slam/internal/room_slam_impl.h"
#include "core/slam/rooms.h"

namespace roomslam {

Pose2 RoomSlam::Impl::PoseOf(const FrameAnchor& f) const {
  const Keyframe& kf = map.keyframes[f.keyframe];
  return kf.pose * (kf.odometry.inverse() * f.odometry);
}

GraphSelection RoomSlam::Impl::RoomSelection(int room_id) const {
  if (options.backend.graph == GraphMode::kGlobal) return GlobalSelection();
  const Room& room = map.rooms[room_id];
  GraphSelection selection;
  selection.landmark_priors = true;
  selection.keyframes.assign(room.keyframes.begin() + static_cast<std::ptrdiff_t>(room.active_from),
                             room.keyframes.end());
  for (const int w : room.walls) {
    if (map.walls[w].real) selection.walls.push_back(w);
  }
  for (const int w : room.free_walls) {
    if (map.walls[w].real) selection.walls.push_back(w);
  }
  for (const int o : room.objects) {
    if (Confirmed(o)) selection.objects.push_back(o);
  }
  return selection;
}

// The baseline: every graph pose, real wall and object in one graph, the first pose fixed.
GraphSelection RoomSlam::Impl::GlobalSelection() const {
  GraphSelection selection;
  for (const Keyframe& kf : map.keyframes) selection.keyframes.push_back(kf.id);
  for (const Wall& wall : map.walls) {
    if (wall.real) selection.walls.push_back(wall.id);
  }
  for (const Object& object : map.objects) {
    if (object.room >= 0 && Confirmed(object.id)) selection.objects.push_back(object.id);
  }
  if (!selection.keyframes.empty()) selection.fixed_keyframes.insert(0);
  return selection;
}

// Not in the paper. The per-room graphs leave a room where the poses of its visits put it: a
// drift that no room could see (wheels slipping along a corridor, which fixes nothing along its
// axis) stays in every room mapped after it, even once a later visit of an earlier room has
// caught the robot up. At the end of the run, one optimisation over the whole map, from the
// per-room estimates, weighs every path between two rooms, and estimates one scale on the
// odometry's distances from how far the robot went between the walls of every room (a wheel
// radius off stretches the corridors between them, which show no scale; backend.final_*).
// Each room's virtual walls then follow the rigid motion that best carries its graph poses to
// where they went, so that its sides stay together.
void RoomSlam::Impl::OptimiseWholeMap() {
  std::vector<Pose2> before;
  before.reserve(map.keyframes.size());
  for (const Keyframe& kf : map.keyframes) before.push_back(kf.pose);
  GraphSelection selection = GlobalSelection();
  selection.odometry_scale_sigma = options.backend.final_scale_sigma;
  OptimiseGraph(&map, selection, options.graph());
  map.CarryVirtualWalls(before);
}

int RoomSlam::Impl::AddKeyframe(const SequenceFrame& frame, const Pose2& odometry, bool entry) {
  ROOMSLAM_CHECK(current_room >= 0 && current_room < static_cast<int>(map.rooms.size()));
  Keyframe kf;
  kf.id = static_cast<int>(map.keyframes.size());
  kf.frame = frame.index;
  kf.timestamp = frame.timestamp;
  kf.pose = pose;
  kf.odometry = odometry;
  kf.raw_odometry = frame.odometry;
  kf.room = current_room;
  kf.entry = entry;
  kf.entry_prior = pose;
  map.keyframes.push_back(kf);
  map.rooms[current_room].keyframes.push_back(kf.id);
  return kf.id;
}

bool RoomSlam::Impl::NeedsKeyframe(const Pose2& odometry) const {
  if (map.keyframes.empty()) return true;
  const Pose2 motion = map.keyframes.back().odometry.inverse() * odometry;
  return motion.translation().norm() >= options.keyframes.distance_m ||
         std::fabs(motion.theta()) >= options.keyframes.angle_deg * kDegree;
}

// After an optimisation moved keyframe `newest` from `before` to its new pose, keyframes made
// since (while a worker was solving) follow it rigidly.
void RoomSlam::Impl::CarryCorrection(int newest, const Pose2& before) {
  ROOMSLAM_CHECK(newest >= 0 && newest < static_cast<int>(map.keyframes.size()));
  const Pose2 correction = map.keyframes[newest].pose * before.inverse();
  for (std::size_t k = newest + 1; k < map.keyframes.size(); ++k) {
    map.keyframes[k].pose = correction * map.keyframes[k].pose;
    map.keyframes[k].entry_prior = correction * map.keyframes[k].entry_prior;
  }
}

void RoomSlam::Impl::ApplyFinished(bool wait) {
  if (!solver) return;
  if (auto job = solver->TakeFinished(wait)) {
    job->Apply(&map);
    CarryCorrection(job->newest_keyframe(), job->newest_keyframe_before());
  }
}

// Optimises the current room's graph; returns the back-end time spent in this thread.
double RoomSlam::Impl::OptimiseRoom(bool force_synchronous) {
  MergeCoincidentObjects();
  const GraphSelection selection = RoomSelection(current_room);
  if (selection.keyframes.empty()) return 0.0;
  const auto start = Clock::now();
  if (solver && !force_synchronous) {
    if (!solver->Idle()) return 0.0;  // one job at a time; the next keyframe tries again
    solver->Submit(std::make_unique<GraphJob>(map, selection, options.graph()));
    return Milliseconds(start);
  }
  OptimiseGraph(&map, selection, options.graph());
  info.optimised = true;
  return Milliseconds(start);
}
StepResult RoomSlam::Impl::Step(const FrameInput& input) {
  const auto start = Clock::now();
  info = {};
  ApplyFinished(/*wait=*/false);
  const SequenceFrame& frame = *input.frame;
  const bool first = frames.empty();
  const Pose2 odometry = CalibratedOdometry(frame.odometry);
  if (!first) {
    // Eq. (3), from the best estimate of the previous frame.
    pose = ApplyOdometry(PoseOf(frames.back()), last_odometry, odometry);
  }
  const std::vector<Detection> detections = detector->Detect(frame, *input.color);
  const FrontEndOutput measured = front_end.Process(*input.depth, *input.color, detections);
  info.walls_measured = static_cast<int>(measured.walls.size());
  info.objects_measured = static_cast<int>(measured.objects.size());
  StepResult result;
  result.frontend_ms = Milliseconds(start);
  double backend_ms = 0.0;

  bool entry = first;
  if (first) {
    CreateFirstRoom(measured);
    info.room_event = "created";
  } else {
    NoteSightLines(measured.far_points);
    if (options.rooms.close_open_ends) {
      CloseOpenEnd(&map, current_room, pose.translation(), options.rooms.open_span_m);
    }
    entry = ChangeRooms(frame, &backend_ms);
    if (options.rooms.push_by_sight) PushVirtualSides(measured.far_points);
  }
  int anchor = map.keyframes.empty() ? -1 : map.keyframes.back().id;
  if (entry || NeedsKeyframe(odometry)) anchor = AddGraphPose(frame, odometry, measured, entry, &backend_ms);
  frames.push_back({odometry, anchor});
  last_odometry = odometry;
  pose = PoseOf(frames.back());
  result.pose = pose;
  result.room = current_room;
  result.nodes = room_graph.nodes;
  result.edges = room_graph.edges;
  result.backend_ms = backend_ms;
  return result;
}

Pose2 RoomSlam::Impl::CalibratedOdometry(const Pose2& raw) {
  OdometryCalibration& c = odometry_calibration;
  if (!c.last_raw) {
    c.last_calibrated = raw;
  } else {
    const Pose2 step = c.last_raw->inverse() * raw;
    c.last_calibrated = c.last_calibrated * Pose2(c.translation_scale * step.translation(), step.theta());
  }
  c.last_raw = raw;
  return c.last_calibrated;
}

// Not in the paper. In a room whose walls and objects fix the robot's motion, the optimised
// steps between graph poses are the odometry's steps as they should have been: the least-squares
// scale from the one to the other is the correction still to make. Along a corridor, which fixes
// no motion along it, the optimised steps keep the odometry's and the scale is left as it was.
// The optimum weighs the odometry against the landmarks, so it moves only part of the way; each
// room the robot leaves moves the scale further. Steps the optimisation moved by more than
// kOutlier (a relocalisation's jump on re-entering a room) are left out; a visit moves the scale
// by at most kMaxStep, and it stays within kMaxScale of 1. Turns are not scaled: the walls fix
// the heading at every graph pose, and per-room estimates of a turn scale were noise (on the
// default profile, whose odometry has no wheelbase error, they moved the trajectory by 2 cm).
void RoomSlam::Impl::CalibrateOdometry() {
  constexpr double kOutlier = 0.1, kMaxStep = 0.03, kMaxScale = 0.1, kLeastTravel = 1.0;
  const std::vector<int>& visit = map.rooms[current_room].keyframes;
  double along = 0.0, squared = 0.0, travel = 0.0;
  for (std::size_t k = visit.size(); k-- > 1;) {
    const Keyframe& a = map.keyframes[visit[k - 1]];
    const Keyframe& b = map.keyframes[visit[k]];
    if (b.entry) break;  // the visit's steps only
    const Eigen::Vector2d odometry = (a.odometry.inverse() * b.odometry).translation();
    const Eigen::Vector2d optimised = (a.pose.inverse() * b.pose).translation();
    if ((optimised - odometry).norm() > kOutlier) continue;
    along += optimised.dot(odometry);
    squared += odometry.squaredNorm();
    travel += odometry.norm();
  }
  if (travel < kLeastTravel || squared <= 0.0) return;
  double& scale = odometry_calibration.translation_scale;
  scale = std::clamp(scale * std::clamp(along / squared, 1.0 - kMaxStep, 1.0 + kMaxStep), 1.0 - kMaxScale,
                     1.0 + kMaxScale);
}

void RoomSlam::Impl::NoteSightLines(const std::vector<Eigen::Vector2d>& far_points) {
  const Eigen::Vector2d camera = pose * sensor.camera_in_base.translation().head<2>();
  for (const int id : map.rooms[current_room].walls) {
    Wall& wall = map.walls[id];
    if (!wall.real) continue;
    for (const Eigen::Vector2d& p : far_points) wall.NoteSightLine(camera, pose * p);
  }
}

void RoomSlam::Impl::PushVirtualSides(const std::vector<Eigen::Vector2d>& far_points) {
  std::vector<Eigen::Vector2d> readings;
  readings.reserve(far_points.size());
  for (const Eigen::Vector2d& p : far_points) readings.push_back(pose * p);
  const Eigen::Vector2d camera = pose * sensor.camera_in_base.translation().head<2>();
  PushVirtualSidesBySight(&map, current_room, camera, readings);
}

bool RoomSlam::Impl::ChangeRooms(const SequenceFrame& frame, double* backend_ms) {
  const Pose2 before = PoseOf(frames.back());
  const RoomChange change = DetectRoom(&map, current_room, before, pose, options.rooms);
  if (change.kind == RoomChange::Kind::kPushedVirtualWall) info.room_event = "pushed";
  if (change.kind == RoomChange::Kind::kSetAsideWall) info.room_event = "set aside";
  if (change.kind != RoomChange::Kind::kEnteredKnownRoom && change.kind != RoomChange::Kind::kCreatedRoom) {
    return false;
  }
  // Leaving a room: a last optimisation of its graph, an open loop closed or dropped, and the
  // visit retired into its landmarks' priors.
  ApplyFinished(/*wait=*/true);
  *backend_ms += OptimiseRoom(/*force_synchronous=*/true);
  if (pending_loop && pending_loop->evidence > 0) CloseOrLeave(*pending_loop, backend_ms);
  pending_loop.reset();
  if (options.motion.calibrate_scale) CalibrateOdometry();
  if (options.backend.graph == GraphMode::kRoom) RetireCurrentVisit();
  const int from = current_room;
  current_room = change.room;
  ++map.rooms[current_room].visits;
  keyframes_since_optimisation = 0;
  if (change.kind == RoomChange::Kind::kCreatedRoom) {
    info.room_event = "created";
    return true;
  }
  info.room_event = "entered";
  const int next_keyframe = static_cast<int>(map.keyframes.size());
  const int start_kf = PreviousVisitEnd(current_room, next_keyframe);
  if (options.loop_closure.enabled && options.loop_closure.any_room && start_kf >= 0) {
    pending_loop = PendingLoop{current_room, from, start_kf, next_keyframe, frame.index, 0};
  }
  relocalising = kRelocalisationKeyframes;
  return true;
}

int RoomSlam::Impl::AddGraphPose(const SequenceFrame& frame, const Pose2& odometry, const FrontEndOutput& measured,
                                 bool entry, double* backend_ms) {
  if (!map.keyframes.empty()) heading_gate.Moved(map.keyframes.back().odometry.inverse() * odometry, options.motion);
  const int id = AddKeyframe(frame, odometry, entry);
  info.keyframe = id;
  Keyframe& kf = map.keyframes[id];
  AssociateWalls(&kf, measured.walls);
  AssociateObjects(&kf, measured.objects);
  kf.detected = measured.detected;
  ShareSidesReachedInto(&map, current_room, options.rooms.outside_margin_m);
  if (relocalising > 0) --relocalising;
  const bool was_corridor = map.rooms[current_room].corridor;
  UpdateCorridorFlag(current_room);
  if (!was_corridor && map.rooms[current_room].corridor && options.loop_closure.enabled) {
    *backend_ms += MergeKnownCorridor(frame);
  }
  if (pending_loop && pending_loop->evidence >= kLoopEvidence) {
    CloseOrLeave(*pending_loop, backend_ms);
    pending_loop.reset();
  }
  WindowLongVisit();
  if (++keyframes_since_optimisation >= options.backend.optimise_every_keyframes) {
    *backend_ms += OptimiseRoom(/*force_synchronous=*/false);
    keyframes_since_optimisation = 0;
  }
  room_graph = MeasureGraph(map, RoomSelection(current_room), options.graph());
  return id;
}

double RoomSlam::Impl::MergeKnownCorridor(const SequenceFrame& frame) {
  // Paper, Section III-H: a new corridor that is a known corridor again closes a loop.
  const auto known = KnownCorridor(current_room);
  if (!known) return 0.0;
  const int from = current_room;
  const int start_kf = PreviousVisitEnd(*known, map.rooms[from].keyframes.front());
  pending_loop.reset();
  if (start_kf < 0) {  // nothing of the known corridor before this room: a merge, no loop
    MergeInto(from, *known);
    current_room = *known;
    info.room_event = "merged";
    return 0.0;
  }
  // A merge is undone as a whole if its loop does not hold: the map as it was before.
  ApplyFinished(/*wait=*/true);
  SlamMap before = map;
  MergeInto(from, *known);
  current_room = *known;
  double backend_ms = 0.0;
  if (CloseLoop({*known, from, start_kf, map.rooms[from].keyframes.front(), frame.index, 0}, &backend_ms)) {
    info.room_event = "merged";
  } else {
    map = std::move(before);
    current_room = from;
  }
  return backend_ms;
}

void RoomSlam::Impl::WindowLongVisit() {
  const int window = options.backend.max_room_poses;
  if (options.backend.graph != GraphMode::kRoom ||
      static_cast<int>(RoomSelection(current_room).keyframes.size()) <= window + window / 4) {
    return;
  }
  ApplyFinished(/*wait=*/true);
  RetireCurrentVisit(static_cast<std::size_t>(window));
}

void RoomSlam::Impl::RetireCurrentVisit(std::size_t keep_newest) {
  const double sigma_rho = options.walls.sigma_rho_m, sigma_theta = options.walls.sigma_theta_deg * kDegree;
  const GraphSelection selection = RoomSelection(current_room);
  if (keep_newest > 0 || !options.backend.marginal_priors || selection.keyframes.empty()) {
    map.RetireVisit(current_room, sigma_rho, sigma_theta, keep_newest);
    return;
  }
  // The whole visit retires: its landmarks keep their marginals from the room's graph.
  GraphJob job(map, selection, options.graph());
  const LandmarkCovariances marginals = job.Covariances(selection.keyframes.front());
  if (marginals.walls.empty() && marginals.objects.empty()) {
    map.RetireVisit(current_room, sigma_rho, sigma_theta);
  } else {
    map.RetireVisit(current_room, sigma_rho, sigma_theta, 0, &marginals.walls, &marginals.objects);
  }
}

RoomSlam::RoomSlam(const SlamOptions& options, const SensorSetup& sensor,
                   std::unique_ptr<ObjectDetector> detector)
    : impl_(std::make_unique<Impl>(options, sensor, std::move(detector))) {}

RoomSlam::~RoomSlam() = default;

StepResult RoomSlam::Step(const FrameInput& input) { return impl_->Step(input); }

void RoomSlam::Finish() {
  Impl& s = *impl_;
  s.ApplyFinished(/*wait=*/true);
  double backend_ms = 0.0;
  if (s.pending_loop && s.pending_loop->evidence > 0) s.CloseOrLeave(*s.pending_loop, &backend_ms);
  s.pending_loop.reset();
  if (s.current_room >= 0) s.OptimiseRoom(/*force_synchronous=*/true);
  if (s.options.backend.final_global && s.options.backend.graph == GraphMode::kRoom) s.OptimiseWholeMap();
}

MapSnapshot RoomSlam::Snapshot() const {
  MapSnapshot snapshot = impl_->map.Snapshot(
      impl_->current_room, impl_->options.backend.graph == GraphMode::kGlobal ? "RoomSLAM front-end, one global graph"
                                                                     : "RoomSLAM (per-room graphs)",
      impl_->options.association.min_object_observations);
  snapshot.loop_closures = impl_->loop_closures;
  snapshot.rejected_loops = impl_->rejected_loops;
  return snapshot;
}

std::vector<Pose2> RoomSlam::Trajectory() const {
  std::vector<Pose2> trajectory;
  trajectory.reserve(impl_->frames.size());
  for (const auto& f : impl_->frames) trajectory.push_back(impl_->PoseOf(f));
  return trajectory;
}

const RoomSlamStepInfo& RoomSlam::last_step() const { return impl_->info; }
const SlamMap& RoomSlam::map() const { return impl_->map; }
int RoomSlam::current_room() const { return impl_->current_room; }

namespace {

// The current room's graph's marginals (and its newest pose's), or nothing outside a room graph.
std::optional<LandmarkCovariances> CurrentMarginals(const SlamMap& map, const GraphSelection& selection,
                                                    const GraphOptions& options) {
  if (selection.keyframes.empty()) return std::nullopt;
  GraphJob job(map, selection, options);
  LandmarkCovariances marginals = job.Covariances(selection.keyframes.front(), {selection.keyframes.back()});
  if (marginals.walls.empty() && marginals.objects.empty() && marginals.poses.empty()) return std::nullopt;
  return marginals;
}

template <typename Landmark>
LandmarkDetail Detail(const SlamMap& map, const Landmark& landmark) {
  LandmarkDetail detail;
  detail.found = true;
  detail.observations = landmark.observations;
  for (const int k : landmark.observers) detail.frames.push_back(map.keyframes[k].frame);
  if (landmark.prior_information.determinant() > 1e-12) {
    detail.covariance = landmark.prior_information.inverse();
    detail.covariance_source = "its room's last visit (prior)";
  }
  return detail;
}

// What InspectObject and InspectWall share: `landmarks` the map's objects or walls, `marginal`
// which of the marginals are theirs, `marginals` the current room graph's (computed only for a
// landmark that exists).
template <typename Landmark>
LandmarkDetail InspectLandmark(const SlamMap& map, const std::vector<Landmark>& landmarks, int id,
                               std::map<int, Eigen::Matrix2d> LandmarkCovariances::*marginal,
                               const std::function<std::optional<LandmarkCovariances>()>& marginals) {
  if (id < 0 || id >= static_cast<int>(landmarks.size())) return {};
  LandmarkDetail detail = Detail(map, landmarks[id]);
  const auto current = marginals();
  if (current && ((*current).*marginal).count(id)) {
    detail.covariance = ((*current).*marginal).at(id);
    detail.covariance_source = "the current room's graph";
  }
  return detail;
}

}  // namespace

std::optional<LandmarkCovariances> RoomSlam::Impl::CurrentRoomMarginals() {
  ApplyFinished(/*wait=*/true);
  if (current_room < 0 || options.backend.graph != GraphMode::kRoom) return std::nullopt;
  return CurrentMarginals(map, RoomSelection(current_room), options.graph());
}

LandmarkDetail RoomSlam::InspectObject(int id) {
  Impl& s = *impl_;
  s.ApplyFinished(/*wait=*/true);
  return InspectLandmark(s.map, s.map.objects, id, &LandmarkCovariances::objects,
                         [&s] { return s.CurrentRoomMarginals(); });
}

LandmarkDetail RoomSlam::InspectWall(int id) {
  Impl& s = *impl_;
  s.ApplyFinished(/*wait=*/true);
  return InspectLandmark(s.map, s.map.walls, id, &LandmarkCovariances::walls, [&s] { return s.CurrentRoomMarginals(); });
}

std::optional<Eigen::Matrix3d> RoomSlam::RobotCovariance() {
  Impl& s = *impl_;
  s.ApplyFinished(/*wait=*/true);
  if (s.current_room < 0 || s.options.backend.graph != GraphMode::kRoom) return std::nullopt;
  const GraphSelection selection = s.RoomSelection(s.current_room);
  const auto marginals = CurrentMarginals(s.map, selection, s.options.graph());
  if (!marginals || !marginals->poses.count(selection.keyframes.back())) return std::nullopt;
  return marginals->poses.at(selection.keyframes.back());
}

}  // namespace roomslam
