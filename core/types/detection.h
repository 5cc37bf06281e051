#pragma once

#include <string>

namespace roomslam {

// A 2D object detection in image pixels (paper, Section III-C), from any detector.
struct Detection {
  std::string class_name;
  double score = 1.0;
  double x_min = 0, y_min = 0, x_max = 0, y_max = 0;
};

}  // namespace roomslam
