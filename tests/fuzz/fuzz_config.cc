// The configuration (roomslam-config/1).
#include "core/slam/slam_options.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace roomslam;
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::Expect([&] { SlamOptions::FromJson(text, "config.json"); });
  return 0;
}
