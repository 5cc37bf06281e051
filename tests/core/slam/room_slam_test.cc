#include "core/slam/room_slam.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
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

// The viewer's inspector: each landmark's observers as frames, and its marginal covariance,
// from the current room's graph for that room's landmarks, else from the prior its room's last
// visit left; the robot's newest graph pose's marginal.
TEST_F(RoomSlamTest, TheInspectorGivesEachLandmarksObserversAndMarginal) {
  const SlamMap& map = slam_->map();
  const int current = slam_->current_room();
  auto positive_and_small = [](const Eigen::Matrix2d& c, double max_sd) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(c);
    return eigen.eigenvalues().minCoeff() > 0.0 && std::sqrt(eigen.eigenvalues().maxCoeff()) < max_sd;
  };
  int from_graph = 0, from_prior = 0, below_prior = 0;
  std::vector<double> largest_sd;
  for (const Object& object : map.objects) {
    if (!map.Confirmed(object)) continue;
    const LandmarkDetail detail = slam_->InspectObject(object.id);
    ASSERT_TRUE(detail.found);
    EXPECT_EQ(detail.observations, object.observations);
    ASSERT_EQ(detail.frames.size(), object.observers.size());
    EXPECT_TRUE(std::is_sorted(detail.frames.begin(), detail.frames.end())) << object.id;
    for (std::size_t i = 0; i < detail.frames.size(); ++i) {
      EXPECT_EQ(detail.frames[i], map.keyframes[object.observers[i]].frame);
    }
    ASSERT_TRUE(detail.covariance) << "object " << object.id;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(*detail.covariance);
    EXPECT_GT(eigen.eigenvalues().minCoeff(), 0.0) << "object " << object.id;
    largest_sd.push_back(std::sqrt(eigen.eigenvalues().maxCoeff()));
    if (detail.covariance_source == "the current room's graph") {
      EXPECT_EQ(object.room, current);
      ++from_graph;
      // The graph holds the object's prior and more: its marginal is no larger than the prior's.
      if (object.prior_information.determinant() > 1e-12) {
        const Eigen::Matrix2d gain = object.prior_information.inverse() - *detail.covariance;
        EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(gain).eigenvalues().minCoeff(), -1e-9) << object.id;
        ++below_prior;
      }
    } else {
      EXPECT_EQ(detail.covariance_source, "its room's last visit (prior)");
      EXPECT_NE(object.room, current);
      EXPECT_LT((*detail.covariance - object.prior_information.inverse()).norm(), 1e-12);
      ++from_prior;
    }
  }
  EXPECT_GT(from_graph, 0);
  EXPECT_GT(from_prior, 0);
  EXPECT_GT(below_prior, 0);
  // Most objects are placed to within a few decimetres; one measured from few graph poses can
  // have metres (here a dining table measured from 3: 2.9 m along its worse axis). At 160x120
  // many boxes end near the image's border, where a box may be cut and the object's middle along
  // the face it shows is unsure (objects.border_box_fraction): 0.43 m for the middle one, under
  // 0.3 m before that was modelled.
  std::sort(largest_sd.begin(), largest_sd.end());
  EXPECT_LT(largest_sd[largest_sd.size() / 2], 0.5);
  int walls = 0;
  for (const int w : map.rooms[current].walls) {
    if (!map.walls[w].real) continue;
    const LandmarkDetail detail = slam_->InspectWall(w);
    ASSERT_TRUE(detail.found);
    EXPECT_EQ(detail.frames.size(), map.walls[w].observers.size());
    ASSERT_TRUE(detail.covariance) << "wall " << w;
    EXPECT_EQ(detail.covariance_source, "the current room's graph");
    EXPECT_TRUE(positive_and_small(*detail.covariance, 0.2)) << "wall " << w << "\n" << *detail.covariance;
    ++walls;
  }
  EXPECT_GE(walls, 2);
  const auto robot = slam_->RobotCovariance();
  ASSERT_TRUE(robot);
  EXPECT_TRUE(positive_and_small(robot->topLeftCorner<2, 2>(), 1.0)) << *robot;
  EXPECT_GT((*robot)(2, 2), 0.0);
  EXPECT_FALSE(slam_->InspectObject(-1).found);
  EXPECT_FALSE(slam_->InspectWall(static_cast<int>(map.walls.size())).found);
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
