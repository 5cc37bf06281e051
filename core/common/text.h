#pragma once

#include <algorithm>
#include <string>
#include <string_view>
#include <vector>

namespace roomslam {

// The fields of comma-separated text, empty ones included: "a,,b" gives a, "", b and "" gives
// one empty field.
inline std::vector<std::string> SplitAtCommas(std::string_view text) {
  std::vector<std::string> fields;
  for (std::size_t from = 0; from <= text.size();) {
    const std::size_t comma = std::min(text.find(',', from), text.size());
    fields.emplace_back(text.substr(from, comma - from));
    from = comma + 1;
  }
  return fields;
}

// A path short enough to quote in a message: a path of thousands of characters (a mistake, or a
// crafted index file) is cut in its middle.
inline std::string ShortPath(std::string_view path) {
  constexpr std::size_t kHead = 60, kTail = 40;
  if (path.size() <= kHead + kTail + 3) return std::string(path);
  return std::string(path.substr(0, kHead)) + "..." + std::string(path.substr(path.size() - kTail)) + " (" +
         std::to_string(path.size()) + " characters)";
}

}  // namespace roomslam
