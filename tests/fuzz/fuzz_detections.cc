// detections.txt: timestamp class score x_min y_min x_max y_max; then the first frame's boxes, kept
// to a detector's most, measured by the front-end on a frame with a wall and a box in view, as a
// run measures them (boxes of any size and place, many of them at once).

#include "core/frontend/front_end.h"
#include "core/io/detections_file.h"
#include "tests/fuzz/fuzz_util.h"

namespace {

roomslam::SensorSetup Camera() {
  roomslam::SensorSetup sensor;
  sensor.camera = {52.5, 52.5, 31.5, 23.5, 64, 48, 5000.0};
  sensor.camera_in_base = roomslam::LevelForwardCamera(0.1, 1.0);
  return sensor;
}

// A wall 3 m ahead, a box 1.5 m ahead in the middle of the image.
roomslam::DepthImage Frame() {
  roomslam::DepthImage depth;
  depth.width = 64, depth.height = 48;
  depth.pixels.assign(64 * 48, 15000);
  for (int v = 20; v < 40; ++v) {
    for (int u = 24; u < 40; ++u) depth.pixels[static_cast<std::size_t>(v) * 64 + u] = 7500;
  }
  return depth;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace roomslam;
  static const SensorSetup sensor = Camera();
  static FrontEnd front_end(FrontEndOptions{}, sensor);
  static const DepthImage depth = Frame();
  const auto path = fuzz::WriteInput(data, size, "detections.txt");
  fuzz::Expect([&] {
    const std::vector<StampedDetection> detections = ReadDetectionsFile(path);
    if (detections.empty()) return;
    std::vector<Detection> first;
    for (const StampedDetection& d : detections) {
      if (d.timestamp == detections.front().timestamp) first.push_back(d.detection);
    }
    KeepBestBoxes(&first);
    front_end.Process(depth, ColorImage{}, first);
  });
  return 0;
}
