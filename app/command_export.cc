#include <cstdio>
#include <string>

#include "app/commands.h"
#include "app/map_exports.h"
#include "app/run_job.h"
#include "core/common/error.h"
#include "core/common/file_roles.h"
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
            // The run's own files are its outputs, and this command's inputs.
            FileRoles roles;
            roles.InputFolder(out, RunOutputEntries(), "the run's output set OUT");
            if (!exports.cloud.empty()) {
              if (!s->sequence.empty()) roles.InputFolder(s->sequence, SequenceFolderEntries(), "--sequence");
              roles.Input(s->sequence_options.odometry_file, "--odometry");
            }
            for (const auto& [file, flag] : exports.FilesWithFlags()) roles.Output(file, flag);
            roles.Check();
            const MapSnapshot map = ReadMapJson(out / "map.json");
            const auto cloud = [&] {
              const std::string sequence_path = s->sequence.empty() ? map.source_sequence : s->sequence;
              if (sequence_path.empty()) {
                throw InputError((out / "map.json").string(), 0,
                                 "names no sequence (a map of an older version): give --sequence");
              }
              if (s->sequence.empty()) {  // the one map.json names: checked as --sequence is
                FileRoles named;
                named.InputFolder(sequence_path, SequenceFolderEntries(), "the sequence map.json names");
                for (const auto& [file, flag] : exports.FilesWithFlags()) named.Output(file, flag);
                named.Check();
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
