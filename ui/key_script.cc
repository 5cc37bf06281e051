#include "ui/key_script.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "core/common/error.h"
#include "core/common/text.h"
#include "ui/viewer_controller.h"

namespace roomslam {
namespace {

std::string Lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
  return text;
}

// A whole field as a finite number within [min, max].
bool ParseNumber(const std::string& text, double min, double max, double* value) {
  const char* end = text.data() + text.size();
  const auto [ptr, error] = std::from_chars(text.data(), end, *value);
  return error == std::errc() && ptr == end && std::isfinite(*value) && *value >= min && *value <= max;
}

std::string KnownNames() {
  std::string names;
  for (const std::string& name : ViewerController::KeyNames()) names += (names.empty() ? "" : " ") + name;
  return names;
}

}  // namespace

std::vector<KeyStep> ParseKeyScript(const std::string& text) {
  std::vector<KeyStep> steps;
  for (const std::string& item : SplitAtCommas(text)) {
    if (item.empty()) continue;
    KeyStep step;
    if (item.rfind("wait:", 0) == 0) {
      step.kind = KeyStep::Kind::kWait;
      if (!ParseNumber(item.substr(5), 0.0, 3600.0, &step.seconds)) {
        throw InputError("--keys", 0, "'" + item + "': wait:S waits S seconds, from 0 to 3600");
      }
    } else if (item.rfind("click:", 0) == 0) {
      step.kind = KeyStep::Kind::kClick;
      const std::string where = item.substr(6);
      const auto slash = where.find('/');
      if (slash == std::string::npos || !ParseNumber(where.substr(0, slash), 0.0, 1.0, &step.x) ||
          !ParseNumber(where.substr(slash + 1), 0.0, 1.0, &step.y)) {
        throw InputError("--keys", 0, "'" + item + "': click:X/Y clicks at X, Y fractions (0 to 1) of the window");
      }
    } else {
      const auto& names = ViewerController::KeyNames();
      const auto known = std::find_if(names.begin(), names.end(),
                                      [&](const std::string& name) { return Lower(name) == Lower(item); });
      if (known == names.end()) {
        throw InputError("--keys", 0, "unknown key '" + item + "' (keys: " + KnownNames() + "; wait:S; click:X/Y)");
      }
      step.key = *known;
    }
    steps.push_back(std::move(step));
  }
  return steps;
}

}  // namespace roomslam
