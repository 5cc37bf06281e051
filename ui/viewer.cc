#include "ui/viewer.h"

#include <stdexcept>

namespace roomslam {

void RunViewer(const ViewerOptions& options) {
  // Open the sequence first so that bad input is reported as such (exit 2).
  (void)Sequence::Open(options.sequence, options.sequence_options);
  throw std::runtime_error(
      "the interactive viewer is not built yet (issue 4); use `roomslam run` for headless output");
}

}  // namespace roomslam
