#pragma once

#include <filesystem>
#include <string>

#include "core/slam/slam_map.h"
#include "core/slam/slam_options.h"

namespace roomslam {

// The whole graph in g2o's text format, for g2o's own tools (the `g2o` command line program
// with the slam2d and slam2d_addons types): VERTEX_SE2 for graph poses, VERTEX_XY for objects,
// VERTEX_LINE2D (theta rho) for real walls; EDGE_SE2 for odometry between consecutive graph
// poses, EDGE_SE2_XY for object measurements, EDGE_SE2_LINE2D for wall measurements (theta rho,
// in the robot frame), each with its information matrix as g2o reads it (upper triangle, row by
// row). Every edge is written in g2o's convention for its type, so that the error g2o computes
// for it, weighted by its information, is the residual roomslam minimised (before the robust
// loss). Ids: poses first, then walls, then objects; pose 0 is fixed.
std::string GraphToG2o(const SlamMap& map, const GraphOptions& options);
void WriteG2o(const std::filesystem::path& path, const SlamMap& map, const GraphOptions& options);

}  // namespace roomslam
