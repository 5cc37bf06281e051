#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/flags.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/file_roles.h"
#include "core/io/bag.h"
#include "core/io/world.h"
#include "core/sim/simulator.h"

namespace roomslam::app {

namespace fs = std::filesystem;

Command AddSimulateCommand(CLI::App& parent) {
  auto* command = parent.add_subcommand(
      "simulate", "write a synthetic RGB-D sequence (TUM layout) for a roomslam-world/1 file");
  struct Settings {
    std::string world, output, bag, profile = "default";
    std::vector<std::string> profile_set;
    std::optional<double> camera_height, camera_pitch, camera_roll;
    bool list_parameters = false;
    SimulatorOptions options;
  };
  auto s = std::make_shared<Settings>();
  command->add_option("WORLD", s->world, "world file (roomslam-world/1 JSON)");
  command->add_option("-o,--output", s->output, "sequence folder to write");
  AddSeedFlag(command, &s->options.seed, "random seed");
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
  command->add_option("--profile", s->profile,
                      "sensor and scene models: default, or realistic (a Kinect v1 on a Pioneer among clutter "
                      "and people; docs/formats.md lists its parameters)")
      ->capture_default_str();
  command->add_option("--profile-set", s->profile_set,
                      "change parameters of the profile: name=value[,name=value...] (for example "
                      "detections.false_per_frame=1); repeatable");
  command->add_flag("--profile-parameters", s->list_parameters,
                    "print every profile parameter with its default and realistic value, and exit");
  command->add_option("--camera-height", s->camera_height, "camera height above the floor, m (default: the profile's, 1.0)");
  command->add_option("--camera-pitch", s->camera_pitch,
                      "camera pitch, degrees, positive = looking down (default: the profile's, 0)");
  command->add_option("--camera-roll", s->camera_roll,
                      "camera roll about its optical axis, degrees, positive = right side down (default: the "
                      "profile's, 0)");
  command->add_option("--bag", s->bag,
                      "also write the sequence as a ROS1 bag in the TUM fr2 pioneer layout (bz2 chunks, 32FC1 "
                      "depth, odometry on /pose at 10 Hz) and its detections, in the bag's times, beside it as "
                      "FILE.detections.txt");
  return {command, [s] {
    if (s->list_parameters) {
      std::fputs(ProfileParameterTable().c_str(), stdout);
      return;
    }
    if (s->world.empty() || s->output.empty()) throw InputError("simulate", 0, "needs WORLD and -o SEQ (see --help)");
    std::optional<SimulatorProfile> profile = NamedProfile(s->profile);
    if (!profile) throw InputError("--profile", 0, "unknown profile '" + s->profile + "' (default or realistic)");
    for (const std::string& assignments : s->profile_set) SetProfileParameters(assignments, &*profile);
    s->options.UseProfile(*profile);
    if (s->camera_height) s->options.camera_height_m = *s->camera_height;
    if (s->camera_pitch) s->options.camera_pitch_deg = *s->camera_pitch;
    if (s->camera_roll) s->options.camera_roll_deg = *s->camera_roll;
    const World world = LoadWorld(s->world);
    CheckSimulation(world, s->options);
    // The sequence, the bag and the bag's detections are one set: each is written in full before
    // any of them replaces what was there.
    const fs::path bag = s->bag, detections = bag.empty() ? fs::path() : fs::path(bag).replace_extension(".detections.txt");
    FileRoles roles;
    roles.Input(s->world, "WORLD");
    roles.OutputFolder(s->output, SequenceFolderEntries(), "-o");
    if (!bag.empty()) {
      roles.Output(bag, "--bag");
      roles.Output(detections, "--bag (its detections)");
    }
    roles.Check();
    std::vector<std::string> own = SequenceFolderEntries();
    for (std::string& entry : EntriesInside({bag, detections}, s->output)) own.push_back(std::move(entry));
    StagingFolder staging(s->output, own);
    const SimulationSummary summary = SimulateInto(world, staging.path(), s->options);
    std::printf("simulated %d frames (%.1f m, %d detections%s) of world '%s' at profile %s in %.1f s -> %s\n",
                summary.frames, summary.path_length_m, summary.detections,
                summary.clutter > 0 ? (", " + std::to_string(summary.clutter) + " clutter boxes").c_str() : "",
                world.name.c_str(), s->options.profile.name.c_str(), summary.seconds, s->output.c_str());
    if (bag.empty()) {
      staging.Commit();
      return;
    }
    // A bag inside the sequence folder is written into the staging folder with the rest.
    AtomicFile bag_file(staging.Place(bag)), detections_file(staging.Place(detections));
    BagWriteOptions options;
    options.detections_file = detections_file.temp_path();
    options.named_as = bag;
    WriteSequenceBag(Sequence::Open(staging.path(), {}), bag_file.temp_path(), options);
    const bool inside = !InsideFolder(bag, s->output).empty();
    if (inside) bag_file.Commit(), detections_file.Commit();  // into the staging folder, with the set
    staging.Commit();
    if (!inside) bag_file.Commit(), detections_file.Commit();
    std::printf("bag: %s, its detections: %s\n", bag.c_str(), detections.c_str());
  }, true};
}

}  // namespace roomslam::app
