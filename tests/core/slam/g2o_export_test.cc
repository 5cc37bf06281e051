#include "core/slam/g2o_export.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <deque>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include "core/common/assets.h"
#include "core/frontend/object_detector.h"
#include "core/pipeline/run.h"
#include "core/sim/simulator.h"
#include "core/slam/internal/residuals.h"
#include "core/slam/room_graph.h"
#include "core/slam/room_slam.h"
#include "tests/sim_util.h"
#include "tests/test_util.h"

namespace roomslam {
namespace {

TEST(G2oExport, TheGraphReadsBackWithEveryVertexAndEdge) {
  testing::TempDir dir;
  testing::SimulateBoxWorld(dir / "seq", 160, 120, 5.0);
  const Sequence sequence = Sequence::Open(dir / "seq", {});
  const SlamOptions options;
  RoomSlam slam(options, sequence.sensor(), MakeObjectDetector(options.detector, sequence));
  RunEstimator(sequence, &slam);
  WriteG2o(dir / "graph.g2o", slam.map(), options.graph());

  // Read it back.
  std::map<std::string, int> counts;
  std::map<int, std::vector<double>> vertices;
  std::set<int> fixed;
  std::vector<std::pair<int, int>> edges;
  std::istringstream text(testing::ReadText(dir / "graph.g2o"));
  for (std::string line; std::getline(text, line);) {
    std::istringstream fields(line);
    std::string tag;
    fields >> tag;
    ++counts[tag];
    if (tag.rfind("VERTEX_", 0) == 0) {
      int id;
      fields >> id;
      std::vector<double> values;
      for (double v; fields >> v;) values.push_back(v);
      ASSERT_FALSE(vertices.count(id)) << "vertex " << id << " twice";
      vertices[id] = values;
    } else if (tag.rfind("EDGE_", 0) == 0) {
      int from, to;
      fields >> from >> to;
      std::vector<double> values;
      for (double v; fields >> v;) values.push_back(v);
      edges.emplace_back(from, to);
      const std::size_t expected = tag == "EDGE_SE2" ? 3 + 6 : 2 + 3;  // measurement + information
      EXPECT_EQ(values.size(), expected) << line;
    } else if (tag == "FIX") {
      int id;
      fields >> id;
      fixed.insert(id);
    }
  }
  const SlamMap& map = slam.map();
  EXPECT_EQ(counts["VERTEX_SE2"], static_cast<int>(map.keyframes.size()));
  EXPECT_EQ(counts["EDGE_SE2"], static_cast<int>(map.keyframes.size()) - 1);
  EXPECT_GT(counts["VERTEX_LINE2D"], 2);
  EXPECT_GT(counts["EDGE_SE2_LINE2D"], 10);
  EXPECT_GT(counts["VERTEX_XY"], 0);
  EXPECT_GT(counts["EDGE_SE2_XY"], 0);
  EXPECT_EQ(fixed, std::set<int>{0});
  for (const auto& [from, to] : edges) {
    EXPECT_TRUE(vertices.count(from) && vertices.count(to)) << from << " -> " << to;
  }
  const Keyframe& last = map.keyframes.back();
  EXPECT_NEAR(vertices.at(last.id)[0], last.pose.x(), 1e-6);
  EXPECT_NEAR(vertices.at(last.id)[2], last.pose.theta(), 1e-6);
}

// g2o's error definitions, written out from its documented types (slam2d and slam2d_addons),
// independently of the exporter.
double NormalizeTheta(double angle) {
  return angle - 2.0 * std::numbers::pi * std::floor((angle + std::numbers::pi) / (2.0 * std::numbers::pi));
}

Eigen::Matrix2d Rotation(double angle) {
  Eigen::Matrix2d r;
  r << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  return r;
}

// EDGE_SE2: z^-1 (x_i^-1 x_j), as (x, y, theta).
Eigen::Vector3d Se2Error(const std::vector<double>& xi, const std::vector<double>& xj, const std::vector<double>& z) {
  const Eigen::Vector2d delta_t = Rotation(xi[2]).transpose() * Eigen::Vector2d(xj[0] - xi[0], xj[1] - xi[1]);
  const double delta_theta = NormalizeTheta(xj[2] - xi[2]);
  const Eigen::Vector2d e = Rotation(z[2]).transpose() * (delta_t - Eigen::Vector2d(z[0], z[1]));
  return {e.x(), e.y(), NormalizeTheta(delta_theta - z[2])};
}

// EDGE_SE2_XY: the point in the pose's frame minus z.
Eigen::Vector2d PointError(const std::vector<double>& x, const std::vector<double>& point, const std::vector<double>& z) {
  return Rotation(x[2]).transpose() * Eigen::Vector2d(point[0] - x[0], point[1] - x[1]) - Eigen::Vector2d(z[0], z[1]);
}

// EDGE_SE2_LINE2D: the line (theta, rho) moved into the pose's frame by x^-1, minus z, theta
// difference normalised.
Eigen::Vector2d LineError(const std::vector<double>& x, const std::vector<double>& line, const std::vector<double>& z) {
  const double inverse_angle = -x[2];
  const Eigen::Vector2d inverse_translation = -(Rotation(x[2]).transpose() * Eigen::Vector2d(x[0], x[1]));
  const double theta = NormalizeTheta(line[0] + inverse_angle);
  const double rho = line[1] + Eigen::Vector2d(std::cos(theta), std::sin(theta)).dot(inverse_translation);
  return {NormalizeTheta(theta - z[0]), rho - z[1]};
}

// The information matrix from g2o's upper triangle, row by row.
template <int N>
Eigen::Matrix<double, N, N> Information(const std::vector<double>& values, std::size_t offset) {
  Eigen::Matrix<double, N, N> information;
  for (int i = 0; i < N; ++i) {
    for (int j = i; j < N; ++j) information(i, j) = information(j, i) = values[offset++];
  }
  return information;
}

struct G2oEdge {
  std::vector<double> values;  // measurement, then information
  bool used = false;
};

// A g2o file's vertices and edges; each edge is taken once, so that one left over, or one
// taken twice, shows.
struct G2oFile {
  std::map<int, std::vector<double>> vertices;
  std::map<std::tuple<std::string, int, int>, std::deque<G2oEdge>> edges;

