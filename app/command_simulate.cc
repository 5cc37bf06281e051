#include <cstdio>
#include <string>

#include "app/commands.h"
#include "core/io/bag.h"
#include "core/io/world.h"
#include "core/sim/simulator.h"

namespace roomslam::app {

Command AddSimulateCommand(CLI::App& parent) {
  auto* command = parent.add_subcommand(
      "simulate", "write a synthetic RGB-D sequence (TUM layout) for a roomslam-world/1 file");
  struct Settings {
    std::string world, output, bag;
    SimulatorOptions options;
  };
  auto s = std::make_shared<Settings>();
  command->add_option("WORLD", s->world, "world file (roomslam-world/1 JSON)")->required();
  command->add_option("-o,--output", s->output, "sequence folder to write")->required();
  command->add_option("--seed", s->options.seed, "random seed")->capture_default_str();
  command->add_option("--rate", s->options.rate_hz, "frame rate, Hz")->capture_default_str();
  command->add_option("--speed", s->options.speed_m_per_s, "driving speed, m/s")->capture_default_str();
  command->add_option("--turn-rate", s->options.turn_rate_rad_per_s, "turning rate on the spot, rad/s")
      ->capture_default_str();
  command->add_option("--odom-noise", s->options.odometry_noise,
                      "scale of the odometry noise model (0 = noise-free)")->capture_default_str();
  command->add_option("--depth-noise", s->options.depth_noise,
                      "scale of the depth noise model (0 = noise-free)")->capture_default_str();
  command->add_option("--detection-noise", s->options.detection_noise,
                      "scale of the box jitter and miss rate (0 = perfect boxes)")->capture_default_str();
  command->add_option("--width", s->options.width, "image width, pixels")->capture_default_str();
  command->add_option("--height", s->options.height, "image height, pixels")->capture_default_str();
  command->add_option("--camera-height", s->options.camera_height_m, "camera height above the floor, m")
      ->capture_default_str();
  command->add_option("--camera-pitch", s->options.camera_pitch_deg, "camera pitch, degrees (positive = looking down)")
      ->capture_default_str();
  command->add_option("--camera-roll", s->options.camera_roll_deg,
                      "camera roll about its optical axis, degrees (positive = right side down)")
      ->capture_default_str();
  command->add_option("--bag", s->bag,
                      "also write the sequence as a ROS1 bag in the TUM fr2 pioneer layout (bz2 chunks, 32FC1 "
                      "depth, odometry on /pose at 10 Hz) and its detections, in the bag's times, beside it as "
                      "FILE.detections.txt");
  return {command, [s] {
    const World world = LoadWorld(s->world);
    const SimulationSummary summary = Simulate(world, s->output, s->options);
    std::printf("simulated %d frames (%.1f m, %d detections) of world '%s' in %.1f s -> %s\n",
                summary.frames, summary.path_length_m, summary.detections, world.name.c_str(),
                summary.seconds, s->output.c_str());
    if (!s->bag.empty()) {
      BagWriteOptions options;
      options.detections_file = std::filesystem::path(s->bag).replace_extension(".detections.txt");
      WriteSequenceBag(Sequence::Open(s->output, {}), s->bag, options);
      std::printf("bag: %s, its detections: %s\n", s->bag.c_str(), options.detections_file.c_str());
    }
  }};
}

}  // namespace roomslam::app
