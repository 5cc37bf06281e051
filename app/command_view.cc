#include <filesystem>
#include <string>

#include "app/commands.h"
#include "app/flags.h"
#include "core/common/error.h"
#include "core/common/interrupt.h"
#include "core/io/map_json.h"
#include "ui/key_script.h"
#include "ui/viewer.h"

namespace roomslam::app {

Command AddViewCommand(CLI::App& parent) {
  auto* command = parent.add_subcommand(
      "view", "step through a sequence in the interactive viewer, or replay a finished run's output folder");
  auto options = std::make_shared<ViewerOptions>();
  auto sequence = std::make_shared<std::string>();
  command->add_option("SEQ", options->sequence,
                      "sequence folder or ROS1 bag; or the output folder of a run (map.json, trajectory.txt and, "
                      "with run --history, history.jsonl), replayed without computing again")
      ->required();
  command->add_option("--sequence", *sequence,
                      "replaying a run: the sequence it read (default: the one its map.json names)");
  AddInputFlags(command, &options->sequence_options, &options->config);
  command->add_option("--screenshots", options->screenshots, "folder for the screenshot key's PNGs")
      ->capture_default_str();
  command->add_option_function<std::string>(
      "--keys", Validated("--keys", [options](const std::string& text) {
        ParseKeyScript(text);  // every name known, every pause and click in range
        options->keys = text;
      }),
      "keys to press, comma separated, one per tick (wait:S pauses; click:X/Y clicks at fractions of the window from "
      "its bottom left), e.g. \"space,wait:3,s,q\"");
  command->add_flag("--calibrate-floor", options->calibrate_floor,
                   "find the camera's height, pitch and roll from the floor before mapping (see calibrate)");
  command->add_option("--start", options->start_frame, "open at this frame (the ones before it are processed first)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  command->add_option("--width", options->width, "window width, pixels")->capture_default_str()->check(CLI::Range(160, 8192));
  command->add_option("--height", options->height, "window height, pixels")->capture_default_str()->check(CLI::Range(120, 8192));
  return {command,
          [options, sequence] {
            // A run's output folder: map.json and no frame list.
            const std::filesystem::path given = options->sequence;
            if (std::filesystem::is_directory(given) && std::filesystem::exists(given / "map.json") &&
                !std::filesystem::exists(given / "rgb.txt")) {
              options->replay = given;
              options->sequence = *sequence;
              if (options->sequence.empty()) {
                options->sequence = ReadMapJson(given / "map.json").source_sequence;
                if (options->sequence.empty()) {
                  throw InputError((given / "map.json").string(), 0,
                                   "names no sequence (a map of an older version): give --sequence");
                }
              }
            } else if (!sequence->empty()) {
              throw InputError("--sequence", 0, "is for replaying a run's output folder; " + given.string() + " is none");
            }
            RunViewer(*options);
            if (InterruptRequested()) throw Interrupted{InterruptSignal()};
          },
          true};
}

}  // namespace roomslam::app
