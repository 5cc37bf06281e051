// Google Benchmark: the front-end on one frame (organised cloud, walls, objects) and the
// simulator's ray caster, at 640x480 and 320x240. Run: build/bin/roomslam_benchmarks
// The frame is the demo world seen from a pose inside its meeting room, with the simulator's
// detection boxes, so the work is what a real step does.

#include <benchmark/benchmark.h>

#include "core/common/assets.h"
#include "core/frontend/front_end.h"
#include "core/io/world.h"
#include "core/sim/raycaster.h"
#include "core/sim/simulator.h"

namespace roomslam {
namespace {

struct Scene {
  SensorSetup sensor;
  DepthImage depth;
  ColorImage color;
  std::vector<Detection> detections;
  World world;
};

Scene MakeScene(int width, int height) {
  Scene s;
  s.world = ParseWorld(std::string(BundledAsset("worlds/demo.json")), "demo.json");
  s.sensor.camera = {525.0 * width / 640, 525.0 * height / 480, (width - 1) / 2.0, (height - 1) / 2.0,
                     width, height, 5000.0};
  s.sensor.camera_in_base = LevelForwardCamera(0.1, 1.0);
  RaycastImage image;
  Raycaster(s.world, s.sensor).Render(Pose2(6.0, 3.0, 0.7), &image);
  s.depth.width = s.color.width = width;
  s.depth.height = s.color.height = height;
  for (const float z : image.depth) s.depth.pixels.push_back(QuantizeDepth(z, 5000.0));
  s.color.rgb = image.rgb;
  // One box per object seen, from the object labels.
  for (std::size_t k = 0; k < s.world.objects.size(); ++k) {
    Detection d{s.world.objects[k].class_name, 0.9, 1e9, 1e9, -1, -1};
    for (int v = 0; v < height; ++v) {
      for (int u = 0; u < width; ++u) {
        if (image.object[static_cast<std::size_t>(v) * width + u] != static_cast<int>(k)) continue;
        d.x_min = std::min<double>(d.x_min, u), d.x_max = std::max<double>(d.x_max, u);
        d.y_min = std::min<double>(d.y_min, v), d.y_max = std::max<double>(d.y_max, v);
      }
    }
    if (d.x_max > d.x_min) s.detections.push_back(d);
  }
  return s;
}

void BM_FrontEnd(benchmark::State& state) {
  const Scene scene = MakeScene(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  FrontEnd front_end(FrontEndOptions{}, scene.sensor);
  std::size_t walls = 0, objects = 0;
  for (auto _ : state) {
    const FrontEndOutput out = front_end.Process(scene.depth, scene.color, scene.detections);
    walls = out.walls.size();
    objects = out.objects.size();
    benchmark::DoNotOptimize(out);
  }
  state.counters["walls"] = static_cast<double>(walls);
  state.counters["objects"] = static_cast<double>(objects);
  state.counters["detections"] = static_cast<double>(scene.detections.size());
}
BENCHMARK(BM_FrontEnd)->Args({640, 480})->Args({320, 240})->Unit(benchmark::kMillisecond);

void BM_Raycaster(benchmark::State& state) {
  const Scene scene = MakeScene(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  const Raycaster raycaster(scene.world, scene.sensor);
  RaycastImage image;
  for (auto _ : state) {
    raycaster.Render(Pose2(6.0, 3.0, 0.7), &image);
    benchmark::DoNotOptimize(image.depth.data());
  }
}
BENCHMARK(BM_Raycaster)->Args({640, 480})->Args({320, 240})->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace roomslam

BENCHMARK_MAIN();
