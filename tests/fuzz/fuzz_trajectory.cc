// TUM trajectories (odometry.txt, groundtruth.txt) and MIT Stata's t_us,x,y,theta, told apart
// as `run --groundtruth` does.
#include "core/io/tum_trajectory.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace roomslam;
  const auto path = fuzz::WriteInput(data, size, "groundtruth.txt");
  fuzz::Expect([&] { ReadGroundTruthFile(path, nullptr); });
  fuzz::Expect([&] { ReadTumTrajectory(path); });
  return 0;
}
