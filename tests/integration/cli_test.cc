// Runs the roomslam executable the way a user or an outside script would, with no X display.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <string>

#include "core/common/pose2.h"
#include "core/io/map_json.h"
#include "core/io/sensor.h"
#include "core/io/tum_trajectory.h"
#include "tests/integration/cli_util.h"
#include "tests/test_util.h"

namespace roomslam {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;
using testing::WriteText;

using testing::Contains;
using testing::Outcome;
using testing::RunRoomslam;

TEST(Cli, HelpAndUsage) {
  EXPECT_EQ(RunRoomslam("--help").status, 0);
  for (const char* command : {"demo", "simulate", "run", "view", "eval", "config", "floorplan", "plot-stats", "bench"}) {
    EXPECT_EQ(RunRoomslam(std::string(command) + " --help").status, 0) << command;
  }
  EXPECT_EQ(RunRoomslam("").status, 2);
  EXPECT_EQ(RunRoomslam("frobnicate").status, 2);
  EXPECT_EQ(RunRoomslam("simulate w.json").status, 2);  // -o is required
  EXPECT_EQ(RunRoomslam("simulate w.json -o x --rate banana").status, 2);
}

TEST(Cli, BadWorldFilesExitWithStatusTwoAndNameTheProblem) {
  TempDir dir;
  Outcome missing = RunRoomslam("simulate " + (dir / "none.json").string() + " -o " + (dir / "s").string());
  EXPECT_EQ(missing.status, 2);
  EXPECT_TRUE(Contains(missing, "none.json: no such file")) << missing.output;

  WriteText(dir / "bad.json", R"({"format": "roomslam-world/1", "walls": [{"from": [0, 0]}],
                                  "path": [[0, 0], [1, 0]]})");
  Outcome bad = RunRoomslam("simulate " + (dir / "bad.json").string() + " -o " + (dir / "s").string());
  EXPECT_EQ(bad.status, 2);
  EXPECT_TRUE(Contains(bad, "bad.json: key 'walls[0].to': missing")) << bad.output;
  EXPECT_FALSE(fs::exists(dir / "s"));

  Outcome option = RunRoomslam("simulate " + (dir / "bad.json").string() + " -o x --rate -3");
  EXPECT_EQ(option.status, 2);
}

// The realistic profile from the command line: its camera, its clock, its parameters, and the
// docs' table of them as the program prints it.
TEST(Cli, SimulateTakesAProfileAndItsParameters) {
  TempDir dir;
  WriteText(dir / "box.json", testing::kBoxWorldJson);
  const std::string simulate = "simulate " + (dir / "box.json").string() + " --width 96 --height 72 --rate 3 -o ";
  const Outcome real = RunRoomslam(simulate + (dir / "real").string() + " --profile realistic");
  ASSERT_EQ(real.status, 0) << real.output;
  EXPECT_TRUE(Contains(real, "at profile realistic")) << real.output;
  const SensorSetup sensor = ReadSensorSetup(dir / "real" / "sequence.json");
  EXPECT_NEAR(sensor.camera_in_base.translation().z(), 0.6, 1e-9);
  const std::vector<StampedPose> odometry = ReadTumTrajectory(dir / "real" / "odometry.txt");
  ASSERT_GT(odometry.size(), 10u);
  EXPECT_NEAR(odometry[1].timestamp - odometry[0].timestamp, 0.1, 1e-5);  // 10 Hz under a 3 Hz camera

  const Outcome set = RunRoomslam(simulate + (dir / "set").string() +
                                  " --profile realistic --profile-set scene.people=0,odometry.rate_hz=0 --camera-height 0.8");
  ASSERT_EQ(set.status, 0) << set.output;
  EXPECT_NEAR(ReadSensorSetup(dir / "set" / "sequence.json").camera_in_base.translation().z(), 0.8, 1e-9);
  const std::vector<StampedPose> at_frames = ReadTumTrajectory(dir / "set" / "odometry.txt");
  ASSERT_GT(at_frames.size(), 2u);
  EXPECT_NEAR(at_frames[1].timestamp - at_frames[0].timestamp, 1.0 / 3.0, 1e-5);

  for (const auto& [arguments, message] :
       {std::pair{" --profile kind", "unknown profile 'kind'"},
        std::pair{" --profile-set depth.bogus=1", "unknown parameter 'depth.bogus'"},
        std::pair{" --profile-set depth.baseline_m=x", "'x' is not a number"},
        std::pair{" --profile-set detections.miss_rate=3", "detections.miss_rate must be in"}}) {
    const Outcome bad = RunRoomslam(simulate + (dir / "bad").string() + arguments);
    EXPECT_EQ(bad.status, 2) << arguments;
    EXPECT_TRUE(Contains(bad, message)) << bad.output;
    EXPECT_FALSE(fs::exists(dir / "bad"));
  }

  const Outcome table = RunRoomslam("simulate --profile-parameters");
  ASSERT_EQ(table.status, 0);
  EXPECT_TRUE(Contains(table, "| `detections.false_per_frame` | 0 | 0.4 |")) << table.output;
  const std::string docs = testing::ReadText(fs::path(ROOMSLAM_SOURCE_DIR) / "docs" / "formats.md");
  EXPECT_NE(docs.find(table.output), std::string::npos)
      << "docs/formats.md must hold the table `roomslam simulate --profile-parameters` prints";
}

