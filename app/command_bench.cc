// roomslam bench: baselines in the same run (odometry alone, RoomSLAM with per-room graphs,
// the same front-end with one global graph), and how the back-end scales with the number of
// rooms. Each configuration runs in a child process of its own, so its peak memory is its own.

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "app/commands.h"
#include "core/common/assets.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/file_roles.h"
#include "core/eval/trajectory_error.h"
#include "core/frontend/object_detector.h"
#include "core/io/world.h"
#include "core/pipeline/run.h"
#include "core/pipeline/stage_profile.h"
#include "core/sim/simulator.h"
#include "core/sim/world_generator.h"
#include "core/slam/room_graph.h"
#include "core/slam/room_slam.h"
#include "render/floorplan.h"

namespace roomslam::app {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// What one configuration measured; plain data, sent back from the child through a pipe.
struct Measured {
  int frames = 0;
  double ate_m = 0.0;
  double backend_total_ms = 0.0, backend_per_frame_ms = 0.0, backend_per_optimisation_ms = 0.0;
  double frontend_total_ms = 0.0;
  double wall_seconds = 0.0;
  int largest_nodes = 0, largest_edges = 0;
  double chi2_per_dof = 0.0;  // the whole graph at the final estimate (0: no graph)
  long peak_rss_kb = 0;
  // Per frame (means): decoding in the reader threads, the main thread's wait for it, the
  // per-frame outputs, the main thread's whole frame; then the work after the last frame.
  double decode_ms = 0.0, wait_ms = 0.0, output_ms = 0.0, frame_ms = 0.0;
  double loop_ms = 0.0, finish_ms = 0.0, write_ms = 0.0;
  double duration_s = 0.0;  // the sequence's own length in time
  bool ok = false;
};

Measured Measure(const fs::path& sequence_folder, EstimatorKind estimator, GraphMode graph, const fs::path& output,
                 const RunOptions& run_options) {
  Measured m;
  fs::create_directories(output);
  const Sequence sequence = Sequence::Open(sequence_folder, {});
  std::unique_ptr<Estimator> run;
  SlamOptions options;
  options.backend.graph = graph;
  RoomSlam* slam = nullptr;
  if (estimator == EstimatorKind::kOdometry) {
    run = std::make_unique<OdometryEstimator>();
  } else {
    auto room_slam = std::make_unique<RoomSlam>(options, sequence.sensor(), MakeObjectDetector(options.detector, sequence));
    slam = room_slam.get();
    run = std::move(room_slam);
  }
  const auto start = Clock::now();
  const RunResult result = RunEstimator(sequence, run.get(), {}, run_options);
  m.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();  // the frames and the finish
  // The peak memory of the mapping, before the floor plan's renderer loads its libraries.
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  m.peak_rss_kb = usage.ru_maxrss;
  // What `run` writes after the last frame, into a folder that goes again.
  const auto write_start = Clock::now();
  WriteRunOutputs(output, result, sequence);
  FloorPlanInput plan;
  plan.map = result.map;
  for (const FrameRecord& f : result.frames) plan.estimate.push_back(f.pose.translation());
  WriteFloorPlan(output / "floorplan.png", output / "floorplan.svg", plan);
  m.write_ms = std::chrono::duration<double, std::milli>(Clock::now() - write_start).count();
  m.frames = static_cast<int>(result.frames.size());
  m.loop_ms = result.loop_ms;
  m.finish_ms = result.finish_ms;
  if (m.frames > 1) m.duration_s = result.frames.back().timestamp - result.frames.front().timestamp;
  // The stages' means, as `run --profile-stages` prints them: decode, wait, front-end, back-end,
  // per-frame outputs, whole frame.
  const RunStages stages = StageTimes(result);
  m.decode_ms = stages.decode.mean_ms, m.wait_ms = stages.waited.mean_ms;
  m.output_ms = stages.outputs.mean_ms, m.frame_ms = stages.frame.mean_ms;
  int optimisations = 0;
  for (const FrameRecord& f : result.frames) {
    m.backend_total_ms += f.backend_ms;
    m.frontend_total_ms += f.frontend_ms;
    optimisations += f.backend_ms > 0.0;
    m.largest_nodes = std::max(m.largest_nodes, f.nodes);
    m.largest_edges = std::max(m.largest_edges, f.edges);
  }
  m.backend_per_frame_ms = m.backend_total_ms / std::max(1, m.frames);
  m.backend_per_optimisation_ms = m.backend_total_ms / std::max(1, optimisations);
  if (!sequence.groundtruth().empty()) {
    m.ate_m = ComputeAte(sequence.groundtruth(), TrajectoryInGroundTruthFrame(result, sequence.sensor())).rmse;
  }
  if (slam) m.chi2_per_dof = EvaluateWholeGraph(slam->map(), options.graph()).Chi2PerDegreeOfFreedom();
  m.ok = true;
  return m;
}

// Runs `work` in a child process and returns whether it succeeded there (an exception it throws
// is printed and counts as failure): what the child allocates is then its own, so its peak
// resident memory is its configuration's, and the bench's heap does not grow with the work.
bool SucceedsInChild(const std::function<bool()>& work) {
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t child = fork();
  if (child < 0) throw std::runtime_error("bench: fork failed");
  if (child == 0) {
    bool ok = false;
    try {
      ok = work();
    } catch (const std::exception& error) {
      std::fprintf(stderr, "roomslam bench: %s\n", error.what());
    }
    std::fflush(stderr);
    _exit(ok ? 0 : 1);
  }
  int status = 0;
  waitpid(child, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

// Measure() in a child process; the figures come back through a pipe (a few hundred bytes, well
// within its buffer, so the child need not wait for the parent to read them).
Measured MeasureInChild(const fs::path& sequence, EstimatorKind estimator, GraphMode graph, const fs::path& output,
                        const RunOptions& run_options = {}) {
  int pipe_fds[2];
  if (pipe(pipe_fds) != 0) throw std::runtime_error("bench: pipe failed");
  SucceedsInChild([&] {
    close(pipe_fds[0]);
    const Measured m = Measure(sequence, estimator, graph, output, run_options);
    fs::remove_all(output);
    return write(pipe_fds[1], &m, sizeof(m)) == static_cast<ssize_t>(sizeof(m));
  });
  close(pipe_fds[1]);
  Measured m;
  const ssize_t got = read(pipe_fds[0], &m, sizeof(m));
  close(pipe_fds[0]);
  if (got != sizeof(m) || !m.ok) throw std::runtime_error("bench: the " + std::string(kEstimatorKinds.Name(estimator)) + " run failed");
  return m;
}

// The floors are simulated in a child process too: the simulation would otherwise grow the
// bench's own heap, which every measuring child then starts from (its peak memory was 65 MB for a
// 5-room floor after a 500-room floor had been simulated, 34 MB alone).
void SimulateInChild(const World& world, const fs::path& folder, const SimulatorOptions& options) {
  const bool simulated = SucceedsInChild([&] {
    Simulate(world, folder, options);
    return true;
  });
  if (!simulated) throw std::runtime_error("bench: simulating " + folder.string() + " failed");
}

std::string Row(const std::string& name, const Measured& m) {
  char line[512];
  char chi2[32] = "-";
  if (m.chi2_per_dof > 0.0) std::snprintf(chi2, sizeof(chi2), "%.3f", m.chi2_per_dof);
  std::snprintf(line, sizeof(line), "| %s | %.4f m | %.0f ms | %.3f ms | %.2f ms | %d / %d | %s | %.0f | %.1f MB |\n",
                name.c_str(), m.ate_m, m.backend_total_ms, m.backend_per_frame_ms, m.backend_per_optimisation_ms,
                m.largest_nodes, m.largest_edges, chi2, m.frames / std::max(1e-9, m.wall_seconds),
                m.peak_rss_kb / 1024.0);
  return line;
}

std::vector<int> ParseRooms(const std::string& list) {
  std::vector<int> rooms;
  std::stringstream stream(list);
  for (std::string item; std::getline(stream, item, ',');) {
    char* end = nullptr;
    const long n = std::strtol(item.c_str(), &end, 10);
    if (item.empty() || *end != '\0' || n < 1 || n > 1000) {
      throw InputError("--rooms", 0, "expected a comma-separated list of room counts (1 to 1000), got '" + list + "'");
    }
    rooms.push_back(static_cast<int>(n));
  }
  return rooms;
}

// Where a RoomSLAM run's time goes, a frame at a time: the table of `run --profile-stages`.
std::string StageTable(const Measured& m) {
  const double per_frame_after = (m.finish_ms + m.write_ms) / std::max(1, m.frames);
  const double all_stages = m.loop_ms / std::max(1, m.frames) + per_frame_after;
  const double period_ms = m.frames > 1 ? 1000.0 * m.duration_s / (m.frames - 1) : 0.0;
  char text[1600];
  std::snprintf(text, sizeof(text),
                "\nStages of the RoomSLAM run, per frame (means; decoding runs ahead in reader threads, so the "
                "main thread only waits for what they have not finished):\n\n"
                "| decode (reader threads) | waited for decode | front-end | back-end | per-frame outputs | whole "
                "frame | finish and outputs after the last frame | all stages | frame period | times real time |\n"
                "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n"
                "| %.3f ms | %.3f ms | %.3f ms | %.3f ms | %.3f ms | %.3f ms | %.3f ms (%.0f ms in all) | %.3f ms | "
                "%.1f ms | %.1f |\n",
                m.decode_ms, m.wait_ms, m.frontend_total_ms / std::max(1, m.frames), m.backend_per_frame_ms, m.output_ms,
                m.frame_ms, per_frame_after, m.finish_ms + m.write_ms, all_stages, period_ms,
                all_stages > 0.0 ? period_ms / all_stages : 0.0);
  return text;
}

// Above this many rooms the global graph is left out of the scaling table: it re-optimises the
// whole map at every optimisation, so its cost per frame grows with the map (9.8 ms a frame at
// 80 rooms, 46 times the per-room graphs, README "Baselines in one run and scaling"), and a
// floor of several hundred rooms would take hours.
constexpr int kMaxGlobalGraphRooms = 100;

// Back-end scaling over generated floors. Every floor is simulated first; then its per-room runs
// are repeated, in rounds over the floors, until each has covered as many frames as the largest
// floor's one run (at most kMaxScalingRuns runs): a 5-room floor is about 800 frames and 160
// optimisations, too few for a mean that holds from one run to the next. The runs read frames
// in the main thread (read-ahead 0): no reader thread then takes a core from the back-end while
// it is timed, which on two cores made the same floor's figure vary by a factor of two.
constexpr int kMaxScalingRuns = 8;

struct FloorRuns {
  int rooms = 0;
  fs::path folder;
  Measured first;  // the first run: frames, graph size, peak memory
  Measured global;
  int runs = 0;
  long frames = 0;  // over all runs, as is backend_ms
  double backend_ms = 0.0;
  double PerFrame() const { return backend_ms / std::max(1L, frames); }
  void Add(const Measured& m) {
    if (runs++ == 0) first = m;
    frames += m.frames;
    backend_ms += m.backend_total_ms;
  }
};

std::string ScalingReport(const std::vector<int>& rooms, int rooms_per_corridor, const fs::path& work,
                          const fs::path& scratch) {
  std::vector<FloorRuns> floors;
  for (const int n : rooms) {
    GeneratedWorldOptions generated;
    generated.rooms = n;
    generated.rooms_per_corridor = rooms_per_corridor;
    generated.seed = 100 + static_cast<std::uint64_t>(n);
    SimulatorOptions simulator;
    simulator.width = 160, simulator.height = 120, simulator.rate_hz = 5.0, simulator.speed_m_per_s = 0.8;
    FloorRuns floor;
    floor.rooms = n;
    floor.folder = work / ("rooms_" + std::to_string(n));
    SimulateInChild(GenerateFloorWorld(generated), floor.folder, simulator);
    floors.push_back(floor);
  }
  RunOptions sequential;
  sequential.read_ahead = 0;
  long largest = 0;
  for (int round = 0; round < kMaxScalingRuns; ++round) {
    for (FloorRuns& floor : floors) {
      if (round > 0 && floor.frames >= largest) continue;
      floor.Add(MeasureInChild(floor.folder, EstimatorKind::kRoomSlam, GraphMode::kRoom, scratch, sequential));
      if (round == 0) largest = std::max(largest, floor.frames);
      std::fprintf(stderr, "bench: %d rooms, per-room graphs, run %d: %.3f ms a frame\n", floor.rooms, floor.runs,
                   floor.PerFrame());  // progress for long runs
    }
  }
  bool global_left_out = false;
  for (FloorRuns& floor : floors) {
    if (floor.rooms > kMaxGlobalGraphRooms) {
      global_left_out = true;
      continue;
    }
    floor.global = MeasureInChild(floor.folder, EstimatorKind::kRoomSlam, GraphMode::kGlobal, scratch, sequential);
    std::fprintf(stderr, "bench: %d rooms, one global graph: %.3f ms a frame\n", floor.rooms,
                 floor.global.backend_per_frame_ms);
  }
  std::string report =
      "\n| rooms | frames | per-room runs | back-end per frame, per-room | global | ratio | largest graph, per-room | "
      "global | peak memory, per-room | global |\n| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  char line[512];
  for (const FloorRuns& floor : floors) {
    const Measured& r = floor.first;
    if (floor.rooms <= kMaxGlobalGraphRooms) {
      const Measured& g = floor.global;
      std::snprintf(line, sizeof(line), "| %d | %d | %d | %.3f ms | %.3f ms | %.1fx | %d | %d | %.1f MB | %.1f MB |\n",
                    floor.rooms, r.frames, floor.runs, floor.PerFrame(), g.backend_per_frame_ms,
                    g.backend_per_frame_ms / std::max(1e-9, floor.PerFrame()), r.largest_nodes, g.largest_nodes,
                    r.peak_rss_kb / 1024.0, g.peak_rss_kb / 1024.0);
    } else {
      std::snprintf(line, sizeof(line), "| %d | %d | %d | %.3f ms | left out | - | %d | - | %.1f MB | - |\n",
                    floor.rooms, r.frames, floor.runs, floor.PerFrame(), r.largest_nodes, r.peak_rss_kb / 1024.0);
    }
    report += line;
  }
  report += "\nEach floor's per-room runs were repeated until they covered as many frames as the largest floor "
            "(at most " + std::to_string(kMaxScalingRuns) + " runs), frames read in the main thread.\n";
  if (global_left_out) {
    std::snprintf(line, sizeof(line),
                  "\nThe global graph is left out above %d rooms: it re-optimises the whole map every time, "
                  "so its cost per frame grows with the map, and such a floor would take hours.\n",
                  kMaxGlobalGraphRooms);
    report += line;
  }
  if (floors.size() >= 2) {
    const FloorRuns& first = floors.front();
    const FloorRuns& last = floors.back();
    const int n0 = first.rooms, n1 = last.rooms;
    std::snprintf(line, sizeof(line),
                  "\nPer-room back-end per frame at %d rooms / at %d rooms: %.2fx. Peak memory grows %.3f MB "
                  "a room from %d rooms to %d.\n",
                  n1, n0, last.PerFrame() / std::max(1e-9, first.PerFrame()),
                  n1 == n0 ? 0.0 : (last.first.peak_rss_kb - first.first.peak_rss_kb) / 1024.0 / (n1 - n0), n0, n1);
    report += line;
  }
  return report;
}

}  // namespace

Command AddBenchCommand(CLI::App& parent) {
  auto* command = parent.add_subcommand(
      "bench", "baselines in the same run (odometry, per-room graphs, one global graph), where a run's time goes, "
               "and back-end scaling");
  struct Settings {
    std::string sequence, output, rooms, work, world = "demo";
    int width = 320, height = 240;
    double rate = 10.0;
    int rooms_per_corridor = GeneratedWorldOptions{}.rooms_per_corridor;
  };
  auto s = std::make_shared<Settings>();
  command->add_option("SEQ", s->sequence, "sequence folder (default: --world simulated at --width x --height, --rate)");
  command->add_option("--world", s->world, "the world simulated without SEQ: a bundled one's name or a world file")
      ->capture_default_str();
  command->add_option("--width", s->width, "its image width")->capture_default_str();
  command->add_option("--height", s->height, "its image height")->capture_default_str();
  command->add_option("--rate", s->rate, "its frame rate, Hz")->capture_default_str();
  command->add_option("--rooms", s->rooms, "also scale: generated floors with these room counts, e.g. 5,20,80,500");
  command->add_option("--rooms-per-corridor", s->rooms_per_corridor,
                      "the generated floors' corridors hold this many rooms each, joined end to end")
      ->capture_default_str();
  command->add_option("-o,--output", s->output, "write the report (markdown) here too");
  command->add_option("--work", s->work, "folder for simulated sequences (default: a temporary one, removed)");
  return {command, [s] {
            const std::vector<int> rooms = s->rooms.empty() ? std::vector<int>{} : ParseRooms(s->rooms);
            if (s->rooms_per_corridor < 1 || s->rooms_per_corridor > 1000) {
              throw InputError("--rooms-per-corridor", 0, "must be between 1 and 1000");
            }
            FileRoles roles;
            roles.InputFolder(s->sequence, SequenceFolderEntries(), "SEQ");
            if (s->sequence.empty() && fs::path(s->world).extension() == ".json") roles.Input(s->world, "--world");
            if (!s->output.empty()) roles.Output(s->output, "-o");
            roles.Check();
            // A given sequence is opened here first: a missing or malformed one is then an input
            // error of this process (exit 2), not a failure inside a measuring child.
            if (!s->sequence.empty()) Sequence::Open(s->sequence, {});
            const bool temporary = s->work.empty();
            const fs::path work = temporary ? fs::temp_directory_path() / ("roomslam-bench-" + std::to_string(getpid()))
                                            : fs::path(s->work);
            fs::create_directories(work);
            // The temporary folder goes however the bench ends (a failed run or bad input included).
            const std::unique_ptr<const fs::path, void (*)(const fs::path*)> remove_work(
                temporary ? &work : nullptr, [](const fs::path* folder) {
                  std::error_code ignored;
                  fs::remove_all(*folder, ignored);
                });
            std::string report;
            fs::path sequence = s->sequence;
            if (sequence.empty()) {
              SimulatorOptions simulator;
              simulator.width = s->width, simulator.height = s->height, simulator.rate_hz = s->rate;
              World world;
              if (fs::path(s->world).extension() == ".json") {
                world = LoadWorld(s->world);
              } else if (const auto bundled = FindBundledAsset("worlds/" + s->world + ".json")) {
                world = ParseWorld(std::string(*bundled), "worlds/" + s->world + ".json");
              } else {
                std::string known;
                for (const std::string_view name : BundledAssetNames()) {
                  const fs::path asset(name);
                  if (asset.parent_path() == "worlds") known += (known.empty() ? "" : ", ") + asset.stem().string();
                }
                throw InputError("--world", 0, "no bundled world '" + s->world + "' (bundled: " + known +
                                                   "; a world file's name ends in .json)");
              }
              sequence = work / fs::path(s->world).stem();
              const SimulationSummary sim = Simulate(world, sequence, simulator);
              char line[256];
              std::snprintf(line, sizeof(line), "Simulator: %d frames of the %s world at %dx%d, %.0f Hz, in %.1f s, %.0f frames per second.\n\n",
                            sim.frames, world.name.c_str(), s->width, s->height, s->rate, sim.seconds, sim.frames / sim.seconds);
              report += line;
            }
            report += "| " + sequence.filename().string() +
                      " | ATE | back-end total | back-end per frame | per optimisation | largest graph (nodes / edges) | chi2 / dof | frames per second | peak memory |\n";
            report += "| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
            const fs::path scratch = work / "outputs";
            const Measured odometry = MeasureInChild(sequence, EstimatorKind::kOdometry, GraphMode::kRoom, scratch);
            const Measured room = MeasureInChild(sequence, EstimatorKind::kRoomSlam, GraphMode::kRoom, scratch);
            const Measured global = MeasureInChild(sequence, EstimatorKind::kRoomSlam, GraphMode::kGlobal, scratch);
            report += Row("odometry alone", odometry) + Row("RoomSLAM, per-room graphs", room) +
                      Row("same front-end, one global graph", global);
            char line[512];
            std::snprintf(line, sizeof(line),
                          "\nFront-end (detection, cloud, walls, objects): %.0f frames per second (%.2f ms a frame). "
                          "Global graph / per-room back-end time: %.1fx.\n",
                          room.frames / (room.frontend_total_ms / 1000.0), room.frontend_total_ms / room.frames,
                          global.backend_total_ms / std::max(1e-9, room.backend_total_ms));
            report += line;
            report += StageTable(room);
            if (!rooms.empty()) report += ScalingReport(rooms, s->rooms_per_corridor, work, scratch);
            std::fputs(report.c_str(), stdout);
            if (!s->output.empty()) WriteFileAtomically(s->output, report);
          }};
}

}  // namespace roomslam::app
