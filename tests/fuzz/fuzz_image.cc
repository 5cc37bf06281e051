// The image loader: depth (16-bit PNG) and colour images, through OpenCV's decoders after the
// header's pixel limit.
#include "core/io/image.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace roomslam;
  const auto path = fuzz::WriteInput(data, size, "image.png");
  fuzz::Expect([&] { ReadDepthPng(path); });
  fuzz::Expect([&] { ReadColorImage(path); });
  return 0;
}
