#include "core/io/run_history.h"

#include <cstring>
#include <stdexcept>

#include "core/common/error.h"
#include "core/common/input_file.h"
#include "core/io/internal/map_json_value.h"
#include "core/io/json_util.h"
#include "core/io/text_table.h"

namespace roomslam {

using json_util::Json;
using json_util::JsonNode;

HistoryWriter::HistoryWriter(const std::filesystem::path& path) : path_(path), out_(path, std::ios::binary) {
  if (!out_) throw std::runtime_error("could not write " + path.string());
  worker_ = std::thread([this] { Work(); });
}

HistoryWriter::~HistoryWriter() {
  {
    std::lock_guard lock(mutex_);
    queue_.clear();
    closing_ = true;
  }
  changed_.notify_all();
  if (worker_.joinable()) worker_.join();
}

void HistoryWriter::RethrowFailure() {
  if (!failure_.empty()) throw std::runtime_error(failure_);
}

void HistoryWriter::Add(HistoryFrame frame) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return queue_.size() < kQueuedFrames || !failure_.empty(); });
  RethrowFailure();
  queue_.push_back(std::move(frame));
  lock.unlock();
  changed_.notify_all();
}

void HistoryWriter::Close() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  if (worker_.joinable()) worker_.join();
  std::lock_guard lock(mutex_);
  RethrowFailure();
  out_.close();
  if (!out_) throw std::runtime_error("could not write " + path_.string());
}

void HistoryWriter::Work() {
  std::unique_lock lock(mutex_);
  while (true) {
    changed_.wait(lock, [&] { return closing_ || !queue_.empty(); });
    if (queue_.empty()) return;  // closing, all written
    HistoryFrame frame = std::move(queue_.front());
    queue_.pop_front();
    lock.unlock();
    changed_.notify_all();  // room in the queue
    std::string failure;
    try {
      Write(frame);
    } catch (const std::exception& error) {
      failure = error.what();
    }
    lock.lock();
    if (!failure.empty()) {
      failure_ = failure;
      queue_.clear();
      changed_.notify_all();
      return;
    }
  }
}

void HistoryWriter::Write(const HistoryFrame& frame) {
  const FrameRecord& r = frame.record;
  Json line = {{"frame", r.frame},
               {"timestamp", r.timestamp},
               {"pose", {r.pose.x(), r.pose.y(), r.pose.theta()}},
               {"room", r.room},
               {"nodes", r.nodes},
               {"edges", r.edges},
               {"frontend_ms", r.frontend_ms},
               {"backend_ms", r.backend_ms}};
  if (frame.map) {
    Json map = MapToJsonValue(*frame.map);
    std::string text = map.dump();
    if (text != last_map_) {
      line["map"] = std::move(map);
      last_map_ = std::move(text);
    }
  }
  out_ << line.dump() << '\n';
  if (!out_) throw std::runtime_error("could not write " + path_.string());
}

namespace {

// The lines of an input file, read in blocks. A line is one frame's record and map: at most
// kMaxMapFileBytes.
class LineReader {
 public:
  explicit LineReader(InputFile* in) : in_(in) {}
  // The next line without its newline; false at the end of the file.
  bool Next(int number, std::string* line) {
    line->clear();
    for (;;) {
      if (next_ == end_) {
        end_ = in_->Read(buffer_, sizeof(buffer_));
        next_ = 0;
        if (end_ == 0) return !line->empty();
      }
      const char* start = buffer_ + next_;
      const char* newline = static_cast<const char*>(std::memchr(start, '\n', end_ - next_));
      const std::size_t count = newline ? static_cast<std::size_t>(newline - start) : end_ - next_;
      if (line->size() + count > kMaxMapFileBytes) {
        throw InputError(in_->path().string(), number, "a line longer than " + FormatMiB(kMaxMapFileBytes));
      }
      line->append(start, count);
      next_ += count + (newline ? 1 : 0);
      if (newline) return true;
    }
  }

 private:
  InputFile* in_;
  char buffer_[65536];
  std::size_t next_ = 0, end_ = 0;
};

}  // namespace

std::vector<HistoryFrame> ReadRunHistory(const std::filesystem::path& path) {
  InputFile file(path, kMaxHistoryFileBytes);
  LineReader in(&file);
  std::vector<HistoryFrame> frames;
  std::string text;
  for (int number = 1; in.Next(number, &text); ++number) {
    if (text.empty()) continue;
    const std::string label = path.string() + ":" + std::to_string(number);
    const JsonNode line = JsonNode::Parse(text, label);
    if (!line.IsObject()) line.Fail("expected a JSON object");
    HistoryFrame frame;
    FrameRecord& r = frame.record;
    r.frame = line["frame"].Integer();
    r.timestamp = line["timestamp"].NumberIn(-kMaxTimestampS, kMaxTimestampS);
    const JsonNode pose = line["pose"];
    if (pose.size() != 3) pose.Fail("a pose is [x, y, theta]");
    r.pose = Pose2(pose.at(0).NumberIn(-kMaxPositionM, kMaxPositionM), pose.at(1).NumberIn(-kMaxPositionM, kMaxPositionM),
                   pose.at(2).NumberIn(-kMaxAngleRad, kMaxAngleRad));
    r.room = line["room"].Integer();
    r.nodes = line["nodes"].Integer();
    r.edges = line["edges"].Integer();
    r.frontend_ms = line["frontend_ms"].NonNegativeNumber();
    r.backend_ms = line["backend_ms"].NonNegativeNumber();
    if (!frames.empty() && r.frame <= frames.back().record.frame) {
      throw InputError(path.string(), number, "frame " + std::to_string(r.frame) + " does not follow frame " +
                                                  std::to_string(frames.back().record.frame));
    }
    if (const auto map = line.Find("map")) {
      frame.map = std::make_shared<const MapSnapshot>(MapFromJsonNode(*map));
    } else if (!frames.empty()) {
      frame.map = frames.back().map;
    } else {
      throw InputError(path.string(), number, "the first line has no map");
    }
    frames.push_back(std::move(frame));
  }
  if (frames.empty()) throw InputError(path.string(), 0, "holds no frames");
  return frames;
}

}  // namespace roomslam
