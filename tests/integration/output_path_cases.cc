// Outputs that would overwrite an input or another output, or mix two sets: each refused with exit
// 2, naming the flag, before any work (the check every case makes: OUT and every input are left as
// they were).

#include <unistd.h>

#include "tests/integration/bad_input_cases.h"

namespace roomslam::bad_input {
namespace {

const char* kEval = "eval --gt {seq}/groundtruth.txt --est {out}/trajectory.txt";

std::vector<Case> OutputPathCases() {
  const auto none = [](const fs::path&, const fs::path&) {};
  const auto config = [](const fs::path&, const fs::path& d) { WriteText(d / "c.json", R"({"format": "roomslam-config/1"})"); };
  return {
      // A member of run's own output set.
      {"RunGeoJsonOverItsMap", none, "run {seq} -o {out} --geojson {out}/map.json", 2,
       {"--geojson: '{out}/map.json' is 'map.json' of the output set that -o '{out}' holds"}},
      {"RunG2oOverItsTrajectory", none, "run {seq} -o {out} --g2o {out}/trajectory.txt", 2,
       {"--g2o: '{out}/trajectory.txt' is 'trajectory.txt' of the output set"}},
      {"RunCloudIntoItsSnapshots", none, "run {seq} -o {out} --cloud {out}/snapshots/c.ply", 2,
       {"--cloud: '{out}/snapshots/c.ply' is 'snapshots' of the output set"}},
      {"RunGeoJsonIsTheOutputFolder", none, "run {seq} -o {out} --geojson {out}", 2,
       {"--geojson: '{out}' is the output folder of -o"}},
      // An input.
      {"RunG2oOverTheSequence", none, "run {seq} -o {out} --g2o {seq}/rgb.txt", 2,
       {"--g2o: '{seq}/rgb.txt' lies among the files of the sequence SEQ", "an output never overwrites an input"}},
      {"RunGeoJsonIntoTheSequencesImages", none, "run {seq} -o {out} --geojson {seq}/depth/map.geojson", 2,
       {"--geojson: '{seq}/depth/map.geojson' lies among the files of the sequence SEQ"}},
      {"RunOutputIntoTheSequencesImages", none, "run {seq} -o {seq}/rgb", 2,
       {"-o: '{seq}/rgb' lies among the files of the sequence SEQ"}},
      {"RunGeoJsonOverItsConfig", config, "run {seq} -o {out} --config {dir}/c.json --geojson {dir}/c.json", 2,
       {"--geojson: '{dir}/c.json' is an input of this command (--config)"}},
      {"RunG2oOverTheBag", none, "run {dir}/seq.bag -o {out} --g2o {dir}/seq.bag", 2,
       {"--g2o: '{dir}/seq.bag' is an input of this command (the bag SEQ)"}},
      {"RunGroundTruthInItsOutputSet", none, "run {seq} -o {out} --groundtruth {out}/trajectory.txt", 2,
       {"-o: the output set in '{out}' would replace '{out}/trajectory.txt' (--groundtruth)"}},
      {"RunOutputThroughASymbolicLinkToTheSequence",
       [](auto& s, auto& d) { fs::create_directory_symlink(s, d / "link"); }, "run {seq} -o {out} --g2o {dir}/link/odometry.txt",
       2, {"--g2o: '{dir}/link/odometry.txt' lies among the files of the sequence SEQ"}},
      // Two outputs, one file.
      {"RunCloudAndGeoJsonOneFile", none, "run {seq} -o {out} --cloud {dir}/x.ply --geojson {dir}/x.ply", 2,
       {"--cloud: '{dir}/x.ply' is also the file of --geojson; each output needs a file of its own"}},
      {"RunGridsPgmIsTheGeoJson", none, "run {seq} -o {out} --grid {dir}/m.yaml --geojson {dir}/m.pgm", 2,
       {"--grid (its PGM): '{dir}/m.pgm' is also the file of --geojson"}},
      // The other commands.
      {"ExportGeoJsonOverItsMap", none, "export {out} --geojson {out}/map.json", 2,
       {"--geojson: '{out}/map.json' lies among the files of the run's output set OUT"}},
      {"ExportGeoJsonOverTheRunsFloorPlan", none, "export {out} --geojson {out}/floorplan.svg", 2,
       {"--geojson: '{out}/floorplan.svg' lies among the files of the run's output set OUT"}},
      {"FloorPlanOverItsMap", none, "floorplan {out}/map.json -o {out}/map.json", 2,
       {"-o: '{out}/map.json' is an input of this command (MAP)"}},
      {"FloorPlanSvgOverItsTrajectory", none,
       "floorplan {out}/map.json -o {dir}/p.png --trajectory {out}/trajectory.txt --svg {out}/trajectory.txt", 2,
       {"--svg: '{out}/trajectory.txt' is an input of this command (--trajectory)"}},
      {"FloorPlanPngAndSvgOneFile", none, "floorplan {out}/map.json -o {dir}/p.png --svg {dir}/p.png", 2,
       {"-o: '{dir}/p.png' is also the file of --svg"}},
      {"EvalJsonOverItsGroundTruth", none, std::string(kEval) + " --json {seq}/groundtruth.txt", 2,
       {"--json: '{seq}/groundtruth.txt' is an input of this command (--gt)"}, Left::kNoOutput},
      {"EvalPlotOverItsEstimate", none, std::string(kEval) + " --plot {out}/trajectory.txt", 2,
       {"--plot: '{out}/trajectory.txt' is an input of this command (--est)"}},
      {"EvalJsonThroughAHardLinkToItsGroundTruth",
       [](auto& s, auto& d) { ASSERT_EQ(::link((s / "groundtruth.txt").c_str(), (d / "gt.txt").c_str()), 0); },
       std::string(kEval) + " --json {dir}/gt.txt", 2, {"--json: '{dir}/gt.txt' is an input of this command (--gt)"},
       Left::kNoOutput},
      {"PlotStatsOverItsStats", none, "plot-stats {out}/stats.csv -o {out}/stats.csv", 2,
       {"-o: '{out}/stats.csv' is an input of this command (STATS)"}},
      {"SimulateBagOverItsWorld", [](auto&, auto& d) { World(d, std::string(kWalls) + R"("path": [[1, 1], [3, 1]]})"); },
       "simulate {dir}/w.json -o {dir}/sim --bag {dir}/w.json", 2,
       {"--bag: '{dir}/w.json' is an input of this command (WORLD)"}, Left::kNoOutput},
      {"SimulateBagOverItsSequence", [](auto&, auto& d) { World(d, std::string(kWalls) + R"("path": [[1, 1], [3, 1]]})"); },
       "simulate {dir}/w.json -o {dir}/sim --bag {dir}/sim/rgb.txt", 2,
       {"--bag: '{dir}/sim/rgb.txt' is 'rgb.txt' of the output set that -o"}, Left::kNoOutput},
      {"ImportOverItsBag", none, "import {dir}/seq.bag -o {dir}/seq.bag", 2,
       {"-o: the output set in '{dir}/seq.bag' would replace '{dir}/seq.bag' (BAG)"}, Left::kNoOutput},
      {"BenchReportOverItsWorld", [](auto&, auto& d) { World(d, std::string(kWalls) + R"("path": [[1, 1], [3, 1]]})"); },
       "bench --world {dir}/w.json -o {dir}/w.json", 2, {"-o: '{dir}/w.json' is an input of this command (--world)"},
       Left::kNoOutput},
      // Paths no file system takes.
      {"RunOutputEmpty", none, "run {seq} -o ''", 2, {"-o: an empty path names no file"}},
      {"RunOutputNameTooLong", none, "run {seq} -o {dir}/" + std::string(300, 'o'), 2,
       {"-o:", "is longer than a file system allows (a name at most 255 characters"}},
      {"RunG2oPathTooLong", none, "run {seq} -o {out} --g2o {dir}/" + std::string(300, 'g') + ".g2o", 2, {"--g2o:"}},

      // demo checks every flag before it simulates, and replaces its whole folder as one set.
      {"DemoNegativeSnapshotEvery", none, "demo -o {out} --snapshot-every -5", 2, {"--snapshot-every"}},
      {"DemoUnknownConfigKey",
       [](auto&, auto& d) { WriteText(d / "c.json", R"({"format": "roomslam-config/1", "rooms": {"doorway": 1}})"); },
       "demo -o {out} --config {dir}/c.json", 2, {"c.json: key 'rooms.doorway': unknown key"}},
      {"DemoVideoNotOgv", none, "demo -o {out} --video {dir}/v.mp4", 2, {"--video"}},
      {"DemoGeoJsonOverItsSequence", none, "demo -o {out} --geojson {out}/sequence/rgb.txt", 2,
       {"--geojson: '{out}/sequence/rgb.txt' is 'sequence' of the output set"}},
  };
}

}  // namespace

INSTANTIATE_TEST_SUITE_P(OutputPaths, BadInput, ::testing::ValuesIn(OutputPathCases()), CaseName);

}  // namespace roomslam::bad_input
