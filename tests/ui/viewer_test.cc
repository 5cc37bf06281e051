// The viewer driven by key events: first its controller and session without a window, then, where
// Xvfb is installed, the real window through the roomslam executable.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/io/image.h"
#include "core/io/map_json.h"
#include "core/io/run_history.h"
#include "core/io/tum_trajectory.h"
#include "core/io/world.h"
#include "core/sim/simulator.h"
#include "tests/image_compare.h"
#include "tests/sim_util.h"
#include "tests/test_util.h"
#include "ui/viewer_controller.h"
#include "ui/viewer_panes.h"
#include "ui/viewer_session.h"

namespace roomslam {
namespace {

namespace fs = std::filesystem;

class ViewerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    testing::SimulateBoxWorld(dir_ / "seq", 96, 72, 2.0);
    options_.sequence = dir_ / "seq";
  }
  testing::TempDir dir_;
  ViewerOptions options_;
};

TEST_F(ViewerTest, StepsForwardAndBackThroughTheHistory) {
  ViewerSession session(options_);
  ViewerController controller(&session);
  EXPECT_EQ(session.processed(), 1);
  EXPECT_EQ(session.cursor(), 0);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(controller.HandleKey("Right").redraw);
  EXPECT_EQ(session.processed(), 4);
  EXPECT_EQ(session.cursor(), 3);
  controller.HandleKey("Left");
  controller.HandleKey("Left");
  EXPECT_EQ(session.cursor(), 1);
  EXPECT_EQ(session.processed(), 4);  // stepping back processes nothing
  controller.HandleKey("Right");
  EXPECT_EQ(session.cursor(), 2);
  EXPECT_EQ(session.processed(), 4);  // forward again comes from the history first
  controller.HandleKey("Home");
  EXPECT_EQ(session.cursor(), 0);
  EXPECT_EQ(session.Scene().hud.frame, 0);
  controller.HandleKey("End");
  EXPECT_EQ(session.cursor(), 3);
  EXPECT_EQ(session.Scene().hud.frame, 3);
}

TEST_F(ViewerTest, PlaysAtTheChosenSpeed) {
  ViewerSession session(options_);
  ViewerController controller(&session);
  EXPECT_FALSE(controller.Tick(1.0).redraw);  // paused: nothing happens
  controller.HandleKey("space");
  EXPECT_TRUE(controller.state().playing);
  // The sequence runs at 2 Hz: one second of real time at 1x is two frames.
  EXPECT_TRUE(controller.Tick(1.0).redraw);
  EXPECT_EQ(session.processed(), 3);
  controller.HandleKey("plus");
  EXPECT_DOUBLE_EQ(controller.speed(), 2.0);
  controller.Tick(1.0);
  EXPECT_EQ(session.processed(), 7);
  controller.HandleKey("minus");
  controller.HandleKey("minus");
  EXPECT_DOUBLE_EQ(controller.speed(), 0.5);
  controller.HandleKey("space");
  EXPECT_FALSE(controller.state().playing);
}

TEST_F(ViewerTest, FastForwardProcessesTheWholeSequence) {
  ViewerSession session(options_);
  ViewerController controller(&session);
  controller.HandleKey("g");
  for (int tick = 0; tick < 1000 && controller.state().fast_forward; ++tick) controller.Tick(0.033);
  EXPECT_EQ(session.processed(), session.frames());
  EXPECT_FALSE(controller.state().fast_forward);
  // The map grew while the robot drove: the scene at the end shows more than at the start.
  const std::size_t objects_at_end = session.Scene().map.objects.size();
  controller.HandleKey("Home");
  EXPECT_LE(session.Scene().map.objects.size(), objects_at_end);
  EXPECT_GT(objects_at_end, 0u);
}

