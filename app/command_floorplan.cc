#include <cstdio>
#include <string>

#include "app/commands.h"
#include "core/common/error.h"
#include "core/common/file_roles.h"
#include "core/io/map_json.h"
#include "core/io/tum_trajectory.h"
#include "render/floorplan.h"

namespace roomslam::app {

Command AddFloorPlanCommand(CLI::App& parent) {
  auto* command = parent.add_subcommand("floorplan", "draw the floor plan of a saved map.json (PNG and SVG)");
  struct Settings {
    std::string map, output, svg, trajectory, title;
    double scale = 50.0;
  };
  auto s = std::make_shared<Settings>();
  command->add_option("MAP", s->map, "map.json (roomslam-map/1)")->required();
  command->add_option("-o,--output", s->output, "PNG to write")->required();
  command->add_option("--svg", s->svg, "SVG to write as well (default: the PNG's name with .svg)");
  command->add_option("--trajectory", s->trajectory, "trajectory.txt to draw (TUM format, map frame)");
  command->add_option("--title", s->title, "title (default: the map's file name)");
  command->add_option("--scale", s->scale, "pixels per metre")->capture_default_str();
  return {command, [s] {
            const std::filesystem::path svg = s->svg.empty()
                                                  ? std::filesystem::path(s->output).replace_extension(".svg")
                                                  : std::filesystem::path(s->svg);
            FileRoles roles;
            roles.Input(s->map, "MAP");
            roles.Input(s->trajectory, "--trajectory");
            roles.Output(s->output, "-o");
            roles.Output(svg, s->svg.empty() ? "-o (its SVG)" : "--svg");
            roles.Check();
            FloorPlanInput input;
            input.map = ReadMapJson(s->map);
            if (!s->trajectory.empty()) {
              for (const StampedPose& pose : ReadTumTrajectory(s->trajectory)) {
                input.estimate.push_back(pose.pose.translation().head<2>());
              }
            }
            input.title = s->title.empty() ? s->map : s->title;
            FloorPlanStyle style;
            if (!(s->scale > 1.0 && s->scale < 1000.0)) throw InputError("--scale", 0, "must be in (1, 1000)");
            style.pixels_per_metre = s->scale;
            WriteFloorPlan(s->output, svg, input, style);
            std::printf("floor plan: %s and %s\n", s->output.c_str(), svg.c_str());
          }};
}

}  // namespace roomslam::app
