#include "core/common/object_class.h"

#include <array>
#include <cctype>
#include <cmath>
#include <set>
#include <sstream>
#include <utility>

#include "core/common/assets.h"

namespace roomslam {
namespace {

// Names used for the same class by COCO's official list, Darknet's coco.names and the paper.
constexpr std::array<std::pair<std::string_view, std::string_view>, 8> kAliases = {{
    {"tv", "tvmonitor"},
    {"couch", "sofa"},
    {"pottedplane", "pottedplant"},
    {"airplane", "aeroplane"},
    {"motorcycle", "motorbike"},
    {"hairdryer", "hairdrier"},
    {"mobilephone", "cellphone"},
    {"monitor", "tvmonitor"},
}};

const std::set<std::string>& KnownKeys() {
  static const std::set<std::string> keys = [] {
    std::set<std::string> result;
    std::istringstream names{std::string(BundledAsset("classes/coco.names"))};
    for (std::string line; std::getline(names, line);) {
      if (!line.empty()) result.insert(ObjectClassKey(line));
    }
    return result;
  }();
  return keys;
}

}  // namespace

std::string ObjectClassKey(std::string_view name) {
  std::string key;
  for (const char c : name) {
    if (c == ' ' || c == '_' || c == '-') continue;
    key += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  for (const auto& [alias, canonical] : kAliases) {
    if (key == alias) return std::string(canonical);
  }
  return key;
}

bool IsKnownObjectClass(std::string_view name) { return KnownKeys().count(ObjectClassKey(name)) > 0; }

Rgb ObjectClassColor(std::string_view name) {
  // FNV-1a of the key picks a hue; saturation and value stay fixed so every class stays readable
  // on white paper and on the simulator's grey walls.
  std::uint32_t hash = 2166136261u;
  for (const char c : ObjectClassKey(name)) {
    hash = (hash ^ static_cast<unsigned char>(c)) * 16777619u;
  }
  const double hue = static_cast<double>(hash % 360u) / 60.0;
  const double saturation = 0.75, value = 0.85;
  const double chroma = value * saturation;
  const double x = chroma * (1.0 - std::fabs(std::fmod(hue, 2.0) - 1.0));
  double r = 0, g = 0, b = 0;
  switch (static_cast<int>(hue)) {
    case 0: r = chroma; g = x; break;
    case 1: r = x; g = chroma; break;
    case 2: g = chroma; b = x; break;
    case 3: g = x; b = chroma; break;
    case 4: r = x; b = chroma; break;
    default: r = chroma; b = x; break;
  }
  const double m = value - chroma;
  auto to_byte = [m](double channel) {
    return static_cast<unsigned char>(std::lround(255.0 * (channel + m)));
  };
  return {to_byte(r), to_byte(g), to_byte(b)};
}

}  // namespace roomslam