TEST_F(ViewerTest, KeysToggleLayersViewsHelpAndQuit) {
  ViewerSession session(options_);
  ViewerController controller(&session);
  EXPECT_TRUE(controller.state().layers.cloud);
  controller.HandleKey("1");
  EXPECT_FALSE(controller.state().layers.cloud);
  controller.HandleKey("3");
  EXPECT_FALSE(controller.state().layers.rooms);
  controller.HandleKey("0");
  EXPECT_FALSE(controller.state().layers.grid);
  controller.HandleKey("F12");
  EXPECT_FALSE(controller.state().layers.hud);
  const SceneView before = controller.state().view;
  EXPECT_TRUE(controller.HandleKey("t").view_changed);
  EXPECT_NE(controller.state().view, before);
  EXPECT_TRUE(controller.HandleKey("r").reset_camera);
  EXPECT_TRUE(controller.HandleKey("s").screenshot);
  controller.HandleKey("h");
  EXPECT_TRUE(controller.state().help);
  EXPECT_NE(ViewerController::HelpText().find("step back"), std::string::npos);
  EXPECT_TRUE(controller.state().panes);
  EXPECT_TRUE(controller.HandleKey("p").layout_changed);
  EXPECT_FALSE(controller.state().panes);
  EXPECT_TRUE(controller.HandleKey("q").quit);
  EXPECT_FALSE(controller.HandleKey("x").redraw);  // an unbound key does nothing
}

// The panes' drawings: the plan of the shown frame, made to the pane's size, whose pixels turn
// back into map points; the plot of every processed frame, with its cursor at the shown frame
// and a click on the cursor giving that frame back.
TEST_F(ViewerTest, ThePanesDrawThePlanAndThePlotOfTheShownFrame) {
  ViewerSession session(options_);
  for (int i = 0; i < 40; ++i) session.StepForward();
  session.Seek(25);
  const SceneFrame scene = session.Scene();
  const PlanPane plan = BuildPlanPane(scene, 420, 380);
  EXPECT_EQ(plan.drawing.width, 420);
  EXPECT_EQ(plan.drawing.height, 380);
  ASSERT_FALSE(scene.estimate.empty());
  const Eigen::Vector2d robot = plan.frame.ToPixel(scene.estimate.back());
  EXPECT_GT(robot.x(), 0.0);
  EXPECT_LT(robot.x(), 420.0);
  EXPECT_GT(robot.y(), 0.0);
  EXPECT_LT(robot.y(), 380.0);
  EXPECT_LT((plan.frame.ToWorld(robot) - scene.estimate.back()).norm(), 1e-9);

  const std::vector<FrameRecord> records = session.Records();
  ASSERT_EQ(records.size(), 41u);
  EXPECT_EQ(records[25].frame, 25);
  const PlotPane plot = BuildPlotPane(records, session.frames(), session.cursor(), 400, 300);
  EXPECT_EQ(plot.drawing.width, 400);
  EXPECT_EQ(plot.x.size(), 41u);
  // The cursor: a vertical line in each of the two panels.
  std::vector<double> cursor_columns;
  for (const DrawingElement& element : plot.drawing.elements) {
    const auto* line = std::get_if<PolylineElement>(&element);
    if (line && line->points.size() == 2 && line->stroke.width == 1.5 && line->points[0].x() == line->points[1].x()) {
      cursor_columns.push_back(line->points[0].x());
    }
  }
  ASSERT_EQ(cursor_columns.size(), 2u);
  EXPECT_EQ(cursor_columns[0], cursor_columns[1]);
  EXPECT_EQ(PlotPaneFrameAt(plot, cursor_columns[0]), 25);
  // The axis spans the whole sequence: the last frame is at the panel's right edge.
  EXPECT_EQ(PlotPaneFrameAt(plot, 1e6), session.frames() - 1);
  EXPECT_EQ(PlotPaneFrameAt(plot, -1e6), 0);
}

