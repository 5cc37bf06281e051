// sequence.json: the camera and its mounting.
#include "core/io/sensor.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace roomslam;
  const auto path = fuzz::WriteInput(data, size, "sequence.json");
  fuzz::Expect([&] { ReadSensorSetup(path); });
  return 0;
}
