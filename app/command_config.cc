#include <cstdio>
#include <string>

#include "app/commands.h"
#include "core/slam/slam_options.h"

namespace roomslam::app {

Command AddConfigCommand(CLI::App& parent) {
  auto* command = parent.add_subcommand(
      "config", "print the effective configuration (the defaults, or FILE checked and completed)");
  auto file = std::make_shared<std::string>();
  command->add_option("--config", *file, "configuration file to check");
  return {command, [file] {
            const SlamOptions options = SlamOptions::Load(*file);
            std::fputs(options.ToJson().c_str(), stdout);
          }};
}

}  // namespace roomslam::app