class CliSequence : public ::testing::Test {
 protected:
  void SetUp() override {
    WriteText(dir_ / "box.json", testing::kBoxWorldJson);
    const Outcome sim = RunRoomslam("simulate " + (dir_ / "box.json").string() + " -o " + seq_.string() +
                            " --width 96 --height 72 --rate 3");
    ASSERT_EQ(sim.status, 0) << sim.output;
  }
  TempDir dir_;
  fs::path seq_ = dir_ / "seq";
  fs::path out_ = dir_ / "out";
};

// A simulated sequence's ground truth of the base in MIT Stata's format (t_us,x,y,theta, the
// robot base), its times shifted by `offset_s`.
void WriteStataGroundTruth(const fs::path& sequence, double offset_s, const fs::path& path) {
  std::string text = "t_us,x,y,theta\n";
  for (const StampedPose& p : ReadTumTrajectory(sequence / "groundtruth.txt")) {
    const Pose2 pose = ToPose2(p.pose);
    char line[128];
    std::snprintf(line, sizeof(line), "%.0f,%.6f,%.6f,%.6f\n", (p.timestamp + offset_s) * 1e6, pose.x(), pose.y(),
                  pose.theta());
    text += line;
  }
  WriteText(path, text);
}

TEST(CliBag, ABagIsListedRunImportedAndBadOnesExitWithStatusTwo) {
  TempDir dir;
  WriteText(dir / "box.json", testing::kBoxWorldJson);
  const fs::path bag = dir / "box.bag";
  const Outcome sim = RunRoomslam("simulate " + (dir / "box.json").string() + " -o " + (dir / "seq").string() +
                                  " --width 96 --height 72 --rate 10 --bag " + bag.string());
  ASSERT_EQ(sim.status, 0) << sim.output;
  EXPECT_TRUE(fs::is_regular_file(dir / "box.detections.txt"));

  const Outcome info = RunRoomslam("info " + bag.string());
  ASSERT_EQ(info.status, 0) << info.output;
  for (const char* text : {"/camera/rgb/image_color", "sensor_msgs/Image", "/pose", "nav_msgs/Odometry",
                           "tf/tfMessage", "layout: TUM RGB-D fr2 pioneer", "odom: /pose"}) {
    EXPECT_TRUE(Contains(info, text)) << text << "\n" << info.output;
  }

  const Outcome run = RunRoomslam("run " + bag.string() + " -o " + (dir / "out").string() + " --detections " +
                                  (dir / "box.detections.txt").string());
  ASSERT_EQ(run.status, 0) << run.output;
  const auto trajectory = ReadTumTrajectory(dir / "out" / "trajectory.txt");
  ASSERT_FALSE(trajectory.empty());
  EXPECT_GT(trajectory.front().timestamp, 1.3e9);  // the bag's Unix times, kept to the microsecond
  EXPECT_NE(testing::ReadText(dir / "out" / "map.json").find("chair"), std::string::npos);

  // Evaluated against ground truth in MIT Stata's format (the robot base, microseconds), and the
  // trajectory written in the camera's frame, as TUM's tools want it.
  WriteStataGroundTruth(dir / "seq", 1311868164.0, dir / "box.gt.laser.poses");
  const Outcome evaluated = RunRoomslam("run " + bag.string() + " -o " + (dir / "out_gt").string() + " --detections " +
                                        (dir / "box.detections.txt").string() + " --groundtruth " +
                                        (dir / "box.gt.laser.poses").string() + " --trajectory-frame camera");
  ASSERT_EQ(evaluated.status, 0) << evaluated.output;
  EXPECT_TRUE(Contains(evaluated, "ate_rmse_m=")) << evaluated.output;
  const auto camera = ReadTumTrajectory(dir / "out_gt" / "trajectory.txt");
  ASSERT_EQ(camera.size(), trajectory.size());
  EXPECT_NEAR(camera.front().pose.translation().z(), 1.0, 1e-6);  // the simulated camera is 1 m up
  EXPECT_NEAR(trajectory.front().pose.translation().z(), 0.0, 1e-9);
  const Outcome eval = RunRoomslam("eval --gt " + (dir / "box.gt.laser.poses").string() + " --est " +
                                   (dir / "out" / "trajectory.txt").string());
  ASSERT_EQ(eval.status, 0) << eval.output;
  EXPECT_TRUE(Contains(eval, "ate_rmse_m=")) << eval.output;
  EXPECT_EQ(RunRoomslam("run " + bag.string() + " -o " + (dir / "o5").string() + " --trajectory-frame robot").status, 2);

  const Outcome import = RunRoomslam("import " + bag.string() + " -o " + (dir / "imported").string());
  ASSERT_EQ(import.status, 0) << import.output;
  for (const char* name : {"rgb.txt", "depth.txt", "odometry.txt", "sequence.json"}) {
    EXPECT_TRUE(fs::is_regular_file(dir / "imported" / name)) << name;
  }
  EXPECT_EQ(RunRoomslam("run " + (dir / "imported").string() + " -o " + (dir / "out2").string()).status, 0);

  WriteText(dir / "fake.bag", "#ROSBAG V2.0\nnot really\n");
  for (const std::string& command : {"info " + (dir / "fake.bag").string(),
                                     "run " + (dir / "fake.bag").string() + " -o " + (dir / "o3").string(),
                                     "import " + (dir / "fake.bag").string() + " -o " + (dir / "o4").string(),
                                     "info " + bag.string() + " --topics rgb=/nope",
                                     "info " + bag.string() + " --topics colour=/a"}) {
    const Outcome bad = RunRoomslam(command);
    EXPECT_EQ(bad.status, 2) << command << "\n" << bad.output;
    EXPECT_FALSE(fs::exists(dir / "o3") || fs::exists(dir / "o4")) << command;
  }
}

