#pragma once

#include <condition_variable>
#include <deque>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/types/frame_record.h"
#include "core/types/map_snapshot.h"

namespace roomslam {

// One frame of a run as `run --history` records it in `history.jsonl` (docs/formats.md): what
// stats.csv says of the frame, the pose known online, and the map after the frame when it
// changed since the line before (the first line always has one).
struct HistoryFrame {
  FrameRecord record;
  // Shared between the lines that have the same map.
  std::shared_ptr<const MapSnapshot> map;
};

// Writes history.jsonl a line at a time, keeping the map only where it changed. The lines are
// made and written in a thread of the writer's own, off the run's hot path; at most
// kQueuedFrames wait for it (Add waits while that many do).
class HistoryWriter {
 public:
  static constexpr std::size_t kQueuedFrames = 64;

  explicit HistoryWriter(const std::filesystem::path& path);
  ~HistoryWriter();  // without Close(): stops the thread, and what was queued is not written
  HistoryWriter(const HistoryWriter&) = delete;
  HistoryWriter& operator=(const HistoryWriter&) = delete;

  // Throws std::runtime_error when the file could not be written (an earlier frame's failure).
  void Add(HistoryFrame frame);
  // Writes what is queued and closes the file; throws as Add does.
  void Close();

 private:
  void Write(const HistoryFrame& frame);
  void Work();
  void RethrowFailure();  // with mutex_ held

  std::filesystem::path path_;
  std::ofstream out_;
  std::string last_map_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<HistoryFrame> queue_;
  bool closing_ = false;
  std::string failure_;  // why writing failed, once it has
  std::thread worker_;
};

// Reads history.jsonl; every line must parse and frames must increase. Errors name the file and
// the line. Lines without a map share the map before them.
std::vector<HistoryFrame> ReadRunHistory(const std::filesystem::path& path);

}  // namespace roomslam
