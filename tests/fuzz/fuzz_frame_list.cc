// rgb.txt and depth.txt: timestamped image paths.
#include "core/io/sequence.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace roomslam;
  const auto path = fuzz::WriteInput(data, size, "rgb.txt");
  fuzz::Expect([&] { ReadImageIndex(path); });
  return 0;
}
