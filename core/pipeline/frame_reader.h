#pragma once

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "core/io/image.h"
#include "core/io/sequence.h"

namespace roomslam {

// One frame's images as the reader decoded them, and how long that took.
struct DecodedFrame {
  const SequenceFrame* frame = nullptr;
  DepthImage depth;
  ColorImage color;
  double decode_ms = 0.0;  // reading and decoding, in the reader's thread
  double wait_ms = 0.0;    // how long Next() waited for it: the part the caller did not hide
};

// Reads and decodes a sequence's frames ahead of the SLAM core, in `threads` worker threads
// (frame k in worker k mod threads), into a ring of `capacity` frames: memory stays bounded (a
// worker waits while its frame's place in the ring is taken) and the images' buffers are reused.
// The frames come out in order, each exactly as Sequence::ReadDepth and ReadColor give it; an
// image that fails to read throws its InputError from Next() when its frame's turn comes, as the
// sequential loop would. capacity 0 decodes in the calling thread.
class FrameReader {
 public:
  FrameReader(const Sequence& sequence, std::size_t capacity, int threads = 1);
  ~FrameReader();  // stops the workers (frames not taken are dropped) and joins them
  FrameReader(const FrameReader&) = delete;
  FrameReader& operator=(const FrameReader&) = delete;

  // The next frame, or nullptr after the last one. The frame stays valid until the next call.
  const DecodedFrame* Next();

 private:
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  struct Slot {
    DecodedFrame decoded;
    std::exception_ptr error;
    std::size_t ready = kNone;  // the frame decoded into it, once it is
  };
  void Decode(std::size_t index, Slot* slot) const;
  void Work(std::size_t first, std::size_t stride);

  const Sequence& sequence_;
  std::vector<Slot> ring_;
  std::size_t next_ = 0;      // the frame Next() gives out next
  std::size_t released_ = 0;  // frames the caller is done with (all before next_ - 1)
  std::mutex mutex_;
  std::condition_variable changed_;
  bool stop_ = false;
  std::vector<std::thread> workers_;
};

}  // namespace roomslam
