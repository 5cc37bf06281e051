#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>

#include "app/commands.h"
#include "app/map_evaluation_report.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/file_roles.h"
#include "core/eval/map_evaluation.h"
#include "core/eval/trajectory_error.h"
#include "core/io/map_json.h"
#include "core/io/text_table.h"
#include "core/io/tum_trajectory.h"
#include "core/io/world.h"
#include "render/trajectory_plot.h"

namespace roomslam::app {
namespace {

// A frame number, graph size or time in stats.csv beyond this is not one a run wrote.
constexpr double kMaxStat = 1e12;
// Poses further apart in time than this are not the same moment of a trajectory.
constexpr double kMaxDifferenceS = 60.0;

// The map frame in the world frame: the rigid 2D fit of the estimate's positions, in the map
// frame as trajectory.txt gives them, onto the matched true ones.
Eigen::Matrix3d MapToWorld(const AteResult& ate) {
  const Eigen::Matrix4d to_estimate = ate.alignment.inverse();
  std::vector<Eigen::Vector2d> estimate, truth;
  for (std::size_t k = 0; k < ate.aligned_positions.size(); ++k) {
    estimate.push_back((to_estimate * ate.aligned_positions[k].homogeneous()).head<2>());
    truth.push_back(ate.groundtruth_positions[k].head<2>());
  }
  return FitMapToWorld(estimate, truth);
}

}  // namespace

Command AddEvalCommand(CLI::App& parent) {
  auto* command = parent.add_subcommand(
      "eval", "trajectory error of an estimate (ATE as TUM's evaluate_ate.py, RPE); with --map and --world, its "
              "map's rooms and objects against the world's");
  struct Settings {
    std::string groundtruth, estimate, odometry, plot, json, map, world;
    double max_difference = 0.02, delta = 1.0;
  };
  auto s = std::make_shared<Settings>();
  command->add_option("--gt", s->groundtruth, "ground truth: TUM format, or MIT Stata's t_us,x,y,theta (*.gt.laser.poses)")->required();
  command->add_option("--est", s->estimate, "estimate, TUM format")->required();
  command->add_option("--odom", s->odometry, "odometry, TUM format: evaluated and drawn beside the estimate");
  auto* map_flag = command->add_option("--map", s->map, "map.json of the run that wrote --est: scored against --world");
  auto* world_flag = command->add_option(
      "--world", s->world, "the world file the sequence was simulated from (its true rooms and objects)");
  map_flag->needs(world_flag);
  world_flag->needs(map_flag);
  command->add_option("--plot", s->plot, "PNG to write: the aligned trajectories and the error over time");
  command->add_option("--json", s->json, "JSON file to write with every figure");
  command->add_option("--max-difference", s->max_difference,
                      "largest timestamp difference of an associated pair, s")->capture_default_str();
  command->add_option("--delta", s->delta, "RPE: distance travelled between compared poses, m")->capture_default_str();
  return {command, [s] {
            if (!(s->delta > 0.0 && s->delta <= kMaxPositionM)) {
              throw InputError("--delta", 0, "must be a distance above 0 and at most 100 km");
            }
            if (!(s->max_difference > 0.0 && s->max_difference <= kMaxDifferenceS)) {
              throw InputError("--max-difference", 0, "must be a time above 0 and at most 60 s");
            }
            FileRoles roles;
            roles.Input(s->groundtruth, "--gt");
            roles.Input(s->estimate, "--est");
            roles.Input(s->odometry, "--odom");
            roles.Input(s->map, "--map");
            roles.Input(s->world, "--world");
            if (!s->plot.empty()) roles.Output(s->plot, "--plot");
            if (!s->json.empty()) roles.Output(s->json, "--json");
            roles.Check();
            const auto gt = ReadGroundTruthFile(s->groundtruth);
            const auto est = ReadTumTrajectory(s->estimate);
            const AteResult ate = ComputeAte(gt, est, s->max_difference);
            if (ate.matched < 3) {
              throw InputError(s->estimate, 0,
                               "fewer than 3 poses match the ground truth's timestamps within " +
                                   std::to_string(s->max_difference) + " s");
            }
            const RpeResult rpe = ComputeRpe(gt, est, s->delta, s->max_difference);
            std::printf("matched_poses=%d\nate_rmse_m=%.6f\nate_mean_m=%.6f\nate_median_m=%.6f\nate_max_m=%.6f\n",
                        ate.matched, ate.rmse, ate.mean, ate.median, ate.max);
            std::printf("rpe_pairs=%d\nrpe_delta_m=%g\nrpe_translation_rmse_m=%.6f\nrpe_rotation_rmse_deg=%.6f\n",
                        rpe.pairs, rpe.delta_m, rpe.translation_rmse_m, rpe.rotation_rmse_deg);
            std::optional<AteResult> odometry;
            if (!s->odometry.empty()) {
              odometry = ComputeAte(gt, ReadTumTrajectory(s->odometry), s->max_difference);
              if (odometry->matched < 3) {
                throw InputError(s->odometry, 0,
                                 "fewer than 3 poses match the ground truth's timestamps within " +
                                     std::to_string(s->max_difference) + " s (is its clock offset?)");
              }
              std::printf("odometry_ate_rmse_m=%.6f\n", odometry->rmse);
            }
            std::optional<MapEvaluation> map_evaluation;
            if (!s->map.empty()) {
              const World world = LoadWorld(s->world);
              const MapSnapshot map = ReadMapJson(s->map);
              map_evaluation = EvaluateMap(map, world, MapToWorld(ate));
              std::printf("%s", MapEvaluationText(*map_evaluation).c_str());
            }
            if (!s->json.empty()) {
              nlohmann::json json = {
                  {"ate", {{"matched", ate.matched}, {"rmse_m", ate.rmse}, {"mean_m", ate.mean},
                           {"median_m", ate.median}, {"max_m", ate.max}}},
                  {"rpe", {{"pairs", rpe.pairs}, {"delta_m", rpe.delta_m},
                           {"translation_rmse_m", rpe.translation_rmse_m},
                           {"translation_mean_m", rpe.translation_mean_m},
                           {"rotation_rmse_deg", rpe.rotation_rmse_deg}}}};
              if (odometry) json["odometry_ate_rmse_m"] = odometry->rmse;
              if (map_evaluation) json["map"] = MapEvaluationJson(*map_evaluation);
              WriteFileAtomically(s->json, json.dump(2) + "\n");
            }
            if (!s->plot.empty()) {
              WriteDrawingPng(s->plot, BuildTrajectoryPlot(ate, odometry ? &*odometry : nullptr, s->estimate));
            }
          }};
}

Command AddPlotStatsCommand(CLI::App& parent) {
  auto* command = parent.add_subcommand(
      "plot-stats", "plot a run's stats.csv: the current graph's nodes and edges and the back-end time per frame");
  struct Settings {
    std::string stats, output;
  };
  auto s = std::make_shared<Settings>();
  command->add_option("STATS", s->stats, "stats.csv of a run")->required();
  command->add_option("-o,--output", s->output, "PNG to write")->required();
  return {command, [s] {
            FileRoles roles;
            roles.Input(s->stats, "STATS");
            roles.Output(s->output, "-o");
            roles.Check();
            const std::vector<TextRow> rows = ReadTextTable(s->stats);
            if (rows.empty() || rows.front().fields.size() != 1 ||
                rows.front().fields[0] != "frame,timestamp,room,nodes,edges,frontend_ms,backend_ms") {
              throw InputError(s->stats, rows.empty() ? 0 : rows.front().line,
                               "expected the header frame,timestamp,room,nodes,edges,frontend_ms,backend_ms");
            }
            std::vector<double> frame, nodes, edges, backend, frontend;
            for (std::size_t k = 1; k < rows.size(); ++k) {
              TextRow split{rows[k].line, {}};
              std::string field;
              std::istringstream line(rows[k].fields.size() == 1 ? rows[k].fields[0] : "");
              while (std::getline(line, field, ',')) split.fields.push_back(field);
              ExpectFieldCount(s->stats, split, 7, "frame,timestamp,room,nodes,edges,frontend_ms,backend_ms");
              frame.push_back(ParseFiniteDouble(s->stats, split, 0, "frame", 0.0, kMaxStat));
              nodes.push_back(ParseFiniteDouble(s->stats, split, 3, "nodes", 0.0, kMaxStat));
              edges.push_back(ParseFiniteDouble(s->stats, split, 4, "edges", 0.0, kMaxStat));
              frontend.push_back(ParseFiniteDouble(s->stats, split, 5, "frontend_ms", 0.0, kMaxStat));
              backend.push_back(ParseFiniteDouble(s->stats, split, 6, "backend_ms", 0.0, kMaxStat));
            }
            const Drawing chart = BuildLineChart(
                "current room's graph and optimisation time (" + s->stats + ")", "frame", frame,
                {{"nodes", nodes, {30, 90, 200}}, {"edges", edges, {20, 150, 60}}}, "graph size",
                {{"back-end ms", backend, {215, 40, 40}}, {"front-end ms", frontend, {150, 150, 150}}}, "milliseconds");
            WriteDrawingPng(s->output, chart);
            std::printf("plot: %s\n", s->output.c_str());
          }};
}

}  // namespace roomslam::app
