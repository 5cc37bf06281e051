#include "core/common/atomic_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>

#include "core/common/error.h"
#include "core/common/output_lock.h"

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

namespace fs = std::filesystem;

std::vector<std::string> Entries(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(StagingFolder, ReplacesTheWholeSetOnlyOnCommit) {
  TempDir dir;
  testing::WriteText(dir / "out" / "map.json", "previous");
  testing::WriteText(dir / "out" / "stats.csv", "previous");
  {
    StagingFolder staging(dir / "out", {"map.json", "stats.csv", "trajectory.txt"});
    testing::WriteText(staging.path() / "map.json", "new");
    EXPECT_EQ(ReadText(dir / "out" / "map.json"), "previous");  // until Commit, the old set whole
  }  // destroyed uncommitted: the staging folder goes, the old set stays
  EXPECT_EQ(Entries(dir / "out"), (std::vector<std::string>{"map.json", "stats.csv"}));
  EXPECT_EQ(Entries(dir.path()), (std::vector<std::string>{".out.lock", "out"}));
  {
    StagingFolder staging(dir / "out/", {"map.json", "stats.csv", "trajectory.txt"});  // the same output
    testing::WriteText(staging.path() / "map.json", "new");
    testing::WriteText(staging.path() / "trajectory.txt", "new");
    staging.Commit();
  }
  // The new set replaces the old one as a whole: the old stats.csv is gone with it.
  EXPECT_EQ(Entries(dir / "out"), (std::vector<std::string>{"map.json", "trajectory.txt"}));
  EXPECT_EQ(ReadText(dir / "out" / "map.json"), "new");
  EXPECT_EQ(Entries(dir.path()), (std::vector<std::string>{".out.lock", "out"}));
}

TEST(StagingFolder, CleansWhatKilledWritersLeftAndReplacesTheWholeSet) {
  TempDir dir;
  testing::WriteText(dir / "out" / "sequence" / "rgb.txt", "an older set's");
  testing::WriteText(dir / ".out.tmp-999999" / "map.json", "a killed run's");
  StagingFolder staging(dir / "out", {"map.json", "sequence"});
  EXPECT_FALSE(fs::exists(dir / ".out.tmp-999999"));
  testing::WriteText(staging.path() / "sequence" / "rgb.txt", "new");
  testing::WriteText(staging.path() / "map.json", "new");
  staging.Commit();
  EXPECT_EQ(Entries(dir / "out"), (std::vector<std::string>{"map.json", "sequence"}));
  EXPECT_EQ(ReadText(dir / "out" / "sequence" / "rgb.txt"), "new");
}

TEST(StagingFolder, RefusesFilesAndFoldersItDidNotWrite) {
  TempDir dir;
  testing::WriteText(dir / "file", "x");
  EXPECT_THROW(StagingFolder(dir / "file", {"map.json"}), InputError);
  testing::WriteText(dir / "home" / "thesis.tex", "precious");
  try {
    StagingFolder staging(dir / "home", {"map.json"});
    ADD_FAILURE() << "replaced a folder of somebody else's files";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("holds 'thesis.tex'"), std::string::npos) << error.what();
  }
  EXPECT_EQ(ReadText(dir / "home" / "thesis.tex"), "precious");
  EXPECT_EQ(Entries(dir.path()), (std::vector<std::string>{"file", "home"}));  // not even a lock file
}

TEST(OutputLock, ASecondHolderIsRefusedWithTheFirstOnesPid) {
  TempDir dir;
  // flock locks belong to the open file, so a second open in this process conflicts as another
  // process's would.
  OutputLock first(dir / "out");
  try {
    OutputLock second(dir / "out");
    ADD_FAILURE() << "two holders";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("(pid " + std::to_string(::getpid()) + ")"), std::string::npos)
        << error.what();
  }
  OutputLock other(dir / "other");  // another output is free
}

}  // namespace
}  // namespace roomslam
