// map.json (roomslam-map/1), as `floorplan` reads it; a map that reads is written and read again.
#include "core/io/map_json.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace roomslam;
  const auto path = fuzz::WriteInput(data, size, "map.json");
  fuzz::Expect([&] {
    const MapSnapshot map = ReadMapJson(path);
    WriteMapJson(fuzz::Scratch() / "again.json", map);
    const MapSnapshot again = ReadMapJson(fuzz::Scratch() / "again.json");
    if (again.rooms.size() != map.rooms.size() || again.objects.size() != map.objects.size()) std::abort();
  });
  return 0;
}
