// Faults around a run rather than in its input: signals, a second process on the same output,
// a process killed outright. Each checks the exit status, what is printed and what is left in
// OUT and beside it.

#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "core/io/map_json.h"
#include "core/io/tum_trajectory.h"
#include "tests/integration/cli_util.h"
#include "tests/test_util.h"

namespace roomslam {
namespace {

namespace fs = std::filesystem;
using testing::Process;
using testing::ReadText;
using testing::RunRoomslam;
using testing::TempDir;
using testing::WaitFor;

// A run long enough to be interrupted: the demo world at 30 Hz, small images (about 7900 frames).
class Faults : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    shared_ = new TempDir;
    const auto sim = RunRoomslam("simulate " + std::string(ROOMSLAM_SOURCE_DIR) + "/assets/worlds/demo.json -o " +
                                 (*shared_ / "seq").string() + " --width 48 --height 36 --rate 30");
    ASSERT_EQ(sim.status, 0) << sim.output;
  }
  static void TearDownTestSuite() {
    delete shared_;
    shared_ = nullptr;
  }
  static fs::path Seq() { return *shared_ / "seq"; }
  // OUT holds a previous run's outputs (a small marker set) before each test.
  void WritePrevious() {
    testing::WriteText(out_ / "map.json", "previous map");
    testing::WriteText(out_ / "stats.csv", "previous stats");
  }
  fs::path Staging(const Process& p) const { return dir_ / (".out.tmp-" + std::to_string(p.pid())); }
  std::vector<std::string> Beside() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_.path())) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

  static TempDir* shared_;  // the sequence, made once
  TempDir dir_;             // OUT and the log, for each test
  fs::path out_ = dir_ / "out";
  fs::path log_ = dir_ / "log.txt";
};
TempDir* Faults::shared_ = nullptr;

TEST_F(Faults, TheFirstSigintWritesThePartialMapAndExits130) {
  WritePrevious();
  // The snapshot of frame 5 says that frames were processed (a signal before the first frame
  // gives a partial set of none, which is right but not what this test is after).
  Process run({"run", Seq().string(), "-o", out_.string(), "--snapshot-every", "5"}, log_);
  ASSERT_TRUE(WaitFor(Staging(run) / "snapshots" / "frame_000005.png"));
  run.Signal(SIGINT);
  EXPECT_EQ(run.Wait(), 130);
  const std::string log = ReadText(log_);
  EXPECT_NE(log.find("interrupted by SIGINT: stopped after"), std::string::npos) << log;
  EXPECT_NE(log.find(" frames; the outputs are partial"), std::string::npos) << log;
  const MapSnapshot map = ReadMapJson(out_ / "map.json");  // a valid map, marked partial
  EXPECT_TRUE(map.partial);
  const auto trajectory = ReadTumTrajectory(out_ / "trajectory.txt");
  EXPECT_GE(trajectory.size(), 6u);
  EXPECT_LT(trajectory.size(), 7000u);
  // The partial set replaced the previous one whole.
  EXPECT_NE(ReadText(out_ / "stats.csv"), "previous stats");
  EXPECT_TRUE(fs::exists(out_ / "floorplan.svg"));
  EXPECT_EQ(Beside(), (std::vector<std::string>{".out.lock", "log.txt", "out"}));
}

TEST_F(Faults, SigtermExits143WithThePartialMap) {
  Process run({"run", Seq().string(), "-o", out_.string()}, log_);
  ASSERT_TRUE(WaitFor(Staging(run)));
  run.Signal(SIGTERM);
  EXPECT_EQ(run.Wait(), 143);
  EXPECT_TRUE(ReadMapJson(out_ / "map.json").partial);
  EXPECT_NE(ReadText(log_).find("interrupted by SIGTERM"), std::string::npos);
}

TEST_F(Faults, ASecondSignalStopsAtOnceAndLeavesThePreviousOutputs) {
  WritePrevious();
  Process run({"run", Seq().string(), "-o", out_.string()}, log_);
  ASSERT_TRUE(WaitFor(Staging(run)));
  run.Signal(SIGINT);
  run.Signal(SIGINT);
  EXPECT_EQ(run.Wait(), 130);
  // Either the second signal came before the outputs were swapped in (the previous set stays)
  // or after (the partial set is whole): never a mix.
  if (ReadText(out_ / "map.json") == "previous map") {
    EXPECT_EQ(ReadText(out_ / "stats.csv"), "previous stats");
    EXPECT_FALSE(fs::exists(out_ / "trajectory.txt"));
  } else {
    EXPECT_TRUE(ReadMapJson(out_ / "map.json").partial);
    EXPECT_TRUE(fs::exists(out_ / "trajectory.txt"));
  }
  // What the killed run left beside OUT goes with the next run.
  const auto next = RunRoomslam("run " + Seq().string() + " -o " + out_.string() + " --estimator odometry");
  EXPECT_EQ(next.status, 0) << next.output;
  EXPECT_FALSE(ReadMapJson(out_ / "map.json").partial);
  EXPECT_EQ(Beside(), (std::vector<std::string>{".out.lock", "log.txt", "out"}));
}

TEST_F(Faults, AKilledRunLeavesThePreviousOutputsWhole) {
  WritePrevious();
  Process run({"run", Seq().string(), "-o", out_.string()}, log_);
  ASSERT_TRUE(WaitFor(Staging(run)));
  run.Signal(SIGKILL);
  EXPECT_EQ(run.Wait(), 128 + SIGKILL);
  EXPECT_EQ(ReadText(out_ / "map.json"), "previous map");
  EXPECT_EQ(ReadText(out_ / "stats.csv"), "previous stats");
}

TEST_F(Faults, ASecondRunIntoTheSameOutputIsRefusedAndNamesTheFirst) {
  Process first({"run", Seq().string(), "-o", out_.string()}, log_);
  ASSERT_TRUE(WaitFor(Staging(first)));
  const auto second = RunRoomslam("run " + Seq().string() + " -o " + out_.string() + "/");
  EXPECT_EQ(second.status, 2) << second.output;
  EXPECT_NE(second.output.find("is being written by another roomslam process (pid " + std::to_string(first.pid()) + ")"),
            std::string::npos)
      << second.output;
  EXPECT_EQ(first.Wait(), 0) << ReadText(log_);
  EXPECT_FALSE(ReadMapJson(out_ / "map.json").partial);  // the first run's outputs, whole
}

TEST_F(Faults, AnInterruptedSimulationRemovesItsStagingFolder) {
  Process sim({"simulate", std::string(ROOMSLAM_SOURCE_DIR) + "/assets/worlds/demo.json", "-o", out_.string(),
               "--width", "160", "--height", "120"},
              log_);
  ASSERT_TRUE(WaitFor(Staging(sim)));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // some images written
  sim.Signal(SIGINT);
  EXPECT_EQ(sim.Wait(), 130);
  EXPECT_NE(ReadText(log_).find("interrupted by SIGINT"), std::string::npos);
  EXPECT_EQ(Beside(), (std::vector<std::string>{".out.lock", "log.txt"}));
}

}  // namespace
}  // namespace roomslam
