#include "core/slam/internal/background_solver.h"

namespace roomslam {

BackgroundSolver::BackgroundSolver() : thread_([this] { Loop(); }) {}

BackgroundSolver::~BackgroundSolver() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

bool BackgroundSolver::Idle() {
  std::lock_guard lock(mutex_);
  return !queued_ && !running_ && !finished_;
}

void BackgroundSolver::Submit(std::unique_ptr<GraphJob> job) {
  {
    std::lock_guard lock(mutex_);
    queued_ = std::move(job);
  }
  wake_.notify_all();
}

std::unique_ptr<GraphJob> BackgroundSolver::TakeFinished(bool wait) {
  std::unique_lock lock(mutex_);
  if (wait) done_.wait(lock, [this] { return !queued_ && !running_; });
  return std::move(finished_);
}

void BackgroundSolver::Loop() {
  std::unique_lock lock(mutex_);
  while (true) {
    wake_.wait(lock, [this] { return stop_ || queued_; });
    if (stop_) return;
    std::unique_ptr<GraphJob> job = std::move(queued_);
    running_ = true;
    lock.unlock();
    job->Solve();
    lock.lock();
    running_ = false;
    finished_ = std::move(job);
    done_.notify_all();
  }
}

}  // namespace roomslam
