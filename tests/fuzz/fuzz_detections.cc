// detections.txt: timestamp class score x_min y_min x_max y_max.
#include "core/io/detections_file.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace roomslam;
  const auto path = fuzz::WriteInput(data, size, "detections.txt");
  fuzz::Expect([&] { ReadDetectionsFile(path); });
  return 0;
}
