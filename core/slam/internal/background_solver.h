#pragma once

// Private to core/slam: the worker thread of backend.background.

#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>

#include "core/slam/room_graph.h"

namespace roomslam {

// Optimises one job at a time in a worker thread (backend.background, the viewer's mode).
class BackgroundSolver {
 public:
  BackgroundSolver();
  ~BackgroundSolver();
  BackgroundSolver(const BackgroundSolver&) = delete;
  BackgroundSolver& operator=(const BackgroundSolver&) = delete;

  bool Idle();
  void Submit(std::unique_ptr<GraphJob> job);
  // The finished job, if any; with `wait`, blocks until the submitted one is done.
  std::unique_ptr<GraphJob> TakeFinished(bool wait);

 private:
  void Loop();

  std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::unique_ptr<GraphJob> queued_, finished_;
  bool running_ = false, stop_ = false;
  std::thread thread_;
};

}  // namespace roomslam
