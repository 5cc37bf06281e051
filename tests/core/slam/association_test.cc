#include "core/slam/data_association.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/common/object_class.h"
#include "core/slam/rooms.h"

namespace roomslam {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

// A 6 m x 4 m room around the origin: walls x = 3 (real), y = 2 (real), x = -3, y = -2 (virtual).
struct Fixture {
  SlamMap map;
  int room;
  Fixture() {
    const int e = map.AddWall({3.0, 0.0}, true);
    const int n = map.AddWall({2.0, M_PI / 2}, true);
    const int w = map.AddWall({3.0, M_PI}, false);
    const int s = map.AddWall({2.0, -M_PI / 2}, false);
    room = map.AddRoom({e, n, w, s});
  }
  WallMeasurement Seen(double rho, double theta) const {
    WallMeasurement m;
    m.line = {rho, theta};
    return m;
  }
};

const WallGates kGates{0.2, 25 * kDegree};
const double kCorner = 2.5 * kDegree;

TEST(WallAssociation, MatchesARealWallWithinBothGates) {
  Fixture f;
  const Pose2 robot(1.0, 0.0, 0.0);  // the east wall is 2 m ahead
  EXPECT_EQ(AssociateWall(f.map, f.map.rooms[f.room], robot, f.Seen(2.15, 0.1), kGates), 0);
  // Out of the rho gate there is no real match, and no virtual wall faces that way.
  EXPECT_FALSE(AssociateWall(f.map, f.map.rooms[f.room], robot, f.Seen(2.3, 0.0), kGates));
  // Out of the angle gate.
  EXPECT_FALSE(AssociateWall(f.map, f.map.rooms[f.room], robot, f.Seen(2.0, 30 * kDegree), kGates));
}

TEST(WallAssociation, AnglesAreComparedInTheRobotFrameAndWrapped) {
  Fixture f;
  // The robot faces west: the east wall is behind it, at theta = pi in its frame.
  const Pose2 robot(1.0, 0.0, M_PI);
  EXPECT_EQ(AssociateWall(f.map, f.map.rooms[f.room], robot, f.Seen(2.05, -M_PI + 0.05), kGates), 0);
}

TEST(WallAssociation, AVirtualWallMatchesByDirectionOnly) {
  Fixture f;
  const Pose2 robot(0.0, 0.0, 0.0);
  // A wall 4.5 m to the west: far from the virtual wall's made-up 3 m, but facing the same way.
  EXPECT_EQ(AssociateWall(f.map, f.map.rooms[f.room], robot, f.Seen(4.5, M_PI - 0.1), kGates), 2);
}

TEST(ObjectAssociation, MahalanobisWithTheRigidBodyCovariance) {
  Fixture f;
  Object chair;
  chair.id = 0;
  chair.class_name = "chair";
  chair.class_key = ObjectClassKey("chair");
  chair.position = {2.0, 1.0};
  chair.covariance = 0.01 * Eigen::Matrix2d::Identity();
  chair.room = f.room;
  f.map.objects.push_back(chair);
  f.map.rooms[f.room].objects.push_back(0);

  const Pose2 robot(0.0, 0.0, M_PI / 2);  // facing +y: the chair is at (1, -2) in robot frame
  ObjectMeasurement m;
  m.class_name = "chair";
  m.position = {1.2, -1.9};
  m.rigid_covariance = 0.2 * Eigen::Matrix2d::Identity();
  // Eq. (4)-(5) by hand: innovation (-0.2, -0.1), S = 0.01 I + 0.2 I.
  EXPECT_NEAR(SquaredMahalanobis(f.map.objects[0], robot, m), (0.04 + 0.01) / 0.21, 1e-9);
  EXPECT_EQ(AssociateObject(f.map, f.map.rooms[f.room], robot, m, 5.99), 0);

  m.class_name = "sofa";  // another class does not match, by the paper's rule
  EXPECT_FALSE(AssociateObject(f.map, f.map.rooms[f.room], robot, m, 5.99));
  m.class_name = "Chair";  // the same class spelt otherwise does
  EXPECT_EQ(AssociateObject(f.map, f.map.rooms[f.room], robot, m, 5.99), 0);
  m.position = {3.0, 0.5};  // 2 m off: beyond the chi-square gate
  EXPECT_FALSE(AssociateObject(f.map, f.map.rooms[f.room], robot, m, 5.99));
}

TEST(ObjectAssociation, TheSmallestDistanceWins) {
  Fixture f;
  for (int i = 0; i < 2; ++i) {
    Object o;
    o.id = i;
    o.class_name = "chair";
    o.class_key = ObjectClassKey("chair");
    o.position = {1.0 + i * 0.8, 0.0};
    o.room = f.room;
    f.map.objects.push_back(o);
    f.map.rooms[f.room].objects.push_back(i);
  }
  ObjectMeasurement m;
  m.class_name = "chair";
  m.position = {1.7, 0.0};
  m.rigid_covariance = Eigen::Matrix2d::Identity();
  EXPECT_EQ(AssociateObject(f.map, f.map.rooms[f.room], Pose2(), m, 5.99), 1);
}

// An object of `name` at `position` in the fixture's room.
int AddObject(Fixture* f, const std::string& name, const Eigen::Vector2d& position) {
  Object o;
  o.id = static_cast<int>(f->map.objects.size());
  o.VoteClass(name);
  o.position = position;
  o.covariance = 0.01 * Eigen::Matrix2d::Identity();
  o.room = f->room;
  f->map.objects.push_back(o);
  f->map.rooms[f->room].objects.push_back(o.id);
  return o.id;
}

TEST(ObjectAssociation, AnotherClassJoinsOnlyAnObjectStandingWhereItWasMeasured) {
  Fixture f;
  const int chair = AddObject(&f, "chair", {2.0, 0.0});
  ObjectMeasurement m;
  m.class_name = "sofa";
  m.rigid_covariance = 0.3 * Eigen::Matrix2d::Identity();  // a wide gate: 0.5 m off is inside it
  m.position = {2.2, 0.0};
  EXPECT_FALSE(AssociateObject(f.map, f.map.rooms[f.room], Pose2(), m, 5.99)) << "the paper's rule";
  EXPECT_EQ(AssociateObject(f.map, f.map.rooms[f.room], Pose2(), m, 5.99, 0.3), chair);
  m.position = {2.5, 0.0};  // in the gate, but 0.5 m from the chair: another object
  EXPECT_LT(SquaredMahalanobis(f.map.objects[chair], Pose2(), m), 5.99);
  EXPECT_FALSE(AssociateObject(f.map, f.map.rooms[f.room], Pose2(), m, 5.99, 0.3));
  // Its own class wins over a nearer object of another class.
  const int sofa = AddObject(&f, "sofa", {2.45, 0.0});
  m.position = {2.1, 0.0};
  EXPECT_EQ(AssociateObject(f.map, f.map.rooms[f.room], Pose2(), m, 5.99, 0.3), sofa);
}

TEST(ObjectAssociation, NoObjectFartherThanObjectMaxIsInTheGate) {
  Fixture f;
  const int chair = AddObject(&f, "chair", {2.0, 0.0});
  ObjectMeasurement m;
  m.class_name = "chair";
  m.width_m = 0.5;
  m.rigid_covariance = 0.8 * Eigen::Matrix2d::Identity();  // the paper's gate for a chair: 2.4 m
  m.position = {2.0, 1.9};  // the next chair across a table
  EXPECT_LT(SquaredMahalanobis(f.map.objects[chair], Pose2(), m), 5.99);
  EXPECT_EQ(AssociateObject(f.map, f.map.rooms[f.room], Pose2(), m, 5.99, 0.3), chair) << "the paper's gate";
  EXPECT_FALSE(AssociateObject(f.map, f.map.rooms[f.room], Pose2(), m, 5.99, 0.3, 1.5));
  EXPECT_FALSE(AssignObjects(f.map, f.map.rooms[f.room], Pose2(), {&m}, 5.99, 0.3, 1.5)[0].object);
  m.position = {2.0, 1.4};  // within it
  EXPECT_EQ(AssociateObject(f.map, f.map.rooms[f.room], Pose2(), m, 5.99, 0.3, 1.5), chair);
  // A box wider than that (a bed from its side) reaches as far as it is wide.
  m.position = {2.0, 1.9};
  m.width_m = 2.0;
  EXPECT_EQ(AssociateObject(f.map, f.map.rooms[f.room], Pose2(), m, 5.99, 0.3, 1.5), chair);
}

// A virtual side about to turn real takes a neighbouring room's real wall on the same line only
// where the measured stretch comes near what was seen of that wall.
TEST(SharedWall, ALineFarAlongAnotherRoomsWallIsNotThatWall) {
  SlamMap map;
  // The room to the north: x from 0 to 4, y from 2 to 6, its east wall x = 4 seen from y = 2.5 to 5.5.
  const int east = map.AddWall({4.0, 0.0}, true);
  map.walls[east].ExtendSeen({4.0, 2.5}, {4.0, 5.5});
  map.AddRoom({east, map.AddWall({6.0, M_PI / 2}, true), map.AddWall({0.0, M_PI}, true),
               map.AddWall({-2.0, -M_PI / 2}, true)});
  // The room the robot is in, to the south: its east side still virtual.
  const int room = map.AddRoom({map.AddWall({5.0, 0.0}, false), map.AddWall({0.0, M_PI / 2}, true),
                                map.AddWall({0.0, M_PI}, true), map.AddWall({4.0, -M_PI / 2}, true)});
  const Pose2 robot(1.0, -2.0, 0.0);
  // A line on x = 4 (3 m ahead) seen from y = -2.5 to -1.9: 4.4 m short of the seen part, a cupboard's face.
  WallMeasurement face;
  face.line = {3.0, 0.0};
  face.from = {3.0, -0.5};
  face.to = {3.0, 0.1};
  EXPECT_FALSE(SharedWall(map, room, robot, face, kGates, kCorner));
  // Seen from y = 0.5 to 1.5, 1 m short of the seen part (a doorway's width), it is that wall.
  WallMeasurement near = face;
  near.from = {3.0, 2.5};
  near.to = {3.0, 3.5};
  EXPECT_EQ(SharedWall(map, room, robot, near, kGates, kCorner), east);
  // Overlapping the seen part, too; a wall never seen is taken on the gates alone.
  near.from = {3.0, 3.0};
  near.to = {3.0, 5.0};
  EXPECT_EQ(SharedWall(map, room, robot, near, kGates, kCorner), east);
  map.walls[east].seen = false;
  EXPECT_EQ(SharedWall(map, room, robot, face, kGates, kCorner), east);
}

// The room to the north has an east wall leaning 5 degrees, from the corner (4, 2) up to y = 5.5;
// the robot's room to the south ends at x = 4. Its east wall, seen up to that corner, meets the
// leaning wall there: two walls, however close their lines come at the robot.
TEST(SharedWall, AWallMeetingTheMeasuredLineAtACornerIsNotThatWall) {
  auto leaning_map = [](double lean) {
    SlamMap map;
    const WallLine line{4.0 * std::cos(lean) - 2.0 * std::sin(lean), -lean};  // through (4, 2)
    const int east = map.AddWall(line, true);
    map.walls[east].ExtendSeen({4.0, 2.0}, {4.0 + 3.5 * std::tan(lean), 5.5});
    map.AddRoom({east, map.AddWall({6.0, M_PI / 2}, true), map.AddWall({0.0, M_PI}, true),
                 map.AddWall({-2.0, -M_PI / 2}, true)});
    map.AddRoom({map.AddWall({5.0, 0.0}, false), map.AddWall({2.0, M_PI / 2}, true), map.AddWall({0.0, M_PI}, true),
                 map.AddWall({2.0, -M_PI / 2}, true)});
    return map;
  };
  const int east = 0, room = 1;
  const Pose2 robot(1.0, 1.0, 0.0);
  WallMeasurement end;  // x = 4 from y = 0.8 to the corner
  end.line = {3.0, 0.0};
  end.from = {3.0, -0.2};
  end.to = {3.0, 1.0};
  SlamMap map = leaning_map(5.0 * kDegree);
  EXPECT_TRUE(
      MeetAtCorner(map.walls[east], WallInWorldFrame(end.line, robot), robot * end.from, robot * end.to, kCorner));
  EXPECT_FALSE(SharedWall(map, room, robot, end, kGates, kCorner));
  EXPECT_EQ(SharedWall(map, room, robot, end, kGates, M_PI / 2), east) << "the gates alone take it";
  // Measured along the leaning wall's seen part, the same line is that wall seen with 5 degrees
  // of heading error: the lines cross inside both seen stretches.
  WallMeasurement along = end;
  along.from = {3.0, 1.5};
  along.to = {3.0, 3.0};
  EXPECT_FALSE(MeetAtCorner(map.walls[east], WallInWorldFrame(along.line, robot), robot * along.from,
                            robot * along.to, kCorner));
  EXPECT_EQ(SharedWall(map, room, robot, along, kGates, kCorner), east);
  // A wall 1.5 degrees off, crossing at the corner, is one wall whose estimates drifted apart.
  map = leaning_map(1.5 * kDegree);
  EXPECT_EQ(SharedWall(map, room, robot, end, kGates, kCorner), east);
}

TEST(NearerFreeWall, ACupboardsFaceMeasuredAgainIsTheFaceNotTheWallBehindIt) {
  Fixture f;
  Room& room = f.map.rooms[f.room];
  f.map.walls[room.walls[0]].ExtendSeen({3.0, -2.0}, {3.0, 2.0});
  // A cupboard's face 0.55 m before the east wall, seen from y = -0.8 to 0.8: a real free wall.
  const int face = f.map.AddWall({2.45, 0.0}, true);
  f.map.walls[face].ExtendSeen({2.45, -0.8}, {2.45, 0.8});
  room.free_walls.push_back(face);
  const Pose2 robot(1.0, 0.0, 0.0);
  const WallGates reentry{1.0, 25 * kDegree};  // loop_closure.relocalise_rho_m
  WallMeasurement m = f.Seen(1.47, 0.02);
  m.from = {1.47, -0.5};
  m.to = {1.47, 0.5};
  // The wide gate lets the face reach the side; the free wall lies nearer and takes it.
  ASSERT_EQ(AssociateWall(f.map, room, robot, m, reentry), 0);
  EXPECT_EQ(NearerFreeWall(f.map, room, robot, m, room.walls[0], reentry), face);
  // The wall itself, beside the cupboard: nearer the side.
  WallMeasurement wall = f.Seen(2.0, 0.0);
  wall.from = {2.0, 0.9};
  wall.to = {2.0, 2.0};
  EXPECT_FALSE(NearerFreeWall(f.map, room, robot, wall, room.walls[0], reentry));
  // A line near the face's but mostly past the part of it that was seen is not the face.
  WallMeasurement past = m;
  past.from = {1.47, 0.4};
  past.to = {1.47, 2.0};
  EXPECT_FALSE(NearerFreeWall(f.map, room, robot, past, room.walls[0], reentry));
  // A free wall not yet confirmed takes nothing.
  f.map.walls[face].real = false;
  EXPECT_FALSE(NearerFreeWall(f.map, room, robot, m, room.walls[0], reentry));
}

// A measurement of `name` at `position` (robot frame) from a box `width` metres wide.
ObjectMeasurement Measured(const std::string& name, const Eigen::Vector2d& position, double width = 0.5) {
  ObjectMeasurement m;
  m.class_name = name;
  m.position = position;
  m.width_m = width;
  m.rigid_covariance = 0.6 * Eigen::Matrix2d::Identity();  // the paper's loose gate: about 1.9 m
  return m;
}

TEST(ObjectAssignment, TwoBoxesOfOneFrameNeverJoinOneObject) {
  Fixture f;
  // One chair mapped between two real ones 1.4 m apart: each measurement alone joins it.
  const int chair = AddObject(&f, "chair", {2.0, 0.0});
  const ObjectMeasurement left = Measured("chair", {2.0, -0.65}), right = Measured("chair", {2.0, 0.75});
  ASSERT_EQ(AssociateObject(f.map, f.map.rooms[f.room], Pose2(), left, 5.99, 0.3), chair);
  ASSERT_EQ(AssociateObject(f.map, f.map.rooms[f.room], Pose2(), right, 5.99, 0.3), chair);
  // Together, the nearer one joins it and the other is a new object.
  const auto assigned = AssignObjects(f.map, f.map.rooms[f.room], Pose2(), {&right, &left}, 5.99, 0.3);
  ASSERT_EQ(assigned.size(), 2u);
  EXPECT_FALSE(assigned[0].object);
  EXPECT_FALSE(assigned[0].duplicate);
  EXPECT_EQ(assigned[1].object, chair);
  // With a second chair mapped, each measurement takes its own.
  const int second = AddObject(&f, "chair", {2.0, 0.8});
  const auto both = AssignObjects(f.map, f.map.rooms[f.room], Pose2(), {&right, &left}, 5.99, 0.3);
  EXPECT_EQ(both[0].object, second);
  EXPECT_EQ(both[1].object, chair);
}

TEST(ObjectAssignment, TheCheapestPairGoesFirstWhateverTheOrder) {
  Fixture f;
  const int chair = AddObject(&f, "chair", {2.0, 0.0});
  const ObjectMeasurement a = Measured("chair", {2.0, 0.1}), b = Measured("chair", {2.0, -0.15});
  for (const bool a_first : {true, false}) {
    const auto assigned = AssignObjects(f.map, f.map.rooms[f.room], Pose2(),
                                        a_first ? std::vector{&a, &b} : std::vector{&b, &a}, 5.99, 0.3);
    const ObjectAssignment& of_a = assigned[a_first ? 0 : 1];
    const ObjectAssignment& of_b = assigned[a_first ? 1 : 0];
    EXPECT_EQ(of_a.object, chair) << "a is the nearer";
    EXPECT_FALSE(of_b.object);
    EXPECT_TRUE(of_b.duplicate) << "b, 0.25 m from a, measured the same chair";
  }
}

TEST(ObjectAssignment, ASecondBoxOnTheSameObjectIsDropped) {
  Fixture f;
  const int sink = AddObject(&f, "sink", {2.0, 0.0});
  // A small false box inside the sink's 0.9 m box, placed 0.4 m from the sink's measurement.
  const ObjectMeasurement whole = Measured("sink", {2.0, 0.0}, 0.9), part = Measured("sink", {2.0, 0.4}, 0.2);
  auto assigned = AssignObjects(f.map, f.map.rooms[f.room], Pose2(), {&part, &whole}, 5.99, 0.3);
  EXPECT_EQ(assigned[1].object, sink);
  EXPECT_TRUE(assigned[0].duplicate) << "within half the larger box's width of the measurement that took the sink";
  // Farther than that (and than cross_class_m), it is another object; without cross-class
  // association (the paper's rule) nothing is ever dropped.
  const ObjectMeasurement beside = Measured("sink", {2.0, 0.6}, 0.2);
  assigned = AssignObjects(f.map, f.map.rooms[f.room], Pose2(), {&beside, &whole}, 5.99, 0.3);
  EXPECT_FALSE(assigned[0].duplicate);
  EXPECT_FALSE(assigned[0].object);
  assigned = AssignObjects(f.map, f.map.rooms[f.room], Pose2(), {&part, &whole}, 5.99, 0.0);
  EXPECT_FALSE(assigned[0].duplicate);
  EXPECT_FALSE(assigned[0].object);
}

TEST(ObjectAssignment, ALoneMeasurementGetsWhatAssociateObjectGives) {
  Fixture f;
  AddObject(&f, "chair", {2.0, 0.0});
  AddObject(&f, "sofa", {2.2, 0.5});
  for (const auto& [name, position] : std::vector<std::pair<std::string, Eigen::Vector2d>>{
           {"chair", {2.1, 0.1}}, {"sofa", {2.1, 0.1}}, {"sofa", {2.1, 0.4}}, {"tvmonitor", {2.0, 0.0}},
           {"chair", {4.5, 0.0}}}) {
    const ObjectMeasurement m = Measured(name, position);
    const auto assigned = AssignObjects(f.map, f.map.rooms[f.room], Pose2(), {&m}, 5.99, 0.3);
    EXPECT_EQ(assigned[0].object, AssociateObject(f.map, f.map.rooms[f.room], Pose2(), m, 5.99, 0.3)) << name;
    EXPECT_FALSE(assigned[0].duplicate);
  }
}

TEST(ObjectClassVotes, TheMajorityOfTheMeasurementsNamesTheObject) {
  Object o;
  o.VoteClass("chair");
  EXPECT_EQ(o.class_name, "chair");
  o.VoteClass("sofa");  // a tie keeps the class it has
  EXPECT_EQ(o.class_name, "chair");
  o.VoteClass("Sofa");  // the same class spelt otherwise
  EXPECT_EQ(o.class_name, "sofa");
  EXPECT_EQ(o.class_key, ObjectClassKey("sofa"));
  ASSERT_EQ(o.class_votes.size(), 2u);
  o.VoteClass("chair");
  o.VoteClass("chair");
  EXPECT_EQ(o.class_name, "chair");
}

// Two objects found to be one: the object kept takes the other's measurements (information,
// votes, spread, views, observers) and the graph poses' observations of it; the other leaves.
TEST(ObjectMerge, TheObjectKeptTakesTheOthersMeasurementsAndObservations) {
  Fixture f;
  const int bench = AddObject(&f, "bench", {1.0, 0.0});
  const int chair = AddObject(&f, "chair", {1.2, 0.0});
  Object& b = f.map.objects[bench];
  Object& c = f.map.objects[chair];
  b.VoteClass("bench");  // three votes for bench, two for chair
  b.VoteClass("bench");
  c.VoteClass("chair");
  b.information = 100.0 * Eigen::Matrix2d::Identity();
  c.information = 100.0 * Eigen::Matrix2d::Identity();
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(0.9, 0), Eigen::Vector2d(1.1, 0)}) b.AddMeasured(p);
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(1.2, 0.1), Eigen::Vector2d(1.2, -0.1)}) c.AddMeasured(p);
  b.view_bins[3] = 2;
  c.view_bins[3] = 1;
  c.view_bins[9] = 1;
  for (int k = 0; k < 3; ++k) {
    Keyframe kf;
    kf.id = k;
    kf.room = f.room;
    f.map.keyframes.push_back(kf);
  }
  auto observe = [&](int k, int id) {
    f.map.keyframes[k].objects.push_back({id, {1.0, 0.0}, Eigen::Matrix2d::Identity(), 3});
    Object& o = f.map.objects[id];
    if (o.observers.empty() || o.observers.back() != k) ++o.observations;
    o.observers.push_back(k);
  };
  observe(0, bench);
  observe(2, bench);
  observe(1, chair);
  observe(2, chair);  // both seen from graph pose 2

  f.map.MergeObject(chair, bench);
  const Object& kept = f.map.objects[bench];
  EXPECT_EQ(kept.class_name, "bench");
  ASSERT_EQ(kept.class_votes.size(), 2u);
  EXPECT_EQ(kept.class_votes[1].second, 2) << "chair's votes";
  EXPECT_TRUE(kept.position.isApprox(Eigen::Vector2d(1.1, 0.0))) << "information-weighted";
  EXPECT_TRUE(kept.information.isApprox(200.0 * Eigen::Matrix2d::Identity()));
  EXPECT_EQ(kept.measured_count, 4);
  EXPECT_TRUE(kept.measured_mean.isApprox(Eigen::Vector2d(1.1, 0.0)));
  // Scatter about the pooled mean 1.1: x 0.04 + 0 + 0.01 + 0.01, y 0.01 + 0.01.
  EXPECT_NEAR(kept.measured_scatter(0, 0), 0.06, 1e-12);
  EXPECT_NEAR(kept.measured_scatter(1, 1), 0.02, 1e-12);
  EXPECT_EQ(kept.view_bins[3], 3);
  EXPECT_EQ(kept.view_bins[9], 1);
  EXPECT_EQ(kept.observers, (std::vector<int>{0, 1, 2, 2}));
  EXPECT_EQ(kept.observations, 3) << "graph poses 0, 1 and 2";
  for (const Keyframe& kf : f.map.keyframes) {
    for (const ObjectObservation& o : kf.objects) EXPECT_EQ(o.object, bench) << "graph pose " << kf.id;
  }
  const Object& gone = f.map.objects[chair];
  EXPECT_FALSE(f.map.Confirmed(gone));
  EXPECT_EQ(gone.observations, 0);
  EXPECT_EQ(f.map.rooms[f.room].objects, (std::vector<int>{bench}));
}