// A bag that roomslam did not write: tests/tools/foreign_bag.py writes it from the bag format's
// specification with Python's standard library (bz2 chunks, Unix times, bgr8 colour, 32FC1 depth
// with NaN, 10 Hz odometry under a 30 Hz camera, tf/tfMessage with leading slashes).
TEST(CliBag, ABagWrittenByAnotherToolMapsAsItsFolder) {
  TempDir dir;
  WriteText(dir / "box.json", testing::kBoxWorldJson);
  const fs::path seq = dir / "seq";
  ASSERT_EQ(RunRoomslam("simulate " + (dir / "box.json").string() + " -o " + seq.string() +
                        " --width 96 --height 72 --rate 30").status, 0);
  const std::string script = std::string(ROOMSLAM_SOURCE_DIR) + "/tests/tools/foreign_bag.py";
  const std::string write = "python3 " + script + " " + seq.string() + " " + (dir / "foreign.bag").string() + " " +
                            (dir / "foreign.detections.txt").string();
  ASSERT_EQ(std::system(write.c_str()), 0) << write;

  const Outcome info = RunRoomslam("info " + (dir / "foreign.bag").string());
  ASSERT_EQ(info.status, 0) << info.output;
  EXPECT_TRUE(Contains(info, "layout: TUM RGB-D fr2 pioneer")) << info.output;
  const Outcome from_bag = RunRoomslam("run " + (dir / "foreign.bag").string() + " -o " + (dir / "bag").string() +
                                       " --detections " + (dir / "foreign.detections.txt").string());
  ASSERT_EQ(from_bag.status, 0) << from_bag.output;
  const Outcome from_folder = RunRoomslam("run " + seq.string() + " -o " + (dir / "folder").string());
  ASSERT_EQ(from_folder.status, 0) << from_folder.output;
  const auto a = ReadTumTrajectory(dir / "bag" / "trajectory.txt");
  const auto b = ReadTumTrajectory(dir / "folder" / "trajectory.txt");
  // The frames after the last 10 Hz odometry message are dropped.
  ASSERT_GE(a.size() + 2, b.size());
  ASSERT_LE(a.size(), b.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(a[i].timestamp - 1311868164.0, b[i].timestamp, 2e-6);
    worst = std::max(worst, (a[i].pose.translation() - b[i].pose.translation()).norm());
  }
  RecordProperty("worst_pose_difference_m", std::to_string(worst));
  EXPECT_LT(worst, 0.02);
  EXPECT_EQ(ReadMapJson(dir / "bag" / "map.json").objects.size(), ReadMapJson(dir / "folder" / "map.json").objects.size());

  // Imported, it runs the same as the bag.
  ASSERT_EQ(RunRoomslam("import " + (dir / "foreign.bag").string() + " -o " + (dir / "imported").string() +
                        " --detections " + (dir / "foreign.detections.txt").string()).status, 0);
  ASSERT_EQ(RunRoomslam("run " + (dir / "imported").string() + " -o " + (dir / "imported_out").string()).status, 0);
  const auto c = ReadTumTrajectory(dir / "imported_out" / "trajectory.txt");
  ASSERT_EQ(c.size(), a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_LT((a[i].pose.translation() - c[i].pose.translation()).norm(), 1e-3) << i;
  }
}