// Picking: what a floor point or a 3D ray picks in a map of one 4 m x 3 m room (sides 0 and 1
// real), a chair and a free wall.
TEST(MapPicking, TheRobotAnObjectAWallAFreeWallOrTheRoomUnderAClick) {
  MapSnapshot map;
  RoomSnapshot room;
  room.id = 2;
  room.polygon = {Eigen::Vector2d(4, 0), Eigen::Vector2d(4, 3), Eigen::Vector2d(0, 3), Eigen::Vector2d(0, 0)};
  for (int k = 0; k < 4; ++k) room.walls[k] = {10 + k, 0.0, 0.0, k < 2, {}};
  map.rooms.push_back(room);
  map.objects.push_back({7, "chair", {1.0, 1.0}, 2, 5});
  FreeWallSnapshot free;
  free.id = 20;
  free.room = 2;
  free.from = {2.0, 1.0};
  free.to = {2.0, 2.0};
  map.free_walls.push_back(free);
  const Eigen::Vector2d robot(3.0, 1.0);
  using Kind = MapPick::Kind;
  EXPECT_EQ(PickInMap(map, {3.1, 1.1}, &robot).kind, Kind::kRobot);
  const MapPick chair = PickInMap(map, {1.2, 0.9}, &robot);
  EXPECT_EQ(chair.kind, Kind::kObject);
  EXPECT_EQ(chair.id, 7);
  // Wall k runs from corner k-1 to corner k: wall 0 (id 10) from (0, 0) to (4, 0).
  const MapPick wall = PickInMap(map, {2.5, 0.05});
  EXPECT_EQ(wall.kind, Kind::kWall);
  EXPECT_EQ(wall.id, 10);
  EXPECT_EQ(wall.room, 2);
  EXPECT_EQ(wall.segment[1], Eigen::Vector2d(4, 0));
  EXPECT_EQ(PickInMap(map, {2.05, 1.5}).kind, Kind::kFreeWall);
  const MapPick inside = PickInMap(map, {3.0, 2.2});
  EXPECT_EQ(inside.kind, Kind::kRoom);
  EXPECT_EQ(inside.id, 2);
  EXPECT_EQ(PickInMap(map, {9.0, 9.0}).kind, Kind::kNone);
  // From above and to the side: the ray passes the chair's box, though it meets the floor
  // beyond it; a ray past everything meets the floor in the room.
  const Eigen::Vector3d eye(1.0, -3.0, 3.0);
  const MapPick seen = PickAlongRay(map, eye, (Eigen::Vector3d(1.0, 1.0, 0.25) - eye).normalized());
  EXPECT_EQ(seen.kind, Kind::kObject);
  EXPECT_EQ(PickAlongRay(map, eye, (Eigen::Vector3d(3.0, 2.2, 0.0) - eye).normalized()).kind, Kind::kRoom);
  EXPECT_EQ(PickAlongRay(map, eye, Eigen::Vector3d(0, 0, 1)).kind, Kind::kNone);  // up, away from the floor
}

// The session's inspector on a live run: an object's graph poses and its covariance ellipse,
// the robot's beside it; a pick of nothing clears it.
TEST_F(ViewerTest, InspectingAnObjectMarksItsGraphPosesAndDrawsItsEllipse) {
  ViewerSession session(options_);
  while (session.StepForward()) {
  }
  const SceneFrame scene = session.Scene();
  ASSERT_FALSE(scene.map.objects.empty());
  const ObjectSnapshot& object = scene.map.objects.front();
  session.Inspect(PickInMap(scene.map, object.position));
  const SceneInspection& inspection = session.inspection();
  EXPECT_EQ(inspection.text.rfind("object " + std::to_string(object.id) + ": " + object.class_name, 0), 0u)
      << inspection.text;
  EXPECT_NE(inspection.text.find("observations from the graph poses marked"), std::string::npos) << inspection.text;
  EXPECT_GE(static_cast<int>(inspection.poses.size()), 1);
  ASSERT_GE(inspection.ellipses.size(), 1u) << inspection.text;
  EXPECT_EQ(inspection.ellipses[0].centre, object.position);
  EXPECT_EQ(session.Scene().inspection.text, inspection.text);  // shown with the scene
  const PlanPane plan = BuildPlanPane(session.Scene(), 400, 400);
  int highlighted = 0;
  for (const DrawingElement& element : plan.drawing.elements) {
    const auto* circle = std::get_if<CircleElement>(&element);
    highlighted += circle && circle->fill.r == 217 && circle->fill.b == 191;
  }
  EXPECT_EQ(highlighted, static_cast<int>(inspection.poses.size()));  // in the plan too
  session.Inspect({});
  EXPECT_TRUE(session.inspection().text.empty());
}

