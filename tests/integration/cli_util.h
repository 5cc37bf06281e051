#pragma once

// Runs the roomslam executable the way a user or an outside script would, with no X display.

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace roomslam::testing {

struct Outcome {
  int status = -1;
  std::string output;  // stdout and stderr
};

inline Outcome RunRoomslam(const std::string& arguments) {
  const std::string command = "env -u DISPLAY " + std::string(ROOMSLAM_BINARY) + " " + arguments + " 2>&1";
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

}  // namespace roomslam::testing
