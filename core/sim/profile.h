#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace roomslam {

// The sensor and world models of `roomslam simulate --profile`, every parameter named for
// `--profile-set` and listed in docs/formats.md. `default` is the kind simulator the project grew
// up on; `realistic` is a Kinect v1 on a Pioneer among real furniture and people. A zero turns a
// realistic effect off, and the default profile is the realistic one with every effect off.
struct DepthModel {
  // Axial sigma(z) = sigma_base_m + sigma_quadratic * (z - sigma_offset_m)^2, metres.
  double sigma_base_m = 0.0012, sigma_quadratic = 0.0019, sigma_offset_m = 0.4;
  double min_range_m = 0.5, max_range_m = 4.5;  // no reading outside
  double disparity_step = 0.0;       // 1/m; z is quantised in 1/z (a step of about step * z^2 m)
  double correlated_fraction = 0.0;  // share of the noise variance shared by neighbouring pixels
  double correlation_px = 8.0;       // their spacing, pixels at 640 wide
  double baseline_m = 0.0;           // projector to camera: the shadow band left of a near edge
  double flying_pixel_rate = 0.0;    // share of edge pixels that read a mix of both sides
  double max_incidence_deg = 90.0;   // no reading where the ray meets a surface more obliquely
  double dropouts_per_frame = 0.0;   // small blobs with no reading
  double dropout_radius_px = 5.0;    // their mean radius, pixels at 640 wide
};

struct DetectionModel {
  double miss_rate = 0.05;          // share of frames an object that is in view is not detected
  double miss_run_frames = 1.0;     // mean length of a run of misses (1 = frames independent)
  double jitter_px = 4.0;           // sigma of each box edge, pixels at 640 wide...
  double jitter_fraction = 0.0;     // ...plus this fraction of the box's size
  double false_per_frame = 0.0;     // mean number of boxes where no object of their class is
  double false_high_score = 0.3;    // share of those scored above 0.5
  double confusion_rate = 0.0;      // share of true boxes given a confusable class
};

struct OdometryModel {
  double rate_hz = 0.0;             // its own clock at this rate (0 = stamped with the frames)
  double max_time_offset_s = 0.0;   // its clock is off the camera's by up to this, drawn per run
  double wheel_radius_error = 0.0;  // up to this fraction, drawn per run: distances and turns
  double wheelbase_error = 0.0;     // up to this fraction, drawn per run: turns
  double slips_per_minute = 0.0;    // slip bursts: the wheels turn further than the robot moves
  double slip_duration_s = 1.0;     // mean length of a burst
  double slip_extra = 0.25;         // up to this fraction too far, within a burst
  double slip_heading_sigma_rad = 0.05;  // heading error a burst leaves
};

struct SceneModel {
  double clutter_per_wall_m = 0.0;  // cupboards and cartons of no detector class along the walls
  double people = 0;                // how many walk along the robot's path, detected as `person`
  double person_speed_m_per_s = 0.8;
};

struct CameraMounting {
  double height_m = 1.0, pitch_deg = 0.0, roll_deg = 0.0;
};

struct SimulatorProfile {
  std::string name = "default";
  DepthModel depth;
  DetectionModel detections;
  OdometryModel odometry;
  SceneModel scene;
  CameraMounting camera;

  bool IsValid(std::string* error) const;  // names the first parameter out of range
};

SimulatorProfile DefaultProfile();
SimulatorProfile RealisticProfile();
// `default` or `realistic`; nothing for another name.
std::optional<SimulatorProfile> NamedProfile(std::string_view name);

// A parameter by its name in `--profile-set` ("depth.disparity_step"), for the command line and
// the docs.
struct ProfileParameter {
  const char* name;
  const char* meaning;
  double low, high;  // its valid range
  double* (*field)(SimulatorProfile*);
};
const std::vector<ProfileParameter>& ProfileParameters();
// The parameters as a Markdown table: name, default, realistic, range, meaning (docs/formats.md
// holds this table; `simulate --profile-parameters` prints it).
std::string ProfileParameterTable();
// Sets "name=value[,name=value...]"; throws InputError naming the option and the key; the
// profile is left as it was unless every value is good.
void SetProfileParameters(std::string_view assignments, SimulatorProfile* profile);

}  // namespace roomslam
