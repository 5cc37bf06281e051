#include <gtest/gtest.h>

#include "core/common/error.h"
#include "core/io/detections_file.h"
#include "core/io/sequence.h"
#include "core/io/tum_trajectory.h"
#include "tests/test_util.h"

namespace roomslam {
namespace {

using testing::TempDir;
using testing::WriteText;

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(TumTrajectory, RoundTripsPoses) {
  TempDir dir;
  std::vector<StampedPose> poses = {{1.5, ToIsometry(Pose2(1, 2, 0.3))},
                                    {1.6, ToIsometry(Pose2(-1, 0.5, -2.0))}};
  WriteTumTrajectory(dir / "t.txt", poses, {"a comment"});
  const auto read = ReadTumTrajectory(dir / "t.txt");
  ASSERT_EQ(read.size(), 2u);
  EXPECT_DOUBLE_EQ(read[1].timestamp, 1.6);
  EXPECT_TRUE(read[1].pose.isApprox(poses[1].pose, 1e-6));
  EXPECT_NEAR(ToPose2(read[0].pose).theta(), 0.3, 1e-8);
}

TEST(TumTrajectory, ReportsTheLineOfBadInput) {
  TempDir dir;
  WriteText(dir / "a.txt", "# c\n1 0 0 0 0 0 0 1\n2 0 0 0 0 0 0\n");
  EXPECT_NE(ErrorOf([&] { ReadTumTrajectory(dir / "a.txt"); }).find("a.txt:3: expected 8 fields"),
            std::string::npos);
  WriteText(dir / "b.txt", "1 0 0 0 0 0 0 1\n2 nan 0 0 0 0 0 1\n");
  EXPECT_NE(ErrorOf([&] { ReadTumTrajectory(dir / "b.txt"); }).find("b.txt:2: expected a finite number for the tx"),
            std::string::npos);
  WriteText(dir / "c.txt", "2 0 0 0 0 0 0 1\n1 0 0 0 0 0 0 1\n");
  EXPECT_NE(ErrorOf([&] { ReadTumTrajectory(dir / "c.txt"); }).find("c.txt:2: timestamps must increase"),
            std::string::npos);
  WriteText(dir / "d.txt", "1 0 0 0 0 0 0 0\n");
  EXPECT_NE(ErrorOf([&] { ReadTumTrajectory(dir / "d.txt"); }).find("quaternion is zero"),
            std::string::npos);
}

TEST(StataGroundTruth, ReadsMicrosecondsAndPlanarPosesAndIsFoundByItsCommas) {
  TempDir dir;
  WriteText(dir / "run.gt.laser.poses", "t_us,x,y,theta\n1311868164500000,1.5,-2.0,0.5\n1311868164600000, 1.6,-2.0,0.75\n");
  bool base = false;
  const auto poses = ReadGroundTruthFile(dir / "run.gt.laser.poses", &base);
  EXPECT_TRUE(base);
  ASSERT_EQ(poses.size(), 2u);
  EXPECT_DOUBLE_EQ(poses[0].timestamp, 1311868164.5);
  EXPECT_NEAR(poses[1].timestamp - poses[0].timestamp, 0.1, 1e-6);
  EXPECT_DOUBLE_EQ(poses[1].pose.translation().x(), 1.6);
  EXPECT_NEAR(ToPose2(poses[1].pose).theta(), 0.75, 1e-12);

  WriteText(dir / "tum.txt", "# ground truth\n1.0 1 2 3 0 0 0 1\n");
  EXPECT_EQ(ReadGroundTruthFile(dir / "tum.txt", &base).size(), 1u);
  EXPECT_FALSE(base);

  WriteText(dir / "bad.poses", "1311868164500000,1.5,-2.0\n");
  try {
    ReadGroundTruthFile(dir / "bad.poses");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.poses:1"), std::string::npos) << e.what();
  }
}

TEST(Detections, ParsesUnderscoresAsSpacesAndChecksBoxes) {
  TempDir dir;
  WriteText(dir / "d.txt", "# t c s x y x y\n1.0 dining_table 0.9 10 20 110 80\n");
  const auto d = ReadDetectionsFile(dir / "d.txt");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].detection.class_name, "dining table");
  EXPECT_DOUBLE_EQ(d[0].detection.x_max, 110);
  EXPECT_EQ(FormatDetectionLine(d[0]), "1.000000 dining_table 0.900 10.0 20.0 110.0 80.0\n");
  WriteText(dir / "bad.txt", "1.0 chair 0.9 50 20 10 80\n");
  EXPECT_NE(ErrorOf([&] { ReadDetectionsFile(dir / "bad.txt"); }).find("bad.txt:1: the box"),
            std::string::npos);
  WriteText(dir / "score.txt", "1.0 chair 1.5 5 5 10 10\n");
  EXPECT_NE(ErrorOf([&] { ReadDetectionsFile(dir / "score.txt"); }).find("score"), std::string::npos);
}

TEST(ImageIndex, RejectsUnsortedAndUnparsableLines) {
  TempDir dir;
  WriteText(dir / "rgb.txt", "# color\n1.0 rgb/1.png\n0.5 rgb/0.png\n");
  EXPECT_NE(ErrorOf([&] { ReadImageIndex(dir / "rgb.txt"); }).find("rgb.txt:3: timestamps must increase"),
            std::string::npos);
  WriteText(dir / "rgb2.txt", "1.0 rgb/1.png\nabc rgb/2.png\n");
  EXPECT_NE(ErrorOf([&] { ReadImageIndex(dir / "rgb2.txt"); }).find("rgb2.txt:2: expected a finite number for the timestamp"),
            std::string::npos);
  WriteText(dir / "rgb3.txt", "1.0\n");
  EXPECT_NE(ErrorOf([&] { ReadImageIndex(dir / "rgb3.txt"); }).find("rgb3.txt:1: expected 2 fields"),
            std::string::npos);
}

