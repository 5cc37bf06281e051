#include <string>

#include "app/commands.h"
#include "core/common/error.h"
#include "core/common/interrupt.h"
#include "ui/viewer.h"

namespace roomslam::app {

Command AddViewCommand(CLI::App& parent) {
  auto* command = parent.add_subcommand("view", "step through a sequence in the interactive viewer");
  auto options = std::make_shared<ViewerOptions>();
  command->add_option("SEQ", options->sequence, "sequence folder")->required();
  AddInputFlags(command, &options->sequence_options, &options->config);
  command->add_option("--screenshots", options->screenshots, "folder for the screenshot key's PNGs")
      ->capture_default_str();
  command->add_option("--keys", options->keys,
                      "keys to press, comma separated, one per tick (wait:S pauses), e.g. "
                      "\"space,wait:3,s,q\"");
  command->add_flag("--calibrate-floor", options->calibrate_floor,
                   "find the camera's height, pitch and roll from the floor before mapping (see calibrate)");
  command->add_option("--width", options->width, "window width, pixels")->capture_default_str();
  command->add_option("--height", options->height, "window height, pixels")->capture_default_str();
  return {command,
          [options] {
            RunViewer(*options);
            if (InterruptRequested()) throw Interrupted{InterruptSignal()};
          },
          true};
}

}  // namespace roomslam::app
