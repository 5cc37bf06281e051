#include <string>

#include "app/commands.h"
#include "core/common/error.h"
#include "ui/viewer.h"

namespace roomslam::app {

Command AddViewCommand(CLI::App& parent) {
  auto* command = parent.add_subcommand("view", "step through a sequence in the interactive viewer");
  auto options = std::make_shared<ViewerOptions>();
  command->add_option("SEQ", options->sequence, "sequence folder")->required();
  command->add_option("--config", options->config, "configuration file");
  command->add_option("--camera", options->sequence_options.camera_preset,
                      "camera preset for a folder without sequence.json");
  return {command, [options] { RunViewer(*options); }};
}

}  // namespace roomslam::app
