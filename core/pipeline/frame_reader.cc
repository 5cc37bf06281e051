#include "core/pipeline/frame_reader.h"

#include <algorithm>
#include <chrono>

namespace roomslam {

FrameReader::FrameReader(const Sequence& sequence, std::size_t capacity, int threads)
    : sequence_(sequence), ring_(std::max<std::size_t>(1, capacity)) {
  if (capacity == 0 || sequence.frames().empty()) return;
  const std::size_t count = std::clamp<std::size_t>(static_cast<std::size_t>(std::max(1, threads)), 1, capacity);
  for (std::size_t w = 0; w < count; ++w) workers_.emplace_back([this, w, count] { Work(w, count); });
}

FrameReader::~FrameReader() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  for (std::thread& worker : workers_) worker.join();
}

void FrameReader::Decode(std::size_t index, Slot* slot) const {
  const auto start = std::chrono::steady_clock::now();
  const SequenceFrame& frame = sequence_.frames()[index];
  slot->decoded.frame = &frame;
  slot->error = nullptr;
  try {
    sequence_.ReadDepth(frame, &slot->decoded.depth);
    sequence_.ReadColor(frame, &slot->decoded.color);
  } catch (...) {
    slot->error = std::current_exception();
  }
  slot->decoded.decode_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

void FrameReader::Work(std::size_t first, std::size_t stride) {
  const std::size_t frames = sequence_.frames().size();
  for (std::size_t index = first; index < frames; index += stride) {
    Slot& slot = ring_[index % ring_.size()];
    {
      // The slot is free once the frame that used it a turn of the ring ago is released.
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return stop_ || index < released_ + ring_.size(); });
      if (stop_) return;
    }
    Decode(index, &slot);
    {
      std::lock_guard lock(mutex_);
      slot.ready = index;
    }
    changed_.notify_all();
    if (slot.error) return;  // the caller stops at the first bad frame, as the loop does
  }
}

const DecodedFrame* FrameReader::Next() {
  const std::size_t frames = sequence_.frames().size();
  if (workers_.empty()) {  // capacity 0: in the calling thread
    if (next_ == frames) return nullptr;
    Slot& slot = ring_.front();
    Decode(next_++, &slot);
    if (slot.error) std::rethrow_exception(slot.error);
    slot.decoded.wait_ms = slot.decoded.decode_ms;  // nothing hides it
    return &slot.decoded;
  }
  const auto start = std::chrono::steady_clock::now();
  std::unique_lock lock(mutex_);
  released_ = next_;  // the frame given out before, if any, is done with
  changed_.notify_all();
  if (next_ == frames) return nullptr;
  Slot& slot = ring_[next_ % ring_.size()];
  changed_.wait(lock, [&] { return slot.ready == next_; });
  ++next_;
  if (slot.error) std::rethrow_exception(slot.error);
  slot.decoded.wait_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return &slot.decoded;
}

}  // namespace roomslam
