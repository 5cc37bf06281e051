#pragma once

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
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

// Writes history.jsonl a line at a time, keeping the map only where it changed.
class HistoryWriter {
 public:
  explicit HistoryWriter(const std::filesystem::path& path);
  // Throws std::runtime_error when the file cannot be written.
  void Add(HistoryFrame frame);
  void Close();

 private:
  std::filesystem::path path_;
  std::ofstream out_;
  std::string last_map_;
};

// Reads history.jsonl; every line must parse and frames must increase. Errors name the file and
// the line. Lines without a map share the map before them.
std::vector<HistoryFrame> ReadRunHistory(const std::filesystem::path& path);

}  // namespace roomslam
