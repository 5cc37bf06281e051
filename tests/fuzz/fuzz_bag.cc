// The ROS1 bag reader: a bag's description, then the sequence it holds and its first frames.
#include "core/io/bag.h"
#include "core/io/sequence.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace roomslam;
  const auto path = fuzz::WriteInput(data, size, "input.bag");
  fuzz::Expect([&] { DescribeBag(path, {}); });
  fuzz::Expect([&] {
    SequenceOptions options;
    options.camera_preset = "fr2";
    const Sequence sequence = Sequence::Open(path, options);
    for (std::size_t i = 0; i < sequence.frames().size() && i < 3; ++i) {
      sequence.ReadDepth(sequence.frames()[i]);
      sequence.ReadColor(sequence.frames()[i]);
    }
  });
  return 0;
}
