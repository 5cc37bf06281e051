#include <cstdio>
#include <string>

#include "app/commands.h"
#include "app/map_exports.h"
#include "core/common/error.h"
#include "core/io/map_json.h"
#include "core/io/sequence.h"
#include "core/pipeline/map_cloud.h"
#include "core/pipeline/run.h"

namespace roomslam::app {

namespace fs = std::filesystem;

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
                  ReadRunTrajectory(sequence, out / "trajectory.txt", map.source_trajectory_frame == "camera");
              return BuildMapCloud(sequence, poses, exports.cloud_options);
            };
            WriteMapExports(exports, map, cloud, [](const fs::path& path) { return path; });
            for (const fs::path& file : exports.Files()) std::printf("exported: %s\n", file.c_str());
          }};
}

}  // namespace roomslam::app
