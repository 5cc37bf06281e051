#pragma once

#include <string>

namespace roomslam {

// The topics of a bag that roomslam reads; an empty one is found from the topics present (the
// TUM RGB-D pioneer and MIT Stata Center layouts, docs/formats.md).
struct BagTopics {
  std::string rgb, depth, info, odom, tf;
};

// `--topics rgb=/a,depth=/b,odom=/c,info=/d,tf=/e`: any subset, in any order. Throws InputError
// naming `--topics` for an unknown role or a malformed entry.
BagTopics ParseBagTopics(const std::string& text);

}  // namespace roomslam
