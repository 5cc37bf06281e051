#pragma once

#include <string>
#include <vector>

namespace roomslam {

// One step of a `view --keys` script: a key press, a pause, or a click at a window position.
struct KeyStep {
  enum class Kind { kKey, kWait, kClick };
  Kind kind = Kind::kKey;
  std::string key;           // kKey: the key's name as ViewerController::KeyNames() spells it
  double seconds = 0.0;      // kWait
  double x = 0.0, y = 0.0;   // kClick: fractions of the window's width and height from its bottom left
};

// Parses "space,wait:3,click:0.5/0.25,End,q". Key names are matched against
// ViewerController::KeyNames() regardless of case ("end" is End) and stored as spelt there; an
// unknown name, a pause that is no time from 0 to 3600 s, or a click outside the window throws
// InputError naming --keys, before the viewer opens anything.
std::vector<KeyStep> ParseKeyScript(const std::string& text);

}  // namespace roomslam
