#pragma once

#include <filesystem>

#include "core/io/sequence.h"

namespace roomslam {

struct ViewerOptions {
  std::filesystem::path sequence;
  std::filesystem::path config;
  SequenceOptions sequence_options;
};

// Opens the interactive viewer on a sequence and returns when its window is closed.
void RunViewer(const ViewerOptions& options);

}  // namespace roomslam
