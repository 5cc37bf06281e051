#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>

#include "core/io/sequence.h"

namespace roomslam::app {

// Each subcommand registers its options on `parent` and returns itself with the action to run
// when it is chosen.
// Actions throw InputError for bad input (exit 2) and std::exception for other failures (exit 1).
// An interruptible action stops on the first SIGINT or SIGTERM at its next step (writing what
// it has, or removing what it half-wrote) and main() exits with 128 + the signal; a second
// signal ends the process at once. Other actions keep the signals' default.
struct Command {
  CLI::App* app = nullptr;
  std::function<void()> action;
  bool interruptible = false;
};

// The flags of `run`, `demo` and `view` that say how to read a sequence and the method's
// configuration: --camera, --odometry, --config.
void AddInputFlags(CLI::App* command, SequenceOptions* sequence, std::filesystem::path* config);
// --detections and --topics, which `info` and `import` take too.
void AddBagFlags(CLI::App* command, SequenceOptions* sequence);

Command AddSimulateCommand(CLI::App& parent);
Command AddRunCommand(CLI::App& parent);
Command AddDemoCommand(CLI::App& parent);
Command AddEvalCommand(CLI::App& parent);
Command AddViewCommand(CLI::App& parent);
Command AddConfigCommand(CLI::App& parent);
Command AddFloorPlanCommand(CLI::App& parent);
Command AddPlotStatsCommand(CLI::App& parent);
Command AddBenchCommand(CLI::App& parent);
Command AddInfoCommand(CLI::App& parent);
Command AddImportCommand(CLI::App& parent);
Command AddCalibrateCommand(CLI::App& parent);
Command AddExportCommand(CLI::App& parent);

}  // namespace roomslam::app