  const G2oEdge& Take(const std::string& tag, int from, int to) {
    for (G2oEdge& edge : edges[{tag, from, to}]) {
      if (!edge.used) {
        edge.used = true;
        return edge;
      }
    }
    ADD_FAILURE() << "no " << tag << " " << from << " " << to << " in the file";
    static const G2oEdge missing{std::vector<double>(12, 0.0), true};
    return missing;
  }
};

G2oFile ReadG2oFile(const std::filesystem::path& path) {
  G2oFile file;
  std::istringstream text(testing::ReadText(path));
  for (std::string line; std::getline(text, line);) {
    std::istringstream fields(line);
    std::string tag;
    fields >> tag;
    if (tag.rfind("VERTEX_", 0) == 0) {
      int id;
      fields >> id;
      auto& values = file.vertices[id];
      for (double v; fields >> v;) values.push_back(v);
    } else if (tag.rfind("EDGE_", 0) == 0) {
      int from, to;
      fields >> from >> to;
      G2oEdge edge;
      for (double v; fields >> v;) edge.values.push_back(v);
      file.edges[{tag, from, to}].push_back(edge);
    }
  }
  return file;
}

// One run on four rooms with doors between them, where every inner wall is seen from both of
// its sides, exported once for the tests below.
class G2oAgreement : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new testing::TempDir;
    testing::SimulateBundledWorld("suite", *dir_ / "seq", 160, 120, 5.0);
    const Sequence sequence = Sequence::Open(*dir_ / "seq", {});
    RoomSlam slam(options_, sequence.sensor(), MakeObjectDetector(options_.detector, sequence));
    RunEstimator(sequence, &slam);
    WriteG2o(*dir_ / "graph.g2o", slam.map(), options_.graph());
    map_ = new SlamMap(slam.map());
  }
  static void TearDownTestSuite() {
    delete map_;
    delete dir_;
  }