TEST(ObjectMerge, AnObjectMeasuredOnlyWhereABiggerOneWasNotIsThatOneUnderAnotherClass) {
  // A sofa measured from graph poses 0 to 11, its widest box 2 m; a "chair" 0.6 m from it,
  // measured from graph poses 12 and 13, where the detector called the sofa a chair.
  SlamMap map;
  for (int k = 0; k < 16; ++k) {
    Keyframe kf;
    kf.id = k;
    kf.detected = {k < 12 ? "sofa" : "chair"};
    map.keyframes.push_back(kf);
  }
  Object sofa, chair;
  sofa.class_key = "sofa";
  sofa.width_m = 2.0;
  for (int k = 0; k < 12; ++k) sofa.observers.push_back(k);
  sofa.observations = 12;
  chair.class_key = "chair";
  chair.position = {0.6, 0.0};
  chair.width_m = 0.9;
  chair.observers = {12, 13};
  chair.observations = 2;
  EXPECT_TRUE(ConfusedFor(map, chair, sofa, 0.25, 2));
  EXPECT_FALSE(ConfusedFor(map, sofa, chair, 0.25, 2)) << "the bigger one is not the smaller's";
  EXPECT_FALSE(ConfusedFor(map, chair, sofa, 0.0, 2)) << "off";
  EXPECT_FALSE(ConfusedFor(map, chair, sofa, 0.25, 3)) << "not yet confirmed, a candidate is not judged";
  // A chair beside the sofa is measured from the graph poses that measure the sofa (here one
  // whose box of the sofa was called a bench, and joined it across classes).
  map.keyframes[5].detected = {"bench", "chair"};
  Object beside = chair;
  beside.observers = {5, 13};
  EXPECT_FALSE(ConfusedFor(map, beside, sofa, 0.25, 2));
  // Or at least seen with it: the sofa's box was there, but not measured.
  map.keyframes[13].detected = {"chair", "sofa"};
  EXPECT_FALSE(ConfusedFor(map, chair, sofa, 0.25, 2));
  map.keyframes[13].detected = {"chair"};
  // Measured from more than a quarter of the sofa's graph poses, it is an object of its own.
  Object often = chair;
  often.observers = {12, 13, 14, 15};
  often.observations = 4;
  EXPECT_FALSE(ConfusedFor(map, often, sofa, 0.25, 2));
  // Farther from the sofa's centre than half its widest box, it stands beside it.
  Object away = chair;
  away.position = {1.1, 0.0};
  EXPECT_FALSE(ConfusedFor(map, away, sofa, 0.25, 2));
}

