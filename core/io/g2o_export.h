#pragma once

#include <filesystem>
#include <string>

#include "core/slam/slam_map.h"
#include "core/slam/slam_options.h"

namespace roomslam {

// The whole graph in g2o's text format, so that other tools can read and optimise it:
// VERTEX_SE2 for graph poses, VERTEX_XY for objects, VERTEX_LINE2D (theta rho) for real walls;
// EDGE_SE2 for odometry (and a visit's first pose against the one before it), EDGE_SE2_XY for
// object measurements, EDGE_SE2_LINE2D for wall measurements (theta rho, in the robot frame),
// each with its information matrix as g2o writes it (upper triangle, row by row). Ids: poses
// first, then walls, then objects.
std::string GraphToG2o(const SlamMap& map, const SlamOptions& options);
void WriteG2o(const std::filesystem::path& path, const SlamMap& map, const SlamOptions& options);

}  // namespace roomslam