// The number after `key=` in the output; NaN when there is none.
double Value(const Outcome& outcome, const std::string& key) {
  const std::size_t at = outcome.output.find(key + "=");
  return at == std::string::npos ? std::nan("") : std::atof(outcome.output.c_str() + at + key.size() + 1);
}

// The pioneer's case: a camera 0.6 m up looking 6 degrees down, in a bag whose tf says nothing
// of the mounting (/world -> /kinect, an identity, as the TUM bags). The floor gives the height,
// pitch and roll; the forward offset, which the floor does not show, is measured by the user
// and given with --extrinsics (its height, pitch and roll replaced by the calibration).
TEST(CliBag, APitchedCameraBehindAPlaceholderTfIsCalibratedFromTheFloor) {
  TempDir dir;
  WriteText(dir / "box.json", testing::kBoxWorldJson);
  const fs::path seq = dir / "seq", bag = dir / "pioneer.bag";
  ASSERT_EQ(RunRoomslam("simulate " + (dir / "box.json").string() + " -o " + seq.string() +
                        " --width 128 --height 96 --rate 10 --camera-height 0.6 --camera-pitch 6").status, 0);
  const std::string write = "python3 " + std::string(ROOMSLAM_SOURCE_DIR) + "/tests/tools/foreign_bag.py " +
                            seq.string() + " " + bag.string() + " " + (dir / "pioneer.detections.txt").string() +
                            " --placeholder-tf";
  ASSERT_EQ(std::system(write.c_str()), 0) << write;

  const Outcome calibrated = RunRoomslam("calibrate " + bag.string());
  ASSERT_EQ(calibrated.status, 0) << calibrated.output;
  EXPECT_NEAR(Value(calibrated, "camera_height_m"), 0.6, 0.02) << calibrated.output;
  EXPECT_NEAR(Value(calibrated, "camera_pitch_deg"), 6.0, 0.5) << calibrated.output;
  EXPECT_NEAR(Value(calibrated, "camera_roll_deg"), 0.0, 0.5) << calibrated.output;
  EXPECT_EQ(RunRoomslam("calibrate " + bag.string() + " --write").status, 2);  // a bag is not rewritten

  constexpr double kEpoch = 1311868164.0;  // what foreign_bag.py adds to the folder's times
  WriteStataGroundTruth(seq, kEpoch, dir / "pioneer.gt.laser.poses");
  const std::string common = " --detections " + (dir / "pioneer.detections.txt").string() + " --groundtruth " +
                             (dir / "pioneer.gt.laser.poses").string();
  const Outcome from_bag = RunRoomslam("run " + bag.string() + " -o " + (dir / "bag").string() + common +
                                       " --extrinsics \"0.1 0 1 0 0 0\" --calibrate-floor");
  ASSERT_EQ(from_bag.status, 0) << from_bag.output;
  EXPECT_TRUE(Contains(from_bag, "camera calibrated from the floor")) << from_bag.output;
  const Outcome uncalibrated = RunRoomslam("run " + bag.string() + " -o " + (dir / "level").string() + common +
                                           " --extrinsics \"0.1 0 1 0 0 0\"");
  const Outcome from_folder = RunRoomslam("run " + seq.string() + " -o " + (dir / "folder").string());
  ASSERT_EQ(from_folder.status, 0) << from_folder.output;
  const double ate = Value(from_bag, "ate_rmse_m"), folder_ate = Value(from_folder, "ate_rmse_m");
  RecordProperty("ate_calibrated_bag_m", std::to_string(ate));
  RecordProperty("ate_folder_true_mounting_m", std::to_string(folder_ate));
  RecordProperty("ate_bag_level_camera_assumed_m", std::to_string(Value(uncalibrated, "ate_rmse_m")));
  EXPECT_LT(ate, 0.10) << from_bag.output;
  EXPECT_LT(ate, folder_ate + 0.02) << from_bag.output << from_folder.output;

  // A folder's sequence.json takes the result; its other keys stay.
  fs::copy(seq, dir / "written", fs::copy_options::recursive);
  const SensorSetup original = ReadSensorSetup(dir / "written" / "sequence.json");
  Eigen::Isometry3d wrong = original.camera_in_base;
  wrong.translation().z() = 1.2;
  WriteCameraPose(dir / "written" / "sequence.json", original, wrong);
  ASSERT_NEAR(ReadSensorSetup(dir / "written" / "sequence.json").camera_in_base.translation().z(), 1.2, 1e-9);
  const Outcome written = RunRoomslam("calibrate " + (dir / "written").string() + " --write --frames 10");
  ASSERT_EQ(written.status, 0) << written.output;
  const SensorSetup setup = ReadSensorSetup(dir / "written" / "sequence.json");
  EXPECT_NEAR(setup.camera_in_base.translation().z(), 0.6, 0.02);
  EXPECT_NEAR(setup.camera_in_base.translation().x(), 0.1, 1e-9);  // the forward offset kept
  const Eigen::Vector3d optical_axis = setup.camera_in_base.linear().col(2);
  EXPECT_NEAR(std::asin(-optical_axis.z()) / kDegree, 6.0, 0.5);
  EXPECT_NE(testing::ReadText(dir / "written" / "sequence.json").find("\"simulator\""), std::string::npos);
}