  // Each checks one edge: roomslam's residual at the estimate as the file holds it against
  // g2o's error there; returns g2o's chi2 of the edge.
  double CheckOdometryEdge(const Keyframe& kf) {
    const std::vector<double>& pose = file_.vertices.at(kf.id);
    const std::vector<double>& before = file_.vertices.at(kf.id - 1);
    const Pose2 motion = map_->keyframes[kf.id - 1].odometry.inverse() * kf.odometry;
    double r[3];
    backend::OdometryResidual(motion, OdometrySigma(motion, options_.motion))(before.data(), pose.data(), r);
    const G2oEdge& edge = file_.Take("EDGE_SE2", kf.id - 1, kf.id);
    const Eigen::Vector3d e = Se2Error(before, pose, edge.values);
    const double g2o_chi2 = e.dot(Information<3>(edge.values, 3) * e);
    const double own_chi2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
    EXPECT_NEAR(g2o_chi2, own_chi2, 1e-6 * (1.0 + own_chi2)) << "odometry " << kf.id;
    return g2o_chi2;
  }

  double CheckWallEdge(const Keyframe& kf, const WallObservation& o) {
    const std::vector<double>& pose = file_.vertices.at(kf.id);
    const int vertex = WallBase() + o.wall;
    const std::vector<double>& line = file_.vertices.at(vertex);
    const double wall[2] = {line[1], line[0]};  // roomslam's block is (rho, theta)
    // From the side opposite the wall's face, roomslam measures the other face (OtherFaceResidual).
    const WallLine measured = map_->walls[o.wall].AsLineMeasurement(o.measured, o.sign);
    double r[2];
    backend::WallResidual(measured, o.sign, options_.walls.sigma_rho_m,
                          options_.walls.sigma_theta_deg * std::numbers::pi / 180.0)(pose.data(), wall, r);
    const G2oEdge& edge = file_.Take("EDGE_SE2_LINE2D", kf.id, vertex);
    const Eigen::Vector2d e = LineError(pose, line, edge.values);
    const Eigen::Matrix2d information = Information<2>(edge.values, 2);
    // Whitened: information is diagonal, (theta, rho), against roomslam's (rho, theta).
    EXPECT_DOUBLE_EQ(information(0, 1), 0.0);
    EXPECT_NEAR(std::fabs(std::sqrt(information(0, 0)) * e[0]), std::fabs(r[1]), 1e-6) << "wall edge " << kf.id;
    EXPECT_NEAR(std::fabs(std::sqrt(information(1, 1)) * e[1]), std::fabs(r[0]), 1e-6) << "wall edge " << kf.id;
    return e.dot(information * e);
  }

  double CheckObjectEdge(const Keyframe& kf, const ObjectObservation& o) {
    const std::vector<double>& pose = file_.vertices.at(kf.id);
    const int vertex = WallBase() + static_cast<int>(map_->walls.size()) + o.object;
    const std::vector<double>& point = file_.vertices.at(vertex);
    double r[2];
    // With the covariance the graphs use: the measurement's, widened for its correlated views.
    backend::ObjectResidual(o.position, map_->ObservationCovariance(kf, o))(pose.data(), point.data(), r);
    const G2oEdge& edge = file_.Take("EDGE_SE2_XY", kf.id, vertex);
    const Eigen::Vector2d e = PointError(pose, point, edge.values);
    const Eigen::Vector2d whitened = Eigen::LLT<Eigen::Matrix2d>(Information<2>(edge.values, 2)).matrixU() * e;
    EXPECT_NEAR(whitened[0], r[0], 1e-6) << "object edge " << kf.id;
    EXPECT_NEAR(whitened[1], r[1], 1e-6) << "object edge " << kf.id;
    return whitened.squaredNorm();
  }

