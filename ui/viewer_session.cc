#include "ui/viewer_session.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/common/error.h"
#include "core/frontend/depth_cloud.h"
#include "core/frontend/floor_calibration.h"
#include "core/frontend/object_detector.h"
#include "core/eval/map_evaluation.h"
#include "core/io/map_json.h"
#include "core/slam/slam_map.h"
#include "render/scene_recorder.h"

namespace roomslam {
namespace {

constexpr int kCloudStep = 4;         // every 4th pixel of the current frame is drawn
constexpr int kAccumulateEvery = 5;   // every 5th frame's points join the accumulated cloud

SlamOptions ViewerSlamOptions(const ViewerOptions& options) {
  SlamOptions slam = SlamOptions::Load(options.config);
  slam.backend.background = true;  // the window stays responsive while a room is optimised
  return slam;
}

}  // namespace

ViewerSession::ViewerSession(const ViewerOptions& options)
    : sequence_(Sequence::Open(options.sequence, options.sequence_options)),
      dead_reckoning_(DeadReckoning(sequence_)) {
  if (options.calibrate_floor) {
    std::fprintf(stderr, "camera %s\n", ApplyFloorCalibration(&sequence_).Describe().c_str());
  }
  if (!options.replay.empty()) {
    LoadReplay(options.replay);
  } else {
    const SlamOptions slam = ViewerSlamOptions(options);
    slam_ = std::make_unique<RoomSlam>(slam, sequence_.sensor(), MakeObjectDetector(slam.detector, sequence_));
  }
  reader_ = std::make_unique<FrameReader>(sequence_, RunOptions{}.read_ahead, RunOptions{}.read_threads);
  StepForward();  // the first frame
}

void ViewerSession::LoadReplay(const std::filesystem::path& run) {
  const auto map = std::make_shared<const MapSnapshot>(ReadMapJson(run / "map.json"));
  replay_trajectory_ = ReadRunTrajectory(sequence_, run / "trajectory.txt", map->source_trajectory_frame == "camera");
  if (std::filesystem::exists(run / "history.jsonl")) {
    replay_ = ReadRunHistory(run / "history.jsonl");
  } else {
    // Without a history, the final map at every frame, the poses of trajectory.txt.
    for (std::size_t i = 0; i < replay_trajectory_.size(); ++i) {
      const SequenceFrame& frame = sequence_.frames()[i];
      replay_.push_back({{frame.index, frame.timestamp, replay_trajectory_[i], -1, 0, 0, 0.0, 0.0}, map});
    }
  }
  const std::string history = (run / "history.jsonl").string();
  if (replay_.size() > replay_trajectory_.size()) {
    throw InputError(history, 0, "has more frames than " + (run / "trajectory.txt").string() + " has poses");
  }
  for (std::size_t i = 0; i < replay_.size(); ++i) {
    if (replay_[i].record.frame != static_cast<int>(i) ||
        std::fabs(replay_[i].record.timestamp - sequence_.frames()[i].timestamp) > 1e-5) {
      throw InputError(history, static_cast<int>(i) + 1, "is not the sequence's frame " + std::to_string(i) +
                                                             ": was the run made from another sequence?");
    }
  }
  if (replay_.empty()) throw InputError(run.string(), 0, "the run holds no frames");
}

bool ViewerSession::StepForward() {
  if (cursor_ + 1 < processed()) {
    ++cursor_;
    return true;
  }
  if (processed() >= frames()) return false;
  const DecodedFrame* decoded = reader_->Next();
  ROOMSLAM_CHECK(decoded && decoded->frame->index == processed());
  const SequenceFrame& frame = *decoded->frame;
  const DepthImage& depth = decoded->depth;
  const ColorImage& color = decoded->color;
  HistoryEntry entry;
  if (slam_) {
    const StepResult step = slam_->Step({&frame, &depth, &color});
    entry.map = slam_->Snapshot();
    entry.record = MakeFrameRecord(frame, step);
  } else {
    // Replaying: the run's record of the frame, placed where its final trajectory puts it.
    const HistoryFrame& recorded = replay_[frame.index];
    entry.map = *recorded.map;
    entry.record = recorded.record;
    entry.record.pose = replay_trajectory_[frame.index];
  }
  newest_cloud_ = DepthToCloud(depth, color, sequence_.sensor(), kCloudStep);
  if (frame.index % kAccumulateEvery == 0) accumulator_.Add(Transformed(newest_cloud_, entry.record.pose));
  entry.accumulated_adds = accumulator_.adds();
  history_.push_back(std::move(entry));
  cursor_ = processed() - 1;
  return true;
}

bool ViewerSession::StepBack() {
  if (cursor_ <= 0) return false;
  --cursor_;
  return true;
}

void ViewerSession::Seek(int frame) { cursor_ = std::clamp(frame, 0, processed() - 1); }

namespace {

std::string Format(const char* format, double a, double b = 0.0, double c = 0.0) {
  char text[160];
  std::snprintf(text, sizeof(text), format, a, b, c);
  return text;
}

}  // namespace

void ViewerSession::Inspect(const MapPick& pick) {
  inspection_ = {};
  if (pick.kind == MapPick::Kind::kNone) return;
  const MapSnapshot& map = history_[cursor_].map;
  const std::vector<Pose2> trajectory = slam_ ? slam_->Trajectory() : replay_trajectory_;
  auto place = [&](const std::vector<int>& frames) {
    for (const int f : frames) {
      if (f >= 0 && f < static_cast<int>(trajectory.size())) inspection_.poses.push_back(trajectory[f].translation());
    }
  };
  std::string& text = inspection_.text;
  std::optional<LandmarkDetail> detail;
  if (pick.kind == MapPick::Kind::kObject) {
    const auto object = std::find_if(map.objects.begin(), map.objects.end(), [&](const auto& o) { return o.id == pick.id; });
    if (object == map.objects.end()) return;
    text = "object " + std::to_string(object->id) + ": " + object->class_name + ", room " + std::to_string(object->room) +
           "\n" + Format("at (%.2f, %.2f) m", object->position.x(), object->position.y());
    if (slam_) {
      detail = slam_->InspectObject(pick.id);
      if (detail->covariance) {
        const Eigen::Vector2d axes = CovarianceEllipseAxes(*detail->covariance);
        text += "\n" + Format("95 %% ellipse %.3f x %.3f m", axes.x(), axes.y()) + ", from " + detail->covariance_source;
        inspection_.ellipses.push_back({object->position, *detail->covariance});
      }
    } else {
      text += "\n" + std::to_string(object->observations) + " observations (a replay keeps no covariances)";
    }
  } else if (pick.kind == MapPick::Kind::kWall || pick.kind == MapPick::Kind::kFreeWall) {
    bool real = pick.kind == MapPick::Kind::kFreeWall;
    double rho = 0.0, theta = 0.0;
    for (const RoomSnapshot& room : map.rooms) {
      for (const WallSnapshot& wall : room.walls) {
        if (wall.id == pick.id && room.id == pick.room) real = wall.real, rho = wall.rho, theta = wall.theta;
      }
    }
    for (const FreeWallSnapshot& wall : map.free_walls) {
      if (wall.id == pick.id) rho = wall.rho, theta = wall.theta;
    }
    text = "wall " + std::to_string(pick.id) + ": " + (real ? "real" : "virtual (made up to close the room)") + ", " +
           (pick.kind == MapPick::Kind::kFreeWall ? "a free wall of room " : "a side of room ") +
           std::to_string(pick.room) + "\n" + Format("rho %.3f m, theta %.2f deg", rho, theta * 180.0 / M_PI);
    inspection_.segments.push_back(pick.segment);
    if (slam_) {
      detail = slam_->InspectWall(pick.id);
      if (detail->covariance) {
        const Eigen::Matrix2d& c = *detail->covariance;
        text += "\n" + Format("sd rho %.4f m, theta %.3f deg", std::sqrt(c(0, 0)), std::sqrt(c(1, 1)) * 180.0 / M_PI) +
                ", from " + detail->covariance_source;
      }
    }
  } else if (pick.kind == MapPick::Kind::kRoom) {
    double area = 0.0;
    int parts = 0, real = 0, sides = 0;
    bool corridor = false;
    for (const RoomSnapshot& room : map.rooms) {
      if (room.id != pick.id) continue;
      area += PolygonArea({room.polygon.begin(), room.polygon.end()});
      ++parts;
      corridor = room.corridor;
      for (const WallSnapshot& wall : room.walls) real += wall.real, ++sides;
    }
    int objects = 0;
    for (const ObjectSnapshot& o : map.objects) objects += o.room == pick.id;
    text = "room " + std::to_string(pick.id) + (corridor ? " (corridor)" : "") + Format(": %.1f m^2", area) +
           (parts > 1 ? " in " + std::to_string(parts) + " parts" : "") + "\n" + std::to_string(real) + " of " +
           std::to_string(sides) + " sides real, " + std::to_string(objects) + " objects";
    if (slam_ && pick.id < static_cast<int>(slam_->map().rooms.size())) {
      std::vector<int> frames;
      for (const int k : slam_->map().rooms[pick.id].keyframes) frames.push_back(slam_->map().keyframes[k].frame);
      text += ", " + std::to_string(slam_->map().rooms[pick.id].visits) + " visits";
      place(frames);
      text += "\n" + std::to_string(frames.size()) + " graph poses, marked";
    }
  } else {
    const Pose2& robot = trajectory[std::min<std::size_t>(cursor_, trajectory.size() - 1)];
    text = "robot at frame " + std::to_string(cursor_) + "\n" +
           Format("(%.2f, %.2f) m, heading %.1f deg", robot.x(), robot.y(), robot.theta() * 180.0 / M_PI);
  }
  if (detail && detail->found) {
    text += "\n" + std::to_string(detail->observations) + " observations from the graph poses marked";
    place(detail->frames);
  }
  // The robot's uncertainty beside whatever is inspected, while the shown frame is the newest.
  if (slam_ && at_head()) {
    if (const auto pose = slam_->RobotCovariance()) {
      const Eigen::Matrix2d xy = pose->topLeftCorner<2, 2>();
      const Eigen::Vector2d axes = CovarianceEllipseAxes(xy);
      inspection_.ellipses.push_back({trajectory.back().translation(), xy});
      text += "\nrobot: " + Format("95 %% ellipse %.3f x %.3f m, sd heading %.2f deg", axes.x(), axes.y(),
                                   std::sqrt((*pose)(2, 2)) * 180.0 / M_PI) +
              "\n  (from the room's graph, its first graph pose of the visit held)";
    }
  }
  text += "\n(the map now; click empty floor to clear)";
}

std::vector<FrameRecord> ViewerSession::Records() const {
  std::vector<FrameRecord> records;
  records.reserve(history_.size());
  for (const HistoryEntry& entry : history_) records.push_back(entry.record);
  return records;
}

double ViewerSession::seconds_per_frame() const {
  const auto& f = sequence_.frames();
  return f.size() > 1 ? (f.back().timestamp - f.front().timestamp) / (f.size() - 1) : 1.0 / 30.0;
}

SceneFrame ViewerSession::Scene() const {
  const HistoryEntry& entry = history_[cursor_];
  const std::vector<Pose2> trajectory = slam_ ? slam_->Trajectory() : replay_trajectory_;
  // The newest frame's points are at hand; an earlier frame's are rebuilt from its images.
  const SequenceFrame& frame = sequence_.frames()[cursor_];
  const CloudPoints earlier = at_head() ? CloudPoints{}
                                        : DepthToCloud(sequence_.ReadDepth(frame), sequence_.ReadColor(frame),
                                                       sequence_.sensor(), kCloudStep);
  SceneFrame scene = AssembleScene({&sequence_, entry.map, &entry.record, &trajectory, &dead_reckoning_,
                                    at_head() ? &newest_cloud_ : &earlier, &accumulator_,
                                    accumulator_.SizeAfter(entry.accumulated_adds)});
  scene.inspection = inspection_;
  return scene;
}

}  // namespace roomslam
