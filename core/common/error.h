#pragma once

#include <stdexcept>
#include <string>

namespace roomslam {

// An error the user can cause: a missing file, a malformed line, a bad key, an image of the wrong
// kind. It names the file and, where one applies, the line or the key; main() turns it into exit
// status 2. Invariants of the program itself are not InputErrors: they abort with a message.
class InputError : public std::runtime_error {
 public:
  // `line` is 1-based; 0 means the error is about the file as a whole.
  InputError(const std::string& file, int line, const std::string& message);
  // An error about a key of a structured file (JSON): "file: key 'walls[2].height': message".
  static InputError AtKey(const std::string& file, const std::string& key,
                          const std::string& message);

  const std::string& file() const { return file_; }
  int line() const { return line_; }

 private:
  InputError(std::string file, int line, const std::string& what, bool);

  std::string file_;
  int line_ = 0;
};

// A broken invariant: a bug, never bad input. Prints the condition, file and line, and aborts.
[[noreturn]] void CheckFailed(const char* condition, const char* file, int line);

}  // namespace roomslam

// Checks an invariant that only a bug can break (an index into the map, a state the method
// guarantees), in every build type. Bad input is reported with InputError instead.
#define ROOMSLAM_CHECK(condition) \
  ((condition) ? static_cast<void>(0) : ::roomslam::CheckFailed(#condition, __FILE__, __LINE__))
