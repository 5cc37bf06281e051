#include "core/common/progress.h"

#include <unistd.h>

#include <cstdio>

namespace roomslam {

Progress::Progress(std::string label, long total)
    : label_(std::move(label)), total_(total), enabled_(::isatty(STDERR_FILENO) == 1) {}

Progress::~Progress() {
  if (enabled_) std::fprintf(stderr, "\r%s: %ld/%ld\n", label_.c_str(), total_, total_);
}

void Progress::Update(long done) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  std::fprintf(stderr, "\r%s: %ld/%ld", label_.c_str(), done, total_);
  std::fflush(stderr);
}

}  // namespace roomslam
