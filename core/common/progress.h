#pragma once

#include <chrono>
#include <string>

namespace roomslam {

// A one-line progress counter on stderr, shown only when stderr is a terminal (so logs and CI
// output stay clean), redrawn at most ten times a second.
class Progress {
 public:
  Progress(std::string label, long total);
  ~Progress();
  void Update(long done);

 private:
  std::string label_;
  long total_;
  bool enabled_;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace roomslam
