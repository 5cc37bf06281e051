#pragma once

// Runs the roomslam executable the way a user or an outside script would, with no X display.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>

namespace roomslam::testing {

struct Outcome {
  int status = -1;
  std::string output;  // stdout and stderr
};

// A command that has not ended after 10 minutes is stopped: a hang fails the test (status 124)
// instead of holding CTest until its own timeout.
inline Outcome RunRoomslam(const std::string& arguments) {
  const std::string command =
      "timeout -k 10 600 env -u DISPLAY " + std::string(ROOMSLAM_BINARY) + " " + arguments + " 2>&1";
  Outcome outcome;
  FILE* pipe = ::popen(command.c_str(), "r");
  char buffer[4096];
  while (const std::size_t n = std::fread(buffer, 1, sizeof(buffer), pipe)) outcome.output.append(buffer, n);
  const int status = ::pclose(pipe);
  outcome.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return outcome;
}

inline bool Contains(const Outcome& outcome, const std::string& text) {
  return outcome.output.find(text) != std::string::npos;
}

// The size and modification time of a file, as a name part: a rebuilt executable gets a new one.
inline std::string FileStamp(const std::filesystem::path& file) {
  return std::to_string(std::filesystem::file_size(file)) + "-" +
         std::to_string(std::filesystem::last_write_time(file).time_since_epoch().count());
}

// A folder of inputs that every process of a test suite reads (CTest runs each test in a process
// of its own, so SetUpTestSuite runs once per test): made once by `make` into an empty folder
// beside the executables, under a lock, and named by the stamps of the roomslam executable and of
// the test executable, so that a rebuild of either makes it again. `make` reports failures with
// gtest's macros; a fixture whose making failed is not kept. Tests must not write into it.
inline std::filesystem::path SharedFixture(const std::string& name,
                                           const std::function<void(const std::filesystem::path&)>& make) {
  namespace fs = std::filesystem;
  const fs::path root = fs::path(ROOMSLAM_BINARY).parent_path() / "test_fixtures";
  fs::create_directories(root);
  const std::string prefix = name + "-";
  const fs::path folder = root / (prefix + FileStamp(ROOMSLAM_BINARY) + "-" + FileStamp("/proc/self/exe"));
  const int lock = ::open((root / (name + ".lock")).c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644);
  if (lock < 0 || ::flock(lock, LOCK_EX) != 0) throw std::runtime_error("cannot lock the fixture " + name);
  if (!fs::exists(folder / ".complete")) {
    for (const auto& entry : fs::directory_iterator(root)) {  // an earlier build's, or a failed one
      if (entry.is_directory() && entry.path().filename().string().rfind(prefix, 0) == 0) fs::remove_all(entry.path());
    }
    fs::create_directories(folder);
    make(folder);
    if (!::testing::Test::HasFailure()) std::ofstream(folder / ".complete") << "made\n";
  }
  ::flock(lock, LOCK_UN);
  ::close(lock);
  return folder;
}

}  // namespace roomslam::testing