TEST(ObjectMerge, ADroppedObjectTakesItsObservationsOutOfTheGraph) {
  Fixture f;
  const int sofa = AddObject(&f, "sofa", {1.0, 0.0});
  const int chair = AddObject(&f, "chair", {1.6, 0.0});
  for (int k = 0; k < 2; ++k) {
    Keyframe kf;
    kf.id = k;
    kf.room = f.room;
    f.map.keyframes.push_back(kf);
  }
  f.map.keyframes[0].objects.push_back({sofa, {1.0, 0.0}, Eigen::Matrix2d::Identity(), 3});
  f.map.keyframes[1].objects.push_back({chair, {1.6, 0.0}, Eigen::Matrix2d::Identity(), 3});
  f.map.keyframes[1].objects.push_back({sofa, {1.0, 0.0}, Eigen::Matrix2d::Identity(), 3});
  f.map.objects[sofa].observers = {0, 1};
  f.map.objects[chair].observers = {1};
  const Object before = f.map.objects[sofa];
  f.map.DropObject(chair);
  EXPECT_EQ(f.map.rooms[f.room].objects, (std::vector<int>{sofa}));
  EXPECT_EQ(f.map.objects[chair].observations, 0);
  EXPECT_TRUE(f.map.objects[chair].observers.empty());
  ASSERT_EQ(f.map.keyframes[1].objects.size(), 1u);
  EXPECT_EQ(f.map.keyframes[1].objects[0].object, sofa);
  EXPECT_EQ(f.map.keyframes[0].objects.size(), 1u);
  EXPECT_TRUE(f.map.objects[sofa].position.isApprox(before.position)) << "nothing of the chair's joins it";
  EXPECT_EQ(f.map.objects[sofa].observers, before.observers);
}

