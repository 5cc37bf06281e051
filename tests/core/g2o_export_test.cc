#include "core/io/g2o_export.h"

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <sstream>

#include "core/frontend/object_detector.h"
#include "core/pipeline/run.h"
#include "core/sim/simulator.h"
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
  WriteG2o(dir / "graph.g2o", slam.map(), options);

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

}  // namespace
}  // namespace roomslam
