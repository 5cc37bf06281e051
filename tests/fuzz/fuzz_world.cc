// World files (roomslam-world/1), parsed and, when valid, written and parsed again: the two
// parses must agree.
#include "core/io/world.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace roomslam;
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::Expect([&] {
    const World world = ParseWorld(text, "world.json");
    const World again = ParseWorld(WorldToJson(world), "written.json");
    if (again.walls.size() != world.walls.size() || again.path.size() != world.path.size()) std::abort();
  });
  return 0;
}