TEST(ObjectObservations, MeasurementsFromOneDirectionCountAsCorrelated) {
  SlamMap map;
  map.view_correlation = 0.5;
  Object o;
  o.id = 0;
  o.view_bins[4] = 6;  // six measurements from one direction, one from its neighbour bin
  o.view_bins[5] = 1;
  o.view_bins[12] = 1;  // and one from the other side
  map.objects.push_back(o);
  Keyframe kf;
  ObjectObservation seen;
  seen.object = 0;
  seen.covariance = 0.04 * Eigen::Matrix2d::Identity();
  seen.view_bin = 4;
  // 7 similar views: 1 + 6 * 0.5 = 4 times the covariance; the lone opposite view keeps its own.
  EXPECT_TRUE(map.ObservationCovariance(kf, seen).isApprox(0.16 * Eigen::Matrix2d::Identity()));
  seen.view_bin = 12;
  EXPECT_TRUE(map.ObservationCovariance(kf, seen).isApprox(0.04 * Eigen::Matrix2d::Identity()));
  map.view_correlation = 0.0;  // the paper: independent
  seen.view_bin = 4;
  EXPECT_TRUE(map.ObservationCovariance(kf, seen).isApprox(0.04 * Eigen::Matrix2d::Identity()));
}

TEST(ObjectObservations, TheSpreadOfTheMeasurementsAddsToTheirCovariance) {
  Object o;
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(1, 0), Eigen::Vector2d(1.2, 0), Eigen::Vector2d(1.4, 0)}) {
    EXPECT_TRUE(o.Spread().isZero());
    o.AddMeasured(p);
  }
  // x: 1, 1.2, 1.4 -> sample variance 0.04; y: none.
  EXPECT_NEAR(o.Spread()(0, 0), 0.04, 1e-12);
  EXPECT_NEAR(o.Spread()(1, 1), 0.0, 1e-12);
  SlamMap map;
  map.objects.push_back(o);
  Keyframe kf;
  kf.pose = Pose2(0, 0, M_PI / 2);  // facing +y: the world's x is the robot's -y
  ObjectObservation seen;
  seen.object = 0;
  seen.covariance = 0.01 * Eigen::Matrix2d::Identity();
  const Eigen::Matrix2d c = map.ObservationCovariance(kf, seen);
  EXPECT_NEAR(c(0, 0), 0.01, 1e-12);
  EXPECT_NEAR(c(1, 1), 0.05, 1e-12);
}

}  // namespace
}  // namespace roomslam
