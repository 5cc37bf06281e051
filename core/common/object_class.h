#pragma once

#include <map>
#include <string>
#include <string_view>

namespace roomslam {

// The identity of an object class, independent of spelling: detectors and world files write COCO
// names in several ways ("dining table", "diningtable", "dining_table"; "tv", "tvmonitor"; the
// paper's Table 2 even has "pottedplane"). Two names denote the same class when their keys match.
std::string ObjectClassKey(std::string_view name);

// Whether `name` is one of the 80 COCO classes (assets/classes/coco.names) in any of the
// spellings above.
bool IsKnownObjectClass(std::string_view name);

// A class's typical footprint on the floor: its longer and its shorter side.
struct ClassFootprint {
  double length_m = 0.0;
  double width_m = 0.0;
  double MeanSide() const { return 0.5 * (length_m + width_m); }
};

// Footprints by class key (ObjectClassKey) from comma-separated "name:LENGTHxWIDTH" items, for
// example "bed:2.0x1.4,sofa:2.0x0.9"; "" gives none. Throws std::invalid_argument naming the
// item it cannot read (a missing name or size, a size that is not positive, a class twice).
std::map<std::string, ClassFootprint> ParseClassFootprints(std::string_view list);

// A stable colour for a class (RGB, 0-255), the same in every picture and in the simulator.
struct Rgb {
  unsigned char r = 0, g = 0, b = 0;
};
Rgb ObjectClassColor(std::string_view name);

}  // namespace roomslam
