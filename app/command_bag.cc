#include <cstdio>
#include <string>

#include "app/commands.h"
#include "app/flags.h"
#include "core/common/file_roles.h"
#include "core/io/bag.h"

namespace roomslam::app {

Command AddInfoCommand(CLI::App& parent) {
  auto* command = parent.add_subcommand("info", "list a ROS1 bag's topics and which ones roomslam reads");
  struct Settings {
    std::filesystem::path bag;
    SequenceOptions sequence;
  };
  auto s = std::make_shared<Settings>();
  command->add_option("BAG", s->bag, "ROS1 bag")->required();
  AddBagFlags(command, &s->sequence);
  return {command, [s] {
    std::fputs(FormatBagDescription(s->bag, DescribeBag(s->bag, s->sequence.topics)).c_str(), stdout);
  }};
}

Command AddImportCommand(CLI::App& parent) {
  auto* command = parent.add_subcommand(
      "import", "write a ROS1 bag as a sequence folder (TUM layout, odometry.txt, sequence.json)");
  struct Settings {
    std::filesystem::path bag, output;
    SequenceOptions sequence;
  };
  auto s = std::make_shared<Settings>();
  command->add_option("BAG", s->bag, "ROS1 bag")->required();
  command->add_option("-o,--output", s->output, "sequence folder to write")->required();
  AddCameraPresetFlag(command, &s->sequence.camera_preset,
                      "camera preset for a bag without camera_info: fr1, fr2, fr3, ros");
  AddBagFlags(command, &s->sequence);
  return {command, [s] {
    FileRoles roles;
    roles.Input(s->bag, "BAG");
    roles.Input(s->sequence.detections_file, "--detections");
    roles.OutputFolder(s->output, SequenceFolderEntries(), "-o");
    roles.Check();
    const Sequence sequence = Sequence::OpenBag(s->bag, s->sequence);
    WriteSequenceFolder(sequence, s->output);
    std::printf("imported %zu frames (%d colour images dropped: no depth image or odometry) -> %s\n",
                sequence.frames().size(), sequence.dropped_frames(), s->output.c_str());
    std::printf("camera: %s\n", sequence.sensor().description.c_str());
  }, true};
}

}  // namespace roomslam::app