TEST_F(CliSequence, RunWritesEveryOutputWithoutADisplay) {
  const Outcome run = RunRoomslam("run " + seq_.string() + " -o " + out_.string());
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_TRUE(Contains(run, "ate_rmse_m=")) << run.output;
  for (const char* name : {"trajectory.txt", "map.json", "stats.csv", "floorplan.png", "floorplan.svg"}) {
    EXPECT_TRUE(fs::is_regular_file(out_ / name)) << name;
  }
  const auto trajectory = ReadTumTrajectory(out_ / "trajectory.txt");
  const auto groundtruth = ReadTumTrajectory(seq_ / "groundtruth.txt");
  EXPECT_EQ(trajectory.size(), groundtruth.size());
  EXPECT_NO_THROW(ReadMapJson(out_ / "map.json"));
  const std::string stats = testing::ReadText(out_ / "stats.csv");
  EXPECT_EQ(stats.rfind("frame,timestamp,room,nodes,edges,frontend_ms,backend_ms\n", 0), 0u);
  const cv::Mat png = cv::imread((out_ / "floorplan.png").string());
  EXPECT_GT(png.cols, 300);
  EXPECT_NE(testing::ReadText(out_ / "floorplan.svg").find("<svg"), std::string::npos);

  const Outcome eval = RunRoomslam("eval --gt " + (seq_ / "groundtruth.txt").string() + " --est " +
                           (out_ / "trajectory.txt").string());
  EXPECT_EQ(eval.status, 0) << eval.output;
  EXPECT_TRUE(Contains(eval, "ate_rmse_m=")) << eval.output;

  // The map against its world: the run's summary and eval's agree, and eval's JSON has each figure.
  EXPECT_TRUE(Contains(run, "rooms as the IPA benchmark scores them: recall ")) << run.output;
  const std::string scored = " --map " + (out_ / "map.json").string() + " --world " + (seq_ / "world.json").string();
  const Outcome map_eval = RunRoomslam("eval --gt " + (seq_ / "groundtruth.txt").string() + " --est " +
                                       (out_ / "trajectory.txt").string() + scored + " --json " +
                                       (dir_ / "eval.json").string());
  ASSERT_EQ(map_eval.status, 0) << map_eval.output;
  const auto line = [](const Outcome& o) {
    const std::size_t at = o.output.find("rooms as the IPA benchmark");
    return at == std::string::npos ? std::string() : o.output.substr(at, o.output.find('\n', at) - at);
  };
  EXPECT_EQ(line(map_eval), line(run));
  const nlohmann::json json = nlohmann::json::parse(testing::ReadText(dir_ / "eval.json"));
  EXPECT_TRUE(json["map"]["rooms"]["recall"].is_number()) << json.dump();
  EXPECT_EQ(json["map"]["rooms"]["per_true_room"].size(), json["map"]["rooms"]["true"].get<std::size_t>());
  // Odometry whose stamps match none of the ground truth's is an error, not an ATE of 0.
  std::string shifted;
  for (const StampedPose& p : ReadTumTrajectory(seq_ / "odometry.txt")) {
    const Eigen::Vector3d t = p.pose.translation();
    const Eigen::Quaterniond q(p.pose.linear());
    shifted += std::to_string(p.timestamp + 0.05) + " " + std::to_string(t.x()) + " " + std::to_string(t.y()) + " " +
               std::to_string(t.z()) + " " + std::to_string(q.x()) + " " + std::to_string(q.y()) + " " +
               std::to_string(q.z()) + " " + std::to_string(q.w()) + "\n";
  }
  WriteText(dir_ / "shifted.txt", shifted);
  const Outcome offset = RunRoomslam("eval --gt " + (seq_ / "groundtruth.txt").string() + " --est " +
                                     (out_ / "trajectory.txt").string() + " --odom " + (dir_ / "shifted.txt").string());
  EXPECT_EQ(offset.status, 2) << offset.output;
  EXPECT_TRUE(Contains(offset, "shifted.txt: fewer than 3 poses match")) << offset.output;
  // --map needs --world, and the other way round.
  EXPECT_EQ(RunRoomslam("eval --gt " + (seq_ / "groundtruth.txt").string() + " --est " +
                        (out_ / "trajectory.txt").string() + " --map " + (out_ / "map.json").string())
                .status,
            2);
}

