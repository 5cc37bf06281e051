#include "core/common/atomic_file.h"

#include <gtest/gtest.h>

#include "tests/test_util.h"

namespace roomslam {
namespace {

using testing::ReadText;
using testing::TempDir;

TEST(AtomicFile, CommitReplacesTheFinalFile) {
  TempDir dir;
  testing::WriteText(dir / "out.txt", "old");
  WriteFileAtomically(dir / "out.txt", "new content");
  EXPECT_EQ(ReadText(dir / "out.txt"), "new content");
  // Nothing but the final file is left behind.
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) files += !!entry.exists();
  EXPECT_EQ(files, 1);
}

TEST(AtomicFile, AnUncommittedFileLeavesNoTrace) {
  TempDir dir;
  testing::WriteText(dir / "out.png", "previous picture");
  {
    AtomicFile file(dir / "out.png");
    EXPECT_EQ(file.temp_path().extension(), ".png");  // writers that pick a format by extension
    testing::WriteText(file.temp_path(), "half writ");
  }  // destroyed without Commit(), as when an exception unwinds
  EXPECT_EQ(ReadText(dir / "out.png"), "previous picture");
  EXPECT_FALSE(std::filesystem::exists(AtomicFile(dir / "out.png").temp_path()));
}

TEST(AtomicFile, CommitWithoutContentThrows) {
  TempDir dir;
  AtomicFile file(dir / "never.txt");
  EXPECT_THROW(file.Commit(), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(dir / "never.txt"));
}

}  // namespace
}  // namespace roomslam
