#include <cstdio>
#include <string>

#include "app/commands.h"
#include "app/flags.h"
#include "core/common/error.h"
#include "core/common/pose2.h"
#include "core/frontend/floor_calibration.h"

namespace roomslam::app {

Command AddCalibrateCommand(CLI::App& parent) {
  auto* command = parent.add_subcommand(
      "calibrate", "find the camera's height, pitch and roll on the robot from the floor (RANSAC plane fits)");
  struct Settings {
    std::filesystem::path sequence;
    SequenceOptions sequence_options;
    FloorFitOptions fit;
    bool write = false;
  };
  auto s = std::make_shared<Settings>();
  command->add_option("SEQ", s->sequence, "sequence folder (TUM RGB-D layout) or ROS1 bag")->required();
  AddCameraPresetFlag(command, &s->sequence_options.camera_preset,
                      "camera preset for a folder without sequence.json: fr1, fr2, fr3, ros");
  command->add_option("--frames", s->fit.frames, "frames to fit, spread evenly over the sequence")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  command->add_flag("--write", s->write,
                    "store the result in SEQ/sequence.json (a folder only; for a bag, pass the printed "
                    "--extrinsics to run)");
  AddBagFlags(command, &s->sequence_options);
  return {command, [s] {
    const Sequence sequence = Sequence::Open(s->sequence, s->sequence_options);
    if (s->write && sequence.is_bag()) {
      throw InputError(s->sequence.string(), 0,
                       "--write stores the mounting in a folder's sequence.json; a bag is not rewritten: "
                       "pass the printed --extrinsics to run, or import the bag first");
    }
    const FloorCalibration c = CalibrateFromFloor(sequence, s->fit);
    std::printf("floor found in %d of %d frames\n", c.frames_used, c.frames_tried);
    std::printf("camera_height_m=%.4f spread_m=%.4f\n", c.height_m, c.height_spread_m);
    std::printf("camera_pitch_deg=%.3f spread_deg=%.3f\n", c.pitch_deg, c.pitch_spread_deg);
    std::printf("camera_roll_deg=%.3f spread_deg=%.3f\n", c.roll_deg, c.roll_spread_deg);
    const auto xyzrpy = XyzRpyFromPose(CameraBodyPose(c.camera_in_base));
    std::printf("--extrinsics \"%.4f %.4f %.4f %.3f %.3f %.3f\" (x, y and yaw as the sequence gave them: %s)\n",
                xyzrpy[0], xyzrpy[1], xyzrpy[2], xyzrpy[3] / kDegree, xyzrpy[4] / kDegree, xyzrpy[5] / kDegree,
                sequence.sensor().description.c_str());
    if (s->write) {
      const auto path = s->sequence / "sequence.json";
      WriteCameraPose(path, sequence.sensor(), c.camera_in_base);
      std::printf("written: %s\n", path.c_str());
    }
  }};
}

}  // namespace roomslam::app