TEST_F(CliSequence, SnapshotsGraphExportPlotsAndTheFloorPlanCommand) {
  const Outcome run = RunRoomslam("run " + seq_.string() + " -o " + out_.string() + " --snapshot-every 10 --g2o " +
                                  (out_ / "graph.g2o").string());
  ASSERT_EQ(run.status, 0) << run.output;
  int snapshots = 0;
  for (const auto& entry : fs::directory_iterator(out_ / "snapshots")) {
    const cv::Mat image = cv::imread(entry.path().string());
    EXPECT_EQ(image.cols, 960) << entry.path();
    ++snapshots;
  }
  const int frames = static_cast<int>(ReadTumTrajectory(out_ / "trajectory.txt").size());
  EXPECT_EQ(snapshots, (frames + 9) / 10);
  EXPECT_NE(testing::ReadText(out_ / "graph.g2o").find("VERTEX_SE2 0 "), std::string::npos);

  const Outcome eval = RunRoomslam("eval --gt " + (seq_ / "groundtruth.txt").string() + " --est " +
                                   (out_ / "trajectory.txt").string() + " --odom " + (seq_ / "odometry.txt").string() +
                                   " --plot " + (out_ / "eval.png").string() + " --json " + (out_ / "eval.json").string());
  ASSERT_EQ(eval.status, 0) << eval.output;
  EXPECT_TRUE(Contains(eval, "rpe_translation_rmse_m=")) << eval.output;
  EXPECT_TRUE(Contains(eval, "odometry_ate_rmse_m=")) << eval.output;
  EXPECT_NE(testing::ReadText(out_ / "eval.json").find("\"rmse_m\""), std::string::npos);
  EXPECT_EQ(cv::imread((out_ / "eval.png").string()).cols, 900);

  const Outcome stats = RunRoomslam("plot-stats " + (out_ / "stats.csv").string() + " -o " + (out_ / "fig8.png").string());
  ASSERT_EQ(stats.status, 0) << stats.output;
  EXPECT_EQ(cv::imread((out_ / "fig8.png").string()).cols, 1000);
  WriteText(dir_ / "bad.csv", "frame,timestamp\n1,2\n");
  EXPECT_EQ(RunRoomslam("plot-stats " + (dir_ / "bad.csv").string() + " -o " + (dir_ / "x.png").string()).status, 2);

  const Outcome plan = RunRoomslam("floorplan " + (out_ / "map.json").string() + " -o " + (dir_ / "again.png").string() +
                                   " --trajectory " + (out_ / "trajectory.txt").string());
  ASSERT_EQ(plan.status, 0) << plan.output;
  EXPECT_TRUE(fs::exists(dir_ / "again.svg"));
  EXPECT_GT(cv::imread((dir_ / "again.png").string()).cols, 300);
  WriteText(dir_ / "broken.json", R"({"format": "roomslam-map/1", "rooms": [{"id": 0}], "objects": []})");
  const Outcome broken = RunRoomslam("floorplan " + (dir_ / "broken.json").string() + " -o " + (dir_ / "b.png").string());
  EXPECT_EQ(broken.status, 2);
  EXPECT_TRUE(Contains(broken, "rooms[0].corridor") || Contains(broken, "rooms[0].walls")) << broken.output;
  EXPECT_FALSE(fs::exists(dir_ / "b.png"));
}

