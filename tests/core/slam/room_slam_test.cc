#include "core/slam/room_slam.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "core/common/assets.h"
#include "core/frontend/object_detector.h"
#include "core/pipeline/run.h"
#include "core/sim/simulator.h"
#include "core/slam/room_graph.h"
#include "core/slam/slam_map.h"
#include "tests/sim_util.h"
#include "tests/test_util.h"

namespace roomslam {
namespace {

// RoomSlam on its own, frame by frame, on a small run of the bundled four-room suite: every
// room is entered, left and entered again. What each step reports is checked against the map.
class RoomSlamTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new testing::TempDir;
    testing::SimulateBundledWorld("suite", *dir_ / "seq", 160, 120, 5.0);
    sequence_ = new Sequence(Sequence::Open(*dir_ / "seq", {}));
    const SlamOptions options;
    slam_ = new RoomSlam(options, sequence_->sensor(), MakeObjectDetector(options.detector, *sequence_));
    RunEstimator(*sequence_, slam_, [](const FrameRecord& record, const FrameInput&, const Estimator&) {
      const RoomSlamStepInfo& step = slam_->last_step();
      steps_->push_back({record.frame, record.room, step});
      EXPECT_EQ(record.room, slam_->current_room()) << record.frame;
    });
  }
  static void TearDownTestSuite() {
    delete slam_;
    delete sequence_;
    delete dir_;
    delete steps_;
  }

  struct Step {
    int frame = 0, room = -1;
    RoomSlamStepInfo info;
  };
  static inline testing::TempDir* dir_ = nullptr;
  static inline Sequence* sequence_ = nullptr;
  static inline RoomSlam* slam_ = nullptr;
  static inline std::vector<Step>* steps_ = new std::vector<Step>;
};

TEST_F(RoomSlamTest, CreatesARoomForEachNewRoomAndEntersKnownOnes) {
  std::map<std::string, int> events;
  std::set<int> rooms_seen;
  std::vector<int> room_order;  // the rooms in the order the robot is in them
  for (std::size_t i = 0; i < steps_->size(); ++i) {
    const Step& s = (*steps_)[i];
    ++events[s.info.room_event];
    rooms_seen.insert(s.room);
    if (room_order.empty() || room_order.back() != s.room) room_order.push_back(s.room);
    if (i > 0 && s.room != (*steps_)[i - 1].room) {
      // A room change is always a creation, an entry or a merge, and starts a graph pose.
      EXPECT_TRUE(s.info.room_event == "created" || s.info.room_event == "entered" || s.info.room_event == "merged")
          << "frame " << s.frame << ": '" << s.info.room_event << "'";
      EXPECT_GE(s.info.keyframe, 0) << s.frame;
    }
  }
  const SlamMap& map = slam_->map();
  EXPECT_EQ(events["created"], static_cast<int>(map.rooms.size()));  // the first room too
  EXPECT_EQ(map.rooms.size(), 4u);
  // The path goes round the four rooms and back into the first: four rooms created, then the
  // first one entered again, not created twice.
  EXPECT_EQ(room_order, (std::vector<int>{0, 1, 2, 3, 0}));
  EXPECT_EQ(events["entered"], 1);
  EXPECT_EQ(rooms_seen.size(), map.rooms.size());
  int visits = 0;
  for (const Room& room : map.rooms) visits += room.visits;
  EXPECT_EQ(visits, events["created"] + events["entered"] + events["merged"]);
}

TEST_F(RoomSlamTest, ReenteringAKnownRoomClosesALoop) {
  int loops = 0, entries_before_first_loop = 0;
  for (const Step& s : *steps_) {
    loops += s.info.loop_closed;
    if (loops == 0 && s.info.room_event == "entered") ++entries_before_first_loop;
    if (s.info.loop_closed) {
      EXPECT_TRUE(s.info.optimised) << s.frame;
    }
  }
  EXPECT_GE(loops, 1);
  EXPECT_GE(entries_before_first_loop, 1);  // a loop needs a room seen before
  const MapSnapshot snapshot = slam_->Snapshot();
  EXPECT_EQ(snapshot.loop_closures.size(), static_cast<std::size_t>(loops));
  // Each was checked: the re-observed landmarks' measurements within their chi-square bound.
  for (const LoopClosureSnapshot& l : snapshot.loop_closures) {
    EXPECT_GT(l.dof, 0) << l.frame;
    EXPECT_LE(l.chi2, l.bound) << l.frame;
    EXPECT_NEAR(l.bound, ChiSquareQuantile(0.999, l.dof), 1e-9);
  }
  EXPECT_TRUE(snapshot.rejected_loops.empty());
}

TEST(ChiSquareQuantile, MatchesTables) {
  EXPECT_NEAR(ChiSquareQuantile(0.95, 2), 5.991, 1e-3);
  EXPECT_NEAR(ChiSquareQuantile(0.999, 2), 13.816, 1e-3);
  EXPECT_NEAR(ChiSquareQuantile(0.999, 6), 22.458, 1e-3);
  EXPECT_NEAR(ChiSquareQuantile(0.5, 10), 9.342, 1e-3);
}

TEST_F(RoomSlamTest, ALeftRoomsVisitRetiresIntoLandmarkPriors) {
  const SlamMap& map = slam_->map();
  const int current = slam_->current_room();
  int retired_rooms = 0;
  int live_rooms = 0;
  for (const Room& room : map.rooms) {
    if (room.id == current || room.merged_into >= 0) continue;
    ++live_rooms;
    // Every graph pose of a room the robot has left is retired, and what it measured lives on
    // in its landmarks' priors.
    EXPECT_EQ(room.active_from, room.keyframes.size()) << "room " << room.id;
    retired_rooms += room.active_from > 0;
    for (const int k : room.keyframes) {
      const Keyframe& kf = map.keyframes[k];
      EXPECT_TRUE(kf.retired) << k;
      for (const WallObservation& o : kf.walls) EXPECT_GT(map.walls[o.wall].prior_information.trace(), 0.0);
      for (const ObjectObservation& o : kf.objects) EXPECT_GT(map.objects[o.object].prior_information.trace(), 0.0);
    }
  }
  EXPECT_GE(live_rooms, 3);
  EXPECT_EQ(retired_rooms, live_rooms);
  // The current room's graph holds its current visit only.
  const Room& room = map.rooms[current];
  EXPECT_LT(room.active_from, room.keyframes.size());
  for (std::size_t i = room.active_from; i < room.keyframes.size(); ++i) {
    EXPECT_FALSE(map.keyframes[room.keyframes[i]].retired);
  }
}

TEST_F(RoomSlamTest, EveryGraphPoseHasItsFramesRoom) {
  const SlamMap& map = slam_->map();
  std::map<int, int> room_of_frame;
  for (const Step& s : *steps_) room_of_frame[s.frame] = s.room;
  for (const Keyframe& kf : map.keyframes) {
    if (map.rooms[room_of_frame.at(kf.frame)].merged_into < 0) {
      EXPECT_EQ(kf.room, room_of_frame.at(kf.frame)) << "keyframe " << kf.id;
    }
    for (const WallObservation& o : kf.walls) EXPECT_TRUE(map.walls[o.wall].real);
  }
}

}  // namespace
}  // namespace roomslam