// `view OUT` on a finished run: the run's maps frame by frame, its final trajectory, nothing
// computed again.
TEST_F(ViewerTest, ReplaysAFinishedRunFromItsHistory) {
  const fs::path out = dir_ / "out";
  const std::string run = std::string(ROOMSLAM_BINARY) + " run " + options_.sequence.string() + " -o " + out.string() +
                          " --history > " + (dir_ / "run.log").string() + " 2>&1";
  ASSERT_EQ(std::system(run.c_str()), 0) << testing::ReadText(dir_ / "run.log");
  const std::vector<HistoryFrame> history = ReadRunHistory(out / "history.jsonl");
  ViewerOptions replay = options_;
  replay.replay = out;
  ViewerSession session(replay);
  EXPECT_TRUE(session.replaying());
  EXPECT_EQ(session.frames(), static_cast<int>(history.size()));
  const auto trajectory = ReadTumTrajectory(out / "trajectory.txt");
  int changes = 0;
  for (int i = 0; i < session.frames(); ++i) {
    if (i > 0) {
      ASSERT_TRUE(session.StepForward());
    }
    const SceneFrame scene = session.Scene();
    ASSERT_EQ(scene.hud.frame, i);
    EXPECT_EQ(scene.hud.nodes, history[i].record.nodes);
    ASSERT_EQ(scene.map.objects.size(), history[i].map->objects.size()) << i;
    ASSERT_EQ(scene.map.rooms.size(), history[i].map->rooms.size()) << i;
    for (std::size_t k = 0; k < scene.map.objects.size(); ++k) {
      EXPECT_EQ(scene.map.objects[k].position, history[i].map->objects[k].position) << i;
    }
    changes += i > 0 && history[i].map != history[i - 1].map;
    EXPECT_NEAR(scene.robot.x(), trajectory[i].pose.translation().x(), 1e-4) << "the final trajectory";
  }
  EXPECT_GT(changes, 2) << "the map grew while the run went on";
  EXPECT_FALSE(session.StepForward()) << "the run's last frame ends the replay";
  // The last frame's map is the run's map.json.
  const MapSnapshot final_map = ReadMapJson(out / "map.json");
  EXPECT_EQ(session.Scene().map.rooms.size(), final_map.rooms.size());

  // Without history.jsonl, the final map at every frame.
  fs::remove(out / "history.jsonl");
  ViewerSession plain(replay);
  EXPECT_EQ(plain.frames(), static_cast<int>(trajectory.size()));
  EXPECT_EQ(plain.Scene().map.objects.size(), final_map.objects.size());

  // Through the executable under Xvfb, as a user would: `view OUT`.
  if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0) return;
  const std::string view = "xvfb-run -a -s '-screen 0 800x600x24' " + std::string(ROOMSLAM_BINARY) + " view " +
                           out.string() + " --width 640 --height 480 --keys 'n,n,q' > " + (dir_ / "view.log").string() +
                           " 2>&1";
  EXPECT_EQ(std::system(view.c_str()), 0) << testing::ReadText(dir_ / "view.log");
  const std::string wrong = std::string(ROOMSLAM_BINARY) + " view " + out.string() + " --sequence " +
                            (dir_ / "none").string() + " > " + (dir_ / "wrong.log").string() + " 2>&1";
  const int status = std::system(wrong.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 2) << testing::ReadText(dir_ / "wrong.log");
}

// The scene alone (p hides the panes): steps, a screenshot of each view, a layer toggled.
TEST_F(ViewerTest, TheRealWindowUnderXvfb) {
  if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0) GTEST_SKIP() << "xvfb-run is not installed";
  const fs::path shots = dir_ / "shots";
  fs::create_directories(shots);
  const std::string command = "xvfb-run -a -s '-screen 0 800x600x24' " + std::string(ROOMSLAM_BINARY) +
                              " view " + options_.sequence.string() + " --width 640 --height 480 --screenshots " +
                              shots.string() + " --keys 'p,n,n,n,s,t,s,1,s,q' > " + (dir_ / "log").string() + " 2>&1";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 0) << testing::ReadText(dir_ / "log");
  std::vector<fs::path> pictures;
  for (const auto& entry : fs::directory_iterator(shots)) pictures.push_back(entry.path());
  std::sort(pictures.begin(), pictures.end());
  ASSERT_EQ(pictures.size(), 3u) << testing::ReadText(dir_ / "log");
  const ColorImage perspective = ReadColorImage(pictures[0]), top = ReadColorImage(pictures[1]),
                   no_cloud = ReadColorImage(pictures[2]);
  EXPECT_EQ(perspective.width, 640);
  EXPECT_EQ(pictures[0].filename().string().substr(0, 15), "roomslam-000003");  // three steps
  EXPECT_GT(testing::CompareImages(perspective, top).fraction, 0.02);  // the view changed
  EXPECT_GT(testing::CompareImages(top, no_cloud).fraction, 0.001);    // the cloud went away
}

