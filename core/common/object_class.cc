#include "core/common/object_class.h"

#include <array>
#include <cctype>
#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "core/common/assets.h"
#include "core/common/text.h"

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

std::map<std::string, ClassFootprint> ParseClassFootprints(std::string_view list) {
  std::map<std::string, ClassFootprint> footprints;
  if (list.find_first_not_of(' ') == std::string_view::npos) return footprints;
  for (const std::string& item : SplitAtCommas(list)) {
    const auto fail = [&](const std::string& why) {
      throw std::invalid_argument("'" + item + "': " + why + " (expected name:LENGTHxWIDTH in metres)");
    };
    const std::size_t colon = item.rfind(':');
    if (colon == std::string::npos) fail("no ':' between the class and its size");
    const std::string key = ObjectClassKey(item.substr(0, colon));
    if (key.empty()) fail("no class name");
    std::string size = item.substr(colon + 1);
    std::erase(size, ' ');
    const std::size_t times = size.find_first_of("xX");
    ClassFootprint f;
    std::size_t length_end = 0, width_end = 0;
    try {
      if (times == std::string::npos) throw std::invalid_argument("");
      const std::string length = size.substr(0, times), width = size.substr(times + 1);
      f.length_m = std::stod(length, &length_end);
      f.width_m = std::stod(width, &width_end);
      if (length_end != length.size() || width_end != width.size()) throw std::invalid_argument("");
    } catch (const std::logic_error&) {  // std::stod's invalid_argument and out_of_range
      fail("the size is not LENGTHxWIDTH");
    }
    if (!std::isfinite(f.length_m) || !std::isfinite(f.width_m) || f.length_m <= 0.0 || f.width_m <= 0.0) {
      fail("a side is not a positive number");
    }
    if (f.length_m < f.width_m) std::swap(f.length_m, f.width_m);
    if (!footprints.emplace(key, f).second) fail("the class is given twice");
  }
  return footprints;
}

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