TEST_F(CliSequence, BenchComparesTheBaselinesInOneRun) {
  const Outcome bench = RunRoomslam("bench " + seq_.string());
  ASSERT_EQ(bench.status, 0) << bench.output;
  for (const char* row : {"| odometry alone |", "| RoomSLAM, per-room graphs |", "| same front-end, one global graph |"}) {
    EXPECT_TRUE(Contains(bench, row)) << bench.output;
  }
  // Where the RoomSLAM run's time went, and against the sequence's own frame period.
  EXPECT_TRUE(Contains(bench, "| decode (reader threads) | waited for decode | front-end | back-end |")) << bench.output;
  EXPECT_TRUE(Contains(bench, "times real time")) << bench.output;
  EXPECT_EQ(RunRoomslam("bench " + seq_.string() + " --rooms 5,x").status, 2);
  // Scaling over generated floors: the smaller floor's runs repeated until they cover the larger
  // floor's frames.
  const Outcome scaling = RunRoomslam("bench " + seq_.string() + " --rooms 1,2");
  ASSERT_EQ(scaling.status, 0) << scaling.output;
  EXPECT_TRUE(Contains(scaling, "| rooms | frames | per-room runs |")) << scaling.output;
  EXPECT_TRUE(Contains(scaling, "Per-room back-end per frame at 2 rooms / at 1 rooms")) << scaling.output;
  EXPECT_TRUE(Contains(scaling, "MB a room")) << scaling.output;
  const std::size_t one_room = scaling.output.find("\n| 1 | ");
  ASSERT_NE(one_room, std::string::npos) << scaling.output;
  int frames = 0, runs = 0;
  ASSERT_EQ(std::sscanf(scaling.output.c_str() + one_room, "\n| 1 | %d | %d |", &frames, &runs), 2);
  EXPECT_GT(runs, 1) << "the 1-room floor is shorter than the 2-room floor: " << scaling.output;
  const Outcome unknown = RunRoomslam("bench --world nosuch");
  EXPECT_EQ(unknown.status, 2);
  EXPECT_TRUE(Contains(unknown, "no bundled world 'nosuch'")) << unknown.output;
  // A sequence that is not there is an input error of the bench itself, and its temporary folder goes.
  const fs::path missing = dir_ / "no_such_sequence";
  const Outcome absent = RunRoomslam("bench " + missing.string());
  EXPECT_EQ(absent.status, 2) << absent.output;
  EXPECT_TRUE(Contains(absent, missing.string())) << absent.output;
}

