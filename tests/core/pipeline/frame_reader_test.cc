#include "core/pipeline/frame_reader.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "core/common/error.h"
#include "core/frontend/object_detector.h"
#include "core/pipeline/run.h"
#include "core/slam/room_slam.h"
#include "tests/sim_util.h"
#include "tests/test_util.h"

namespace roomslam {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

class FrameReaderTest : public ::testing::Test {
 protected:
  void SetUp() override { testing::SimulateBoxWorld(folder_, 64, 48, 10.0); }

  TempDir dir_;
  fs::path folder_ = dir_ / "seq";
};

// Read ahead in any number of threads, the frames come out in order, each as reading it
// directly gives it.
TEST_F(FrameReaderTest, FramesComeInOrderAsTheSequenceReadsThem) {
  const Sequence sequence = Sequence::Open(folder_, {});
  ASSERT_GE(sequence.frames().size(), 20u);
  for (const auto& [capacity, threads] : std::vector<std::pair<int, int>>{{0, 1}, {1, 1}, {4, 1}, {4, 2}, {3, 3}, {2, 5}}) {
    SCOPED_TRACE("capacity " + std::to_string(capacity) + ", threads " + std::to_string(threads));
    FrameReader reader(sequence, static_cast<std::size_t>(capacity), threads);
    std::size_t count = 0;
    while (const DecodedFrame* decoded = reader.Next()) {
      const SequenceFrame& frame = sequence.frames()[count];
      ASSERT_EQ(decoded->frame, &frame);
      EXPECT_EQ(decoded->depth.pixels, sequence.ReadDepth(frame).pixels);
      EXPECT_EQ(decoded->color.rgb, sequence.ReadColor(frame).rgb);
      EXPECT_GE(decoded->decode_ms, 0.0);
      ++count;
    }
    EXPECT_EQ(count, sequence.frames().size());
    EXPECT_EQ(reader.Next(), nullptr);
  }
}

// A bad image stops the frames at its own: the ones before it come out, then its error, as when
// each frame is read in turn.
TEST_F(FrameReaderTest, ABadImageThrowsAtItsFrame) {
  const Sequence sequence = Sequence::Open(folder_, {});
  const std::size_t bad = 9;
  const SequenceFrame& frame = sequence.frames()[bad];
  cv::imwrite(frame.depth_path.string(), cv::Mat(48, 64, CV_8UC1, cv::Scalar(7)));
  for (const int threads : {1, 2}) {
    FrameReader reader(sequence, 4, threads);
    for (std::size_t i = 0; i < bad; ++i) {
      const DecodedFrame* decoded = reader.Next();
      ASSERT_NE(decoded, nullptr);
      EXPECT_EQ(decoded->frame->index, static_cast<int>(i));
    }
    try {
      reader.Next();
      FAIL() << "no error at the bad frame";
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find(frame.depth_path.filename().string()), std::string::npos) << error.what();
    }
  }
}

// A reader left before its last frame (an interrupted run) stops its workers, which may be
// waiting for room in the ring or decoding.
TEST_F(FrameReaderTest, LeavingEarlyStopsTheWorkers) {
  const Sequence sequence = Sequence::Open(folder_, {});
  for (const int taken : {0, 1, 5}) {
    FrameReader reader(sequence, 2, 2);
    for (int i = 0; i < taken; ++i) ASSERT_NE(reader.Next(), nullptr);
  }  // the destructor joins: a hang here is the failure
}

// The run's results do not depend on how the frames were read.
TEST_F(FrameReaderTest, ARunReadAheadGivesTheSequentialRunsResults) {
  const Sequence sequence = Sequence::Open(folder_, {});
  std::vector<RunResult> results;
  for (const RunOptions options : {RunOptions{0, 1}, RunOptions{4, 2}}) {
    RoomSlam slam(SlamOptions{}, sequence.sensor(), MakeObjectDetector(DetectorOptions{}, sequence));
    results.push_back(RunEstimator(sequence, &slam, {}, options));
  }
  ASSERT_EQ(results[0].frames.size(), results[1].frames.size());
  for (std::size_t i = 0; i < results[0].frames.size(); ++i) {
    const FrameRecord &a = results[0].frames[i], &b = results[1].frames[i];
    EXPECT_EQ(a.pose.x(), b.pose.x());
    EXPECT_EQ(a.pose.y(), b.pose.y());
    EXPECT_EQ(a.pose.theta(), b.pose.theta());
    EXPECT_EQ(a.room, b.room);
    EXPECT_EQ(a.nodes, b.nodes);
  }
  EXPECT_EQ(results[0].map.rooms.size(), results[1].map.rooms.size());
  EXPECT_EQ(results[0].map.objects.size(), results[1].map.objects.size());
}

// Run after run, one sequence makes one map, to the last digit, however the heap was left: the
// marginal covariances that retired visits leave as priors once depended on where the parameter
// blocks happened to lie (Ceres orders a covariance computation's blocks by address), and a run
// reading ahead in threads wrote a map.json differing in its last digits from one run to the next.
TEST(RunRepeatability, TwoRunsOfOneSequenceMakeTheSameMapToTheLastDigit) {
  TempDir dir;
  const fs::path folder = dir / "hall";
  testing::SimulateBundledWorld("hall", folder, 160, 120, 5.0);
  const Sequence sequence = Sequence::Open(folder, {});
  std::vector<MapSnapshot> maps;
  for (int run = 0; run < 3; ++run) {
    // What the run before freed, in a shuffled order: where the next allocations land.
    std::vector<std::vector<double>> holes;
    for (int i = 0; i < 2000; ++i) holes.emplace_back(2 + (i * 7919) % 11);
    for (std::size_t i = 0; i < holes.size(); i += 1 + run) std::vector<double>().swap(holes[(i * 104729) % holes.size()]);
    RoomSlam slam(SlamOptions{}, sequence.sensor(), MakeObjectDetector(DetectorOptions{}, sequence));
    maps.push_back(RunEstimator(sequence, &slam, {}, RunOptions{4, 2}).map);
  }
  ASSERT_GE(maps[0].rooms.size(), 2u) << "rooms retired, and their marginals taken";
  for (int run = 1; run < 3; ++run) {
    const MapSnapshot &a = maps[0], &b = maps[static_cast<std::size_t>(run)];
    ASSERT_EQ(a.objects.size(), b.objects.size());
    for (std::size_t i = 0; i < a.objects.size(); ++i) {
      EXPECT_EQ(a.objects[i].position.x(), b.objects[i].position.x()) << "run " << run << ", object " << i;
      EXPECT_EQ(a.objects[i].position.y(), b.objects[i].position.y()) << "run " << run << ", object " << i;
    }
    ASSERT_EQ(a.rooms.size(), b.rooms.size());
    for (std::size_t r = 0; r < a.rooms.size(); ++r) {
      for (std::size_t k = 0; k < a.rooms[r].polygon.size(); ++k) {
        EXPECT_EQ(a.rooms[r].polygon[k].x(), b.rooms[r].polygon[k].x()) << "run " << run << ", room " << r;
        EXPECT_EQ(a.rooms[r].polygon[k].y(), b.rooms[r].polygon[k].y()) << "run " << run << ", room " << r;
      }
    }
  }
}

}  // namespace
}  // namespace roomslam