TEST(TextTable, AcceptsAByteOrderMarkAndCrLfLineEnds) {
  TempDir dir;
  WriteText(dir / "rgb.txt", "\xEF\xBB\xBF# color images\r\n1.0 rgb/1.png\r\n2.0 rgb/2.png\r\n");
  const auto entries = ReadImageIndex(dir / "rgb.txt");
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[1].path, "rgb/2.png");
  EXPECT_EQ(entries[1].line, 3);
}

TEST(TextTable, ALineTooLongIsQuotedByItsStartOnly) {
  TempDir dir;
  WriteText(dir / "rgb.txt", "1.0 rgb/1.png\n2.0 " + std::string(10'000'000, 'a') + "\n");
  const std::string error = ErrorOf([&] { ReadImageIndex(dir / "rgb.txt"); });
  EXPECT_NE(error.find("rgb.txt:2: line longer than 4096 characters: '2.0 aaa"), std::string::npos) << error;
  EXPECT_LT(error.size(), 200u);
  WriteText(dir / "nul.txt", std::string("1.0 rgb/1.png\n2.0 a\0b\n", 23));
  EXPECT_NE(ErrorOf([&] { ReadImageIndex(dir / "nul.txt"); }).find("nul.txt:2: holds a NUL byte"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { ReadImageIndex(dir.path()); }).find("is a folder"), std::string::npos);
}

TEST(TextTable, NumbersMustBeFiniteAndInTheirRange) {
  TempDir dir;
  const auto error_of = [&](const std::string& line) {
    WriteText(dir / "odometry.txt", "0 0 0 0 0 0 0 1\n" + line + "\n");
    return ErrorOf([&] { ReadTumTrajectory(dir / "odometry.txt"); });
  };
  EXPECT_NE(error_of("1 1e308 0 0 0 0 0 1").find("odometry.txt:2: the tx (m) 1e308 is outside [-100000, 100000]"),
            std::string::npos);
  EXPECT_NE(error_of("1 0 1e999 0 0 0 0 1").find("odometry.txt:2: the ty (m) '1e999' is out of range"), std::string::npos)
      << error_of("1 0 1e999 0 0 0 0 1");
  EXPECT_NE(error_of("1 0 0 nan 0 0 0 1").find("expected a finite number for the tz"), std::string::npos);
  EXPECT_NE(error_of("1 0 0 0 0 0 0 -inf").find("expected a finite number for the qw"), std::string::npos);
  EXPECT_NE(error_of("1e12 0 0 0 0 0 0 1").find("the timestamp 1e12 is outside"), std::string::npos);
  EXPECT_NE(error_of("1 0 0 0 0 0 1e300 1").find("the qz 1e300 is outside"), std::string::npos);
  EXPECT_EQ(error_of("1 99999.5 -99999.5 0 0 0 0.7 0.7"), "");
  WriteText(dir / "d.txt", "1.0 chair 0.9 1e9 0 10 10\n");
  EXPECT_NE(ErrorOf([&] { ReadDetectionsFile(dir / "d.txt"); }).find("d.txt:1: the x_min 1e9 is outside"),
            std::string::npos);
}

TEST(ImageIndex, APathThatLeavesTheSequenceFolderIsRefused) {
  TempDir dir;
  for (const char* path : {"../../etc/passwd", "/etc/passwd", "rgb/../../x.png"}) {
    WriteText(dir / "rgb.txt", std::string("1.0 ") + path + "\n");
    EXPECT_NE(ErrorOf([&] { ReadImageIndex(dir / "rgb.txt"); }).find("rgb.txt:1: the image path"), std::string::npos)
        << path;
  }
  WriteText(dir / "rgb.txt", "1.0 rgb/../rgb/1.png\n2.0 ./2.png\n");
  EXPECT_EQ(ReadImageIndex(dir / "rgb.txt").size(), 2u);
}

TEST(AssociateTimestamps, PairsClosestFirstAndEachOnce) {
  // 1.00 could pair with 0.99 or 1.015; 1.01 is closest to 1.015 and takes it.
  const auto pairs = AssociateTimestamps({1.00, 1.01, 2.0}, {0.99, 1.015, 2.5}, 0.02);
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[0], std::make_pair(std::size_t{0}, std::size_t{0}));
  EXPECT_EQ(pairs[1], std::make_pair(std::size_t{1}, std::size_t{1}));
}

TEST(PoseAtTime, InterpolatesInsideGapsAndSnapsNearTheEnds) {
  const std::vector<StampedPose> trajectory = {{1.0, ToIsometry(Pose2(0, 0, 0))},
                                               {2.0, ToIsometry(Pose2(1, 0, 1.0))}};
  const auto mid = PoseAtTime(trajectory, 1.5, 0.02, 1.5);
  ASSERT_TRUE(mid);
  EXPECT_NEAR(ToPose2(*mid).x(), 0.5, 1e-12);
  EXPECT_NEAR(ToPose2(*mid).theta(), 0.5, 1e-9);
  EXPECT_FALSE(PoseAtTime(trajectory, 1.5, 0.02, 0.5));  // gap too long to interpolate
  EXPECT_TRUE(PoseAtTime(trajectory, 2.01, 0.02, 0.5));
  EXPECT_FALSE(PoseAtTime(trajectory, 2.05, 0.02, 0.5));
}

}  // namespace
}  // namespace roomslam