// Frames read ahead in threads or each in turn: the same outputs, byte for byte; the stages of
// the run on request.
TEST_F(CliSequence, ReadingAheadChangesNoOutput) {
  const Outcome sequential = RunRoomslam("run " + seq_.string() + " -o " + (dir_ / "a").string() + " --read-ahead 0");
  ASSERT_EQ(sequential.status, 0) << sequential.output;
  const Outcome ahead = RunRoomslam("run " + seq_.string() + " -o " + (dir_ / "b").string() +
                                    " --read-ahead 3 --read-threads 3 --profile-stages");
  ASSERT_EQ(ahead.status, 0) << ahead.output;
  for (const char* file : {"trajectory.txt", "map.json", "floorplan.svg"}) {
    EXPECT_EQ(testing::ReadText(dir_ / "a" / file), testing::ReadText(dir_ / "b" / file)) << file;
  }
  // stats.csv differs only in the times.
  const auto without_times = [](const std::string& csv) {
    std::string kept;
    std::stringstream lines(csv);
    for (std::string line; std::getline(lines, line);) kept += line.substr(0, line.rfind(',', line.rfind(',') - 1)) + "\n";
    return kept;
  };
  EXPECT_EQ(without_times(testing::ReadText(dir_ / "a" / "stats.csv")), without_times(testing::ReadText(dir_ / "b" / "stats.csv")));
  for (const char* row : {"decode (reader threads)", "waited for decode", "front-end", "back-end", "whole frame", "frames per second"}) {
    EXPECT_TRUE(Contains(ahead, row)) << row << "\n" << ahead.output;
  }
  EXPECT_FALSE(Contains(sequential, "whole frame")) << "stages only when asked";
  for (const char* bad : {" --read-ahead -1", " --read-ahead 65", " --read-threads 0"}) {
    const Outcome o = RunRoomslam("run " + seq_.string() + " -o " + (dir_ / "c").string() + bad);
    EXPECT_EQ(o.status, 2) << bad << "\n" << o.output;
    EXPECT_TRUE(Contains(o, std::string(bad).substr(1, std::string(bad).find(' ', 1) - 1))) << o.output;
    EXPECT_FALSE(fs::exists(dir_ / "c")) << bad;
  }
}

TEST_F(CliSequence, BadDepthImageFailsWithStatusTwoAndWritesNoOutput) {
  const std::string depth_line = testing::ReadText(seq_ / "depth.txt");
  // The fifth frame's depth image becomes an 8-bit PNG.
  const auto frames = ReadTumTrajectory(seq_ / "groundtruth.txt");
  char name[64];
  std::snprintf(name, sizeof(name), "depth/%.6f.png", frames[4].timestamp);
  cv::imwrite((seq_ / name).string(), cv::Mat(72, 96, CV_8UC3, cv::Scalar(1, 2, 3)));
  const Outcome run = RunRoomslam("run " + seq_.string() + " -o " + out_.string());
  EXPECT_EQ(run.status, 2) << run.output;
  EXPECT_TRUE(Contains(run, name)) << run.output;
  EXPECT_TRUE(Contains(run, "16-bit")) << run.output;
  if (fs::exists(out_)) {
    for (const auto& entry : fs::directory_iterator(out_)) ADD_FAILURE() << "left " << entry.path();
  }
}

TEST_F(CliSequence, UnsortedRgbTxtFailsWithTheLine) {
  std::string rgb = testing::ReadText(seq_ / "rgb.txt");
  rgb += "0.000000 rgb/0.000000.png\n";
  WriteText(seq_ / "rgb.txt", rgb);
  const Outcome run = RunRoomslam("run " + seq_.string() + " -o " + out_.string());
  EXPECT_EQ(run.status, 2);
  EXPECT_TRUE(Contains(run, "rgb.txt:")) << run.output;
  EXPECT_FALSE(fs::exists(out_ / "trajectory.txt"));
}

TEST_F(CliSequence, MissingSequenceFolder) {
  const Outcome run = RunRoomslam("run " + (dir_ / "nothing").string() + " -o " + out_.string());
  EXPECT_EQ(run.status, 2);
  EXPECT_TRUE(Contains(run, "no such sequence folder")) << run.output;
}

TEST_F(CliSequence, EvalRejectsAMalformedTrajectory) {
  WriteText(dir_ / "est.txt", "1.0 0 0 0 0 0 0 1\n2.0 0 0\n");
  const Outcome eval = RunRoomslam("eval --gt " + (seq_ / "groundtruth.txt").string() + " --est " +
                           (dir_ / "est.txt").string());
  EXPECT_EQ(eval.status, 2);
  EXPECT_TRUE(Contains(eval, "est.txt:2: expected 8 fields")) << eval.output;
}

}  // namespace
}  // namespace roomslam
