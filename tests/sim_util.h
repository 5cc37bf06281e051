#pragma once

// A small simulated sequence of the box world (tests/test_util.h), for tests that need one.

#include <filesystem>

#include "core/io/world.h"
#include "core/sim/simulator.h"
#include "tests/test_util.h"

namespace roomslam::testing {

inline void SimulateBoxWorld(const std::filesystem::path& folder, int width, int height, double rate_hz) {
  SimulatorOptions options;
  options.width = width;
  options.height = height;
  options.rate_hz = rate_hz;
  Simulate(ParseWorld(kBoxWorldJson, "box.json"), folder, options);
}

}  // namespace roomslam::testing