  static int WallBase() { return static_cast<int>(map_->keyframes.size()); }

  static inline testing::TempDir* dir_ = nullptr;
  static inline SlamMap* map_ = nullptr;
  static inline const SlamOptions options_{};
  G2oFile file_ = ReadG2oFile(*dir_ / "graph.g2o");
};

TEST_F(G2oAgreement, EveryEdgeErrorInG2oEqualsRoomslamsResidual) {
  double total_chi2 = 0.0;
  int line_edges = 0, flipped = 0, checked = 0;
  std::map<int, std::set<int>> wall_signs;
  for (const Keyframe& kf : map_->keyframes) {
    ASSERT_NEAR(file_.vertices.at(kf.id)[0], kf.pose.x(), 1e-12);
    ASSERT_NEAR(file_.vertices.at(kf.id)[2], kf.pose.theta(), 1e-12);
    if (kf.id > 0) total_chi2 += CheckOdometryEdge(kf), ++checked;
    for (const WallObservation& o : kf.walls) {
      if (!map_->walls[o.wall].real) continue;  // only real walls are in the graph
      total_chi2 += CheckWallEdge(kf, o);
      flipped += o.sign < 0;
      wall_signs[o.wall].insert(o.sign);
      ++line_edges, ++checked;
    }
    for (const ObjectObservation& o : kf.objects) {
      if (!map_->Confirmed(map_->objects[o.object])) continue;  // candidates are in no graph
      total_chi2 += CheckObjectEdge(kf, o), ++checked;
    }
  }
  for (const auto& [key, list] : file_.edges) {
    for (const G2oEdge& edge : list) EXPECT_TRUE(edge.used) << std::get<0>(key) << " " << std::get<1>(key) << " not in the map";
  }
  // The run has walls seen from both sides, and measurements that g2o must take flipped.
  int both_sides = 0;
  for (const auto& [wall, signs] : wall_signs) both_sides += signs.size() == 2;
  EXPECT_GT(both_sides, 0);
  EXPECT_GT(flipped, 10);
  EXPECT_GT(line_edges, 50);
  // The file's estimate is an optimum: about one unit of chi2 per edge or less, and the same
  // figure as roomslam's own evaluation of the whole graph.
  EXPECT_LT(total_chi2, checked);
  const GraphFit fit = EvaluateWholeGraph(*map_, options_.graph());
  EXPECT_EQ(fit.edges, checked);
  EXPECT_NEAR(fit.chi2, total_chi2, 1e-6 * (1.0 + total_chi2));
  RecordProperty("chi2_per_dof", std::to_string(fit.Chi2PerDegreeOfFreedom()));
}

// Optimising the exported graph as a whole, from the exported estimate, barely moves it.
TEST_F(G2oAgreement, OptimisingTheWholeGraphBarelyMovesTheEstimate) {
  const SlamMap& map = *map_;
  SlamMap optimised = map;
  GraphSelection whole;
  for (const Keyframe& kf : map.keyframes) whole.keyframes.push_back(kf.id);
  for (const Wall& wall : map.walls) {
    if (wall.real) whole.walls.push_back(wall.id);
  }
  for (const Object& object : map.objects) {
    if (map.Confirmed(object)) whole.objects.push_back(object.id);
  }
  whole.fixed_keyframes.insert(0);
  OptimiseGraph(&optimised, whole, options_.graph());
  double moved = 0.0;
  for (const Keyframe& kf : map.keyframes) {
    moved += (optimised.keyframes[kf.id].pose.translation() - kf.pose.translation()).norm();
  }
  moved /= static_cast<double>(map.keyframes.size());
  RecordProperty("mean_pose_change_m", std::to_string(moved));
  RecordProperty("chi2_after_whole_optimisation", std::to_string(EvaluateWholeGraph(optimised, options_.graph()).chi2));
  EXPECT_LT(moved, 0.05);
}

}  // namespace
}  // namespace roomslam
