#include <cmath>
#include <cstdio>
#include <string>

#include "app/commands.h"
#include "app/map_exports.h"
#include "core/common/error.h"
#include "core/io/map_json.h"
#include "core/io/sequence.h"
#include "core/io/tum_trajectory.h"
#include "core/pipeline/map_cloud.h"

namespace roomslam::app {
namespace {

namespace fs = std::filesystem;

// The base poses of trajectory.txt, one for each of the sequence's frames from the first (as
// run wrote them); a line that matches no frame in turn is an error naming it.
std::vector<Pose2> FramePoses(const Sequence& sequence, const fs::path& trajectory_file, bool camera_frame) {
  const std::vector<StampedPose> trajectory = ReadTumTrajectory(trajectory_file);
  const auto& frames = sequence.frames();
  std::vector<Pose2> poses;
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    // trajectory.txt keeps 6 decimals of the frames' timestamps.
    if (i >= frames.size() || std::fabs(frames[i].timestamp - trajectory[i].timestamp) > 1e-5) {
      throw InputError(trajectory_file.string(), static_cast<int>(i) + 1,
                       "this pose's time matches no frame of the sequence in turn: was the run made from another "
                       "sequence? (give --sequence)");
    }
    const Eigen::Isometry3d base =
        camera_frame ? trajectory[i].pose * sequence.sensor().camera_in_base.inverse() : trajectory[i].pose;
    poses.push_back(ToPose2(base));
  }
  return poses;
}

}  // namespace

Command AddExportCommand(CLI::App& parent) {
  auto* command = parent.add_subcommand(
      "export", "write a finished run's map as a point cloud, an occupancy grid or GeoJSON");
  struct Settings {
    std::string output, sequence;
    SequenceOptions sequence_options;
    fs::path config;
    MapExports exports;
  };
  auto s = std::make_shared<Settings>();
  command->add_option("OUT", s->output, "the output folder of a run (map.json, trajectory.txt)")->required();
  command->add_option("--sequence", s->sequence,
                      "the sequence the run was made from, for --cloud (default: the one map.json names)");
  AddExportFlags(command, &s->exports);
  AddInputFlags(command, &s->sequence_options, &s->config);
  return {command, [s] {
            const MapExports& exports = s->exports;
            exports.Check();
            if (exports.Files().empty()) throw InputError("export", 0, "nothing to write: give --cloud, --grid or --geojson");
            const fs::path out = s->output;
            const MapSnapshot map = ReadMapJson(out / "map.json");
            const auto cloud = [&] {
              const std::string sequence_path = s->sequence.empty() ? map.source_sequence : s->sequence;
              if (sequence_path.empty()) {
                throw InputError((out / "map.json").string(), 0,
                                 "names no sequence (a map of an older version): give --sequence");
              }
              const Sequence sequence = Sequence::Open(sequence_path, s->sequence_options);
              const std::vector<Pose2> poses =
                  FramePoses(sequence, out / "trajectory.txt", map.source_trajectory_frame == "camera");
              return BuildMapCloud(sequence, poses, exports.cloud_options);
            };
            WriteMapExports(exports, map, cloud, [](const fs::path& path) { return path; });
            for (const fs::path& file : exports.Files()) std::printf("exported: %s\n", file.c_str());
          }};
}

}  // namespace roomslam::app
