// The viewer driven by key events: first its controller and session without a window, then, where
// Xvfb is installed, the real window through the roomslam executable.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>

#include "core/io/image.h"
#include "core/io/world.h"
#include "core/sim/simulator.h"
#include "tests/image_compare.h"
#include "tests/sim_util.h"
#include "tests/test_util.h"
#include "ui/viewer_controller.h"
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
  EXPECT_TRUE(controller.HandleKey("q").quit);
  EXPECT_FALSE(controller.HandleKey("x").redraw);  // an unbound key does nothing
}

TEST_F(ViewerTest, TheRealWindowUnderXvfb) {
  if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0) GTEST_SKIP() << "xvfb-run is not installed";
  const fs::path shots = dir_ / "shots";
  fs::create_directories(shots);
  const std::string command = "xvfb-run -a -s '-screen 0 800x600x24' " + std::string(ROOMSLAM_BINARY) +
                              " view " + options_.sequence.string() + " --width 640 --height 480 --screenshots " +
                              shots.string() + " --keys 'n,n,n,s,t,s,1,s,q' > " + (dir_ / "log").string() + " 2>&1";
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

}  // namespace
}  // namespace roomslam
