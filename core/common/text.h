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

}  // namespace roomslam
