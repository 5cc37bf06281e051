#include "core/sim/profile.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/common/error.h"
#include "core/common/text.h"

namespace roomslam {
const std::vector<ProfileParameter>& ProfileParameters() {
  // clang-format off
  static const std::vector<ProfileParameter> parameters = {
      {"depth.sigma_base_m", "axial sigma(z) = base + quadratic (z - offset)^2, m", 0, 0.5, [](SimulatorProfile* p) { return &p->depth.sigma_base_m; }},
      {"depth.sigma_quadratic", "its z^2 term, 1/m", 0, 0.5, [](SimulatorProfile* p) { return &p->depth.sigma_quadratic; }},
      {"depth.sigma_offset_m", "its offset, m", 0, 5, [](SimulatorProfile* p) { return &p->depth.sigma_offset_m; }},
      {"depth.min_range_m", "no reading nearer, m", 0, 10, [](SimulatorProfile* p) { return &p->depth.min_range_m; }},
      {"depth.max_range_m", "no reading farther, m", 0.1, 20, [](SimulatorProfile* p) { return &p->depth.max_range_m; }},
      {"depth.disparity_step", "quantisation step of 1/z, 1/m (about step z^2 m of depth)", 0, 0.1, [](SimulatorProfile* p) { return &p->depth.disparity_step; }},
      {"depth.correlated_fraction", "share of the noise variance shared over neighbouring pixels", 0, 1, [](SimulatorProfile* p) { return &p->depth.correlated_fraction; }},
      {"depth.correlation_px", "spacing of that shared noise, px at 640 wide", 1, 256, [](SimulatorProfile* p) { return &p->depth.correlation_px; }},
      {"depth.baseline_m", "projector baseline: no reading in the shadow left of a near edge, m", 0, 0.5, [](SimulatorProfile* p) { return &p->depth.baseline_m; }},
      {"depth.flying_pixel_rate", "share of depth-edge pixels reading a mix of both sides", 0, 1, [](SimulatorProfile* p) { return &p->depth.flying_pixel_rate; }},
      {"depth.max_incidence_deg", "no reading where the ray meets the surface more obliquely, degrees", 1, 90, [](SimulatorProfile* p) { return &p->depth.max_incidence_deg; }},
      {"depth.dropouts_per_frame", "mean number of blobs with no reading", 0, 1000, [](SimulatorProfile* p) { return &p->depth.dropouts_per_frame; }},
      {"depth.dropout_radius_px", "their mean radius, px at 640 wide", 0.5, 200, [](SimulatorProfile* p) { return &p->depth.dropout_radius_px; }},
      {"detections.miss_rate", "share of frames an object in view is not detected", 0, 0.95, [](SimulatorProfile* p) { return &p->detections.miss_rate; }},
      {"detections.miss_run_frames", "mean length of a run of misses, frames (1 = independent)", 1, 1e4, [](SimulatorProfile* p) { return &p->detections.miss_run_frames; }},
      {"detections.jitter_px", "sigma of each box edge, px at 640 wide", 0, 100, [](SimulatorProfile* p) { return &p->detections.jitter_px; }},
      {"detections.jitter_fraction", "plus this fraction of the box's width or height", 0, 1, [](SimulatorProfile* p) { return &p->detections.jitter_fraction; }},
      {"detections.false_per_frame", "mean number of false boxes a frame, on walls and furniture", 0, 100, [](SimulatorProfile* p) { return &p->detections.false_per_frame; }},
      {"detections.false_high_score", "share of false boxes scored above 0.5", 0, 1, [](SimulatorProfile* p) { return &p->detections.false_high_score; }},
      {"detections.confusion_rate", "share of true boxes given a confusable class", 0, 1, [](SimulatorProfile* p) { return &p->detections.confusion_rate; }},
      {"odometry.rate_hz", "odometry on its own clock at this rate, Hz (0 = at the frames)", 0, 1000, [](SimulatorProfile* p) { return &p->odometry.rate_hz; }},
      {"odometry.max_time_offset_s", "its clock off the camera's by up to this, drawn per run, s", 0, 1, [](SimulatorProfile* p) { return &p->odometry.max_time_offset_s; }},
      {"odometry.wheel_radius_error", "wheel radius off by up to this fraction, drawn per run", 0, 0.5, [](SimulatorProfile* p) { return &p->odometry.wheel_radius_error; }},
      {"odometry.wheelbase_error", "wheelbase off by up to this fraction (turns), drawn per run", 0, 0.5, [](SimulatorProfile* p) { return &p->odometry.wheelbase_error; }},
      {"odometry.slips_per_minute", "mean number of wheel-slip bursts a minute", 0, 600, [](SimulatorProfile* p) { return &p->odometry.slips_per_minute; }},
      {"odometry.slip_duration_s", "mean length of a burst, s", 0.01, 60, [](SimulatorProfile* p) { return &p->odometry.slip_duration_s; }},
      {"odometry.slip_extra", "within a burst, distance read up to this fraction too long", 0, 2, [](SimulatorProfile* p) { return &p->odometry.slip_extra; }},
      {"odometry.slip_heading_sigma_rad", "sigma of the heading error a burst leaves, rad", 0, 3.2, [](SimulatorProfile* p) { return &p->odometry.slip_heading_sigma_rad; }},
      {"scene.clutter_per_wall_m", "boxes of no detector class per metre of wall", 0, 5, [](SimulatorProfile* p) { return &p->scene.clutter_per_wall_m; }},
      {"scene.people", "people walking along the robot's path (detected as person)", 0, 100, [](SimulatorProfile* p) { return &p->scene.people; }},
      {"scene.person_speed_m_per_s", "their walking speed, m/s", 0.05, 5, [](SimulatorProfile* p) { return &p->scene.person_speed_m_per_s; }},
      {"camera.height_m", "camera height above the floor, m (--camera-height overrides)", 0.1, 3, [](SimulatorProfile* p) { return &p->camera.height_m; }},
      {"camera.pitch_deg", "camera pitch, degrees, positive = down (--camera-pitch overrides)", -60, 60, [](SimulatorProfile* p) { return &p->camera.pitch_deg; }},
      {"camera.roll_deg", "camera roll, degrees (--camera-roll overrides)", -45, 45, [](SimulatorProfile* p) { return &p->camera.roll_deg; }},
  };
  // clang-format on
  return parameters;
}

bool SimulatorProfile::IsValid(std::string* error) const {
  SimulatorProfile copy = *this;
  for (const ProfileParameter& parameter : ProfileParameters()) {
    const double value = *parameter.field(&copy);
    if (!(value >= parameter.low && value <= parameter.high)) {
      if (error) {
        char range[96];
        std::snprintf(range, sizeof range, " must be in [%g, %g]", parameter.low, parameter.high);
        *error = std::string("profile parameter ") + parameter.name + range;
      }
      return false;
    }
  }
  if (!(depth.min_range_m < depth.max_range_m)) {
    if (error) *error = "profile parameter depth.min_range_m must be below depth.max_range_m";
    return false;
  }
  if (scene.people != std::floor(scene.people)) {
    if (error) *error = "profile parameter scene.people must be a whole number";
    return false;
  }
  return true;
}

SimulatorProfile DefaultProfile() { return SimulatorProfile{}; }

SimulatorProfile RealisticProfile() {
  SimulatorProfile p;
  p.name = "realistic";
  // Kinect v1 (Khoshelham and Elberink 2012): about 1.5 cm of noise at 3 m, 1/z quantised,
  // shadows beside edges from the 7.5 cm projector baseline, nothing at grazing angles.
  p.depth.sigma_base_m = 0.001;
  p.depth.sigma_quadratic = 0.0016;
  p.depth.sigma_offset_m = 0.0;
  p.depth.disparity_step = 2.85e-3;
  p.depth.correlated_fraction = 0.6;
  p.depth.baseline_m = 0.075;
  p.depth.flying_pixel_rate = 0.5;
  p.depth.max_incidence_deg = 75.0;
  p.depth.dropouts_per_frame = 4.0;
  // A YOLO-class detector: false boxes, confusions, misses for a while, looser boxes.
  p.detections.miss_rate = 0.1;
  p.detections.miss_run_frames = 8.0;
  p.detections.jitter_px = 2.0;
  p.detections.jitter_fraction = 0.05;
  p.detections.false_per_frame = 0.4;
  p.detections.confusion_rate = 0.07;
  // A differential drive with its own 10 Hz clock.
  p.odometry.rate_hz = 10.0;
  p.odometry.max_time_offset_s = 0.02;
  p.odometry.wheel_radius_error = 0.02;
  p.odometry.wheelbase_error = 0.03;
  p.odometry.slips_per_minute = 1.0;
  p.scene.clutter_per_wall_m = 0.1;
  p.scene.people = 2;
  p.camera = {0.6, 6.0, 0.0};  // the TUM pioneer's
  return p;
}

std::optional<SimulatorProfile> NamedProfile(std::string_view name) {
  if (name == "default") return DefaultProfile();
  if (name == "realistic") return RealisticProfile();
  return std::nullopt;
}

std::string ProfileParameterTable() {
  std::string table = "| parameter | default | realistic | range | meaning |\n| --- | --- | --- | --- | --- |\n";
  SimulatorProfile kind = DefaultProfile(), real = RealisticProfile();
  for (const ProfileParameter& p : ProfileParameters()) {
    char row[512];
    std::snprintf(row, sizeof row, "| `%s` | %g | %g | %g to %g | %s |\n", p.name, *p.field(&kind), *p.field(&real), p.low,
                  p.high, p.meaning);
    table += row;
  }
  return table;
}

void SetProfileParameters(std::string_view assignments, SimulatorProfile* profile) {
  SimulatorProfile changed = *profile;  // assigned only when every value is good
  for (const std::string& item : SplitAtCommas(assignments)) {
    if (item.empty()) continue;
    const std::size_t equals = item.find('=');
    if (equals == std::string::npos) {
      throw InputError("--profile-set", 0, "expected name=value, got '" + item + "'");
    }
    const std::string name = item.substr(0, equals), text = item.substr(equals + 1);
    const ProfileParameter* found = nullptr;
    for (const ProfileParameter& parameter : ProfileParameters()) {
      if (name == parameter.name) found = &parameter;
    }
    if (!found) {
      throw InputError("--profile-set", 0, "unknown parameter '" + name + "' (docs/formats.md lists them)");
    }
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || errno != 0 || !std::isfinite(value)) {
      throw InputError("--profile-set", 0, "parameter '" + name + "': '" + text + "' is not a number");
    }
    *found->field(&changed) = value;
  }
  std::string error;
  if (!changed.IsValid(&error)) throw InputError("--profile-set", 0, error);
  *profile = changed;
}

}  // namespace roomslam
