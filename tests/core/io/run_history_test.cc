#include "core/io/run_history.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include "core/common/error.h"
#include "tests/test_util.h"

namespace roomslam {
namespace {

std::shared_ptr<const MapSnapshot> MapWithObjects(int objects) {
  auto map = std::make_shared<MapSnapshot>();
  for (int i = 0; i < objects; ++i) map->objects.push_back({i, "chair", {1.0 * i, 2.0}, 0, 3});
  return map;
}

TEST(RunHistory, KeepsTheMapOnlyWhereItChangedAndReadsItBackForEveryFrame) {
  testing::TempDir dir;
  HistoryWriter writer(dir / "history.jsonl");
  const int objects[] = {1, 1, 2, 2, 2, 3};
  for (int i = 0; i < 6; ++i) {
    writer.Add({{i, 10.0 + 0.1 * i, Pose2(0.5 * i, 0.0, 0.1), 0, 3 + i, 2 * i, 0.5, 0.25}, MapWithObjects(objects[i])});
  }
  writer.Close();
  const std::string text = testing::ReadText(dir / "history.jsonl");
  int maps = 0;
  for (std::size_t at = text.find("\"map\""); at != std::string::npos; at = text.find("\"map\"", at + 1)) ++maps;
  EXPECT_EQ(maps, 3) << "three different maps";
  const std::vector<HistoryFrame> frames = ReadRunHistory(dir / "history.jsonl");
  ASSERT_EQ(frames.size(), 6u);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(frames[i].record.frame, i);
    EXPECT_DOUBLE_EQ(frames[i].record.timestamp, 10.0 + 0.1 * i);
    EXPECT_DOUBLE_EQ(frames[i].record.pose.x(), 0.5 * i);
    EXPECT_EQ(frames[i].record.nodes, 3 + i);
    ASSERT_TRUE(frames[i].map);
    EXPECT_EQ(static_cast<int>(frames[i].map->objects.size()), objects[i]) << i;
  }
  EXPECT_EQ(frames[3].map, frames[4].map) << "an unchanged map is shared, not copied";
}

// The lines are written in the writer's thread, more frames than it queues, in order.
TEST(RunHistory, ManyFramesAreWrittenInOrder) {
  testing::TempDir dir;
  HistoryWriter writer(dir / "history.jsonl");
  const int count = 5 * static_cast<int>(HistoryWriter::kQueuedFrames);
  for (int i = 0; i < count; ++i) writer.Add({{i, 0.1 * i, Pose2(), 0, 1, 0, 0.0, 0.0}, MapWithObjects(i / 50 + 1)});
  writer.Close();
  const std::vector<HistoryFrame> frames = ReadRunHistory(dir / "history.jsonl");
  ASSERT_EQ(static_cast<int>(frames.size()), count);
  for (int i = 0; i < count; ++i) {
    ASSERT_EQ(frames[i].record.frame, i);
    EXPECT_EQ(static_cast<int>(frames[i].map->objects.size()), i / 50 + 1);
  }
}

// A file that cannot take the lines (a full disk) fails the run, from Add or from Close.
TEST(RunHistory, AFullDiskIsAnError) {
  if (!std::filesystem::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  EXPECT_THROW(
      {
        HistoryWriter writer("/dev/full");
        for (int i = 0; i < 2000; ++i) writer.Add({{i, 0.1 * i, Pose2(), 0, 1, 0, 0.0, 0.0}, MapWithObjects(i % 7 + 1)});
        writer.Close();
      },
      std::runtime_error);
}

// Lines longer than the reader's block (a map of thousands of objects) read back whole, with or
// without a newline at the end.
TEST(RunHistory, ReadsLinesLongerThanItsBlock) {
  testing::TempDir dir;
  HistoryWriter writer(dir / "history.jsonl");
  for (int i = 0; i < 3; ++i) writer.Add({{i, 0.1 * i, Pose2(), 0, 1, 0, 0.0, 0.0}, MapWithObjects(1500 + i)});
  writer.Close();
  std::string text = testing::ReadText(dir / "history.jsonl");
  ASSERT_GT(text.size(), 3u * 65536u);
  for (const bool newline_at_end : {true, false}) {
    if (!newline_at_end) testing::WriteText(dir / "history.jsonl", text.substr(0, text.size() - 1));
    const std::vector<HistoryFrame> frames = ReadRunHistory(dir / "history.jsonl");
    ASSERT_EQ(frames.size(), 3u);
    EXPECT_EQ(frames[2].map->objects.size(), 1502u);
    EXPECT_EQ(frames[2].map->objects.back().id, 1501);
  }
}

// A FIFO would block the viewer's replay for ever: refused before it is read.
TEST(RunHistory, AFifoIsRefused) {
  testing::TempDir dir;
  ASSERT_EQ(::mkfifo((dir / "history.jsonl").c_str(), 0644), 0);
  try {
    ReadRunHistory(dir / "history.jsonl");
    ADD_FAILURE() << "a FIFO was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("history.jsonl: is not a regular file"), std::string::npos) << e.what();
  }
}

TEST(RunHistory, BadLinesNameTheFileAndLine) {
  testing::TempDir dir;
  const auto expect_error = [&](const std::string& text, const std::string& where) {
    testing::WriteText(dir / "h.jsonl", text);
    try {
      ReadRunHistory(dir / "h.jsonl");
      ADD_FAILURE() << "no error for " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
    }
  };
  const std::string line0 =
      R"({"frame":0,"timestamp":1,"pose":[0,0,0],"room":0,"nodes":1,"edges":0,"frontend_ms":1,"backend_ms":0,)"
      R"("map":{"format":"roomslam-map/1","rooms":[],"objects":[]}})";
  const std::string line1 = R"({"frame":1,"timestamp":2,"pose":[0,0,0],"room":0,"nodes":1,"edges":0,"frontend_ms":1,"backend_ms":0})";
  testing::WriteText(dir / "ok.jsonl", line0 + "\n" + line1 + "\n");
  EXPECT_EQ(ReadRunHistory(dir / "ok.jsonl").size(), 2u);
  expect_error(line0 + "\n{not json\n", "h.jsonl:2");
  expect_error(line0 + "\n" + line0 + "\n", "does not follow frame 0");
  expect_error(line1 + "\n", "the first line has no map");
  expect_error("", "holds no frames");
  expect_error(line0 + "\n" + R"({"frame":1,"timestamp":2,"pose":[0,0],"room":0,"nodes":1,"edges":0,"frontend_ms":1,"backend_ms":0})",
               "h.jsonl:2");
}

}  // namespace
}  // namespace roomslam