// Clicks in the panes, as a user would make them: in the plan the 3D view turns to look at the
// point, in the plot the viewer goes to the frame; `p` gives the scene the whole window.
TEST_F(ViewerTest, ClicksInThePanesMoveTheViewAndTheFrame) {
  if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0) GTEST_SKIP() << "xvfb-run is not installed";
  const fs::path shots = dir_ / "shots";
  fs::create_directories(shots);
  // 30 frames; a click in the plan's middle, one in the plot a third of the way along its
  // x axis, then the panes hidden.
  std::string keys;
  for (int i = 0; i < 30; ++i) keys += "n,";
  keys += "s,click:0.81/0.7,s,click:0.75/0.2,p,s,q";
  const std::string command = "xvfb-run -a -s '-screen 0 800x600x24' " + std::string(ROOMSLAM_BINARY) +
                              " view " + options_.sequence.string() + " --width 640 --height 480 --screenshots " +
                              shots.string() + " --keys '" + keys + "' > " + (dir_ / "log").string() + " 2>&1";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  const std::string log = testing::ReadText(dir_ / "log");
  ASSERT_EQ(WEXITSTATUS(status), 0) << log;
  double x = 0, y = 0;
  const auto looks = log.find("the 3D view looks at (");
  ASSERT_NE(looks, std::string::npos) << log;
  ASSERT_EQ(std::sscanf(log.c_str() + looks, "the 3D view looks at (%lf, %lf)", &x, &y), 2) << log;
  EXPECT_TRUE(std::isfinite(x) && std::isfinite(y) && std::fabs(x) < 20 && std::fabs(y) < 20) << log;
  // The click inspected what is there: the plan's middle is in the room, or on what is in it.
  const std::string picked = log.substr(log.find('\n', looks) + 1, 40);
  EXPECT_TRUE(picked.rfind("viewer: room ", 0) == 0 || picked.rfind("viewer: object ", 0) == 0 ||
              picked.rfind("viewer: wall ", 0) == 0 || picked.rfind("viewer: robot ", 0) == 0)
      << log;
  int frame = -1;
  const auto went = log.find("viewer: frame ");
  ASSERT_NE(went, std::string::npos) << log;
  ASSERT_EQ(std::sscanf(log.c_str() + went, "viewer: frame %d", &frame), 1) << log;
  EXPECT_GE(frame, 0);
  EXPECT_LT(frame, 30);  // within the processed frames
  std::vector<fs::path> pictures;
  for (const auto& entry : fs::directory_iterator(shots)) pictures.push_back(entry.path());
  std::sort(pictures.begin(), pictures.end());
  ASSERT_EQ(pictures.size(), 3u) << log;
  const ColorImage before = ReadColorImage(pictures[0]), centred = ReadColorImage(pictures[1]),
                   alone = ReadColorImage(pictures[2]);
  // The plan pane holds the map's green walls or blue trajectory; the plot its blue series.
  auto coloured = [](const ColorImage& image, int u0, int u1, int v0, int v1) {
    int count = 0;
    for (int v = v0; v < v1; ++v) {
      for (int u = u0; u < u1; ++u) {
        const std::uint8_t* p = &image.rgb[(static_cast<std::size_t>(v) * image.width + u) * 3];
        count += (p[2] > p[0] + 80 && p[2] > p[1] + 40) || (p[1] > p[0] + 60 && p[1] > p[2] + 40);
      }
    }
    return count;
  };
  EXPECT_GT(coloured(before, 420, 640, 0, 270), 50);    // the plan, top right
  EXPECT_GT(coloured(before, 420, 640, 290, 480), 20);  // the plot, bottom right
  EXPECT_GT(testing::CompareImages(before, centred).fraction, 0.01);  // the 3D view moved
  EXPECT_GT(testing::CompareImages(centred, alone).fraction, 0.05);   // the scene took the window
}

}  // namespace
}  // namespace roomslam
