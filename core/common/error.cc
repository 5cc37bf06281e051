#include "core/common/error.h"

#include <cstdio>
#include <cstdlib>

namespace roomslam {
namespace {

std::string Locate(const std::string& file, int line) {
  std::string where = file;
  if (line > 0) where.append(":").append(std::to_string(line));
  return where;
}

}  // namespace

InputError::InputError(const std::string& file, int line, const std::string& message)
    : InputError(file, line, Locate(file, line) + ": " + message, true) {}

InputError InputError::AtKey(const std::string& file, const std::string& key,
                             const std::string& message) {
  return InputError(file, 0, file + ": key '" + key + "': " + message, true);
}

InputError::InputError(std::string file, int line, const std::string& what, bool)
    : std::runtime_error(what), file_(std::move(file)), line_(line) {}

void CheckFailed(const char* condition, const char* file, int line) {
  std::fprintf(stderr, "roomslam: internal error: %s:%d: check failed: %s\n", file, line, condition);
  std::abort();
}

}  // namespace roomslam
