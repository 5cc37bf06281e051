// Simulates a small generated floor, maps it with RoomSLAM and checks the result against its
// ground truth: the installed core, used from outside roomslam's tree.
#include <cstdio>
#include <filesystem>

#include "core/eval/trajectory_error.h"
#include "core/frontend/object_detector.h"
#include "core/pipeline/run.h"
#include "core/sim/simulator.h"
#include "core/sim/world_generator.h"
#include "core/slam/room_slam.h"

int main(int argc, char** argv) {
  using namespace roomslam;
  if (argc != 2) {
    std::fprintf(stderr, "usage: map_a_floor SEQUENCE_FOLDER\n");
    return 2;
  }
  GeneratedWorldOptions floor;
  floor.rooms = 2;
  SimulatorOptions simulator;
  simulator.width = 80, simulator.height = 60, simulator.rate_hz = 5.0;
  Simulate(GenerateCorridorWorld(floor), argv[1], simulator);

  const Sequence sequence = Sequence::Open(argv[1], {});
  const SlamOptions options;
  RoomSlam slam(options, sequence.sensor(), MakeObjectDetector(options.detector, sequence));
  const RunResult result = RunEstimator(sequence, &slam);
  const double ate = ComputeAte(sequence.groundtruth(), TrajectoryInGroundTruthFrame(result, sequence.sensor())).rmse;
  const double odometry =
      ComputeAte(sequence.groundtruth(), TrajectoryInGroundTruthFrame(sequence, DeadReckoning(sequence))).rmse;
  std::printf("%zu frames, %zu rooms mapped, ATE %.4f m (odometry %.4f m)\n", result.frames.size(),
              result.map.rooms.size(), ate, odometry);
  return result.frames.size() > 50 && result.map.rooms.size() >= 2 && ate < 0.5 * odometry ? 0 : 1;
}
