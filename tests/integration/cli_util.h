#pragma once

// Runs the roomslam executable the way a user or an outside script would, with no X display.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace roomslam::testing {

struct Outcome {
  int status = -1;
  std::string output;  // stdout and stderr
};

// A command that has not ended after 10 minutes is stopped: a hang fails the test (status 124)
// instead of holding CTest until its own timeout.
// `prefix` goes before the executable: variables to set ("DISPLAY=:99"), or a shell that sets a
// limit first ("bash -c 'ulimit -v 540000; exec \"$0\" \"$@\"'").
inline Outcome RunRoomslam(const std::string& arguments, const std::string& prefix = "") {
  const std::string command = "timeout -k 10 600 env -u DISPLAY " + prefix + (prefix.empty() ? "" : " ") +
                              std::string(ROOMSLAM_BINARY) + " " + arguments + " 2>&1";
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

// The roomslam executable started in the background, its output in `log`.
class Process {
 public:
  Process(const std::vector<std::string>& arguments, const std::filesystem::path& log) {
    std::vector<std::string> argv = {ROOMSLAM_BINARY};
    argv.insert(argv.end(), arguments.begin(), arguments.end());
    std::vector<char*> pointers;
    for (std::string& a : argv) pointers.push_back(a.data());
    pointers.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    EXPECT_EQ(posix_spawn(&pid_, pointers[0], &actions, nullptr, pointers.data(), environ), 0);
    posix_spawn_file_actions_destroy(&actions);
  }
  pid_t pid() const { return pid_; }
  void Signal(int signal) const { ::kill(pid_, signal); }
  // The exit status as a shell reports it (128 + signal when killed by one).
  int Wait() {
    int status = 0;
    ::waitpid(pid_, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }

 private:
  pid_t pid_ = -1;
};

// Waits until `path` exists (the run has started writing), at most a minute.
inline bool WaitFor(const std::filesystem::path& path) {
  for (int i = 0; i < 60000; ++i) {
    if (std::filesystem::exists(path)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

}  // namespace roomslam::testing
