#pragma once

#include <memory>
#include <vector>

#include "core/types/measurements.h"
#include "core/io/image.h"
#include "core/io/sensor.h"
#include "core/frontend/front_end_options.h"

namespace roomslam {

// The measuring half of the front-end (paper, Sections III-C and III-D): the depth image becomes
// an organised PCL point cloud in the robot base frame; walls come from RANSAC lines on sampled
// rows, objects from the points behind each detection box. PCL stays inside the .cc file.
class FrontEnd {
 public:
  FrontEnd(const FrontEndOptions& options, const SensorSetup& sensor);
  ~FrontEnd();
  FrontEnd(const FrontEnd&) = delete;
  FrontEnd& operator=(const FrontEnd&) = delete;

  // `cloud_step` > 0 also returns every cloud_step-th point (in both directions) for display.
  FrontEndOutput Process(const DepthImage& depth, const ColorImage& color,
                         const std::vector<Detection>& detections, int cloud_step = 0);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace roomslam
