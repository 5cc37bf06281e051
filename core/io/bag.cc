#include "core/io/bag.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <deque>
#include <fstream>
#include <map>
#include <set>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/io/detections_file.h"
#include "core/io/internal/bag_frames.h"
#include "core/io/internal/bag_values.h"
#include "core/io/rosbag/bag_reader.h"
#include "core/io/tum_trajectory.h"

namespace roomslam {
namespace {

namespace fs = std::filesystem;
using rosbag_io::BagError;
using rosbag_io::BagReader;

// The layouts roomslam knows, by topic name, best first.
const std::vector<std::string> kRgbTopics = {"/camera/rgb/image_color", "/camera/rgb/image_raw",
                                             "/camera/rgb/image_rect_color", "/camera/color/image_raw"};
const std::vector<std::string> kDepthTopics = {"/camera/depth/image", "/camera/depth/image_raw",
                                               "/camera/depth_registered/image_raw",
                                               "/camera/depth_registered/image",
                                               "/camera/aligned_depth_to_color/image_raw"};
const std::vector<std::string> kOdomTopics = {"/pose", "/odom", "/base_odometry/odom",
                                              "/robot_pose_ekf/odom_combined"};

std::string StripSlash(const std::string& frame) {
  return frame.empty() || frame[0] != '/' ? frame : frame.substr(1);
}

// The first listed topic of the wanted type; failing that, the only topic of that type whose
// name has `hint` in it.
std::string FindTopic(const std::map<std::string, std::string>& types, const std::vector<std::string>& names,
                      const std::function<bool(const std::string&)>& type_fits, const std::string& hint) {
  for (const std::string& name : names) {
    const auto it = types.find(name);
    if (it != types.end() && type_fits(it->second)) return name;
  }
  std::vector<std::string> fits;
  for (const auto& [name, type] : types) {
    if (type_fits(type) && (hint.empty() || name.find(hint) != std::string::npos)) fits.push_back(name);
  }
  return fits.size() == 1 ? fits.front() : "";
}

BagTopics ChooseTopics(const std::map<std::string, std::string>& types, const BagTopics& overrides,
                       const std::string& bag, std::string* layout) {
  const auto is_image = [](const std::string& t) { return t == rosbag_io::kImageType; };
  BagTopics used;
  used.rgb = FindTopic(types, kRgbTopics, is_image, "rgb");
  if (used.rgb.empty()) used.rgb = FindTopic(types, {}, is_image, "color");
  used.depth = FindTopic(types, kDepthTopics, is_image, "depth");
  used.odom = FindTopic(types, kOdomTopics, rosbag_io::IsPoseType, "odom");
  used.tf = FindTopic(types, {"/tf"}, rosbag_io::IsTfType, "");
  for (const auto& [role, chosen, wanted] :
       {std::tuple{"rgb", &used.rgb, overrides.rgb}, std::tuple{"depth", &used.depth, overrides.depth},
        std::tuple{"odom", &used.odom, overrides.odom}, std::tuple{"info", &used.info, overrides.info},
        std::tuple{"tf", &used.tf, overrides.tf}}) {
    if (wanted.empty()) continue;
    if (!types.count(wanted)) {
      throw InputError(bag, 0, std::string("no topic ") + wanted + " (--topics " + role + "=" + wanted + ")");
    }
    *chosen = wanted;
  }
  // One topic for two roles (--topics rgb=/camera/depth/image) would give one of them nothing.
  const std::pair<const char*, const std::string*> roles[] = {
      {"rgb", &used.rgb}, {"depth", &used.depth}, {"odom", &used.odom}, {"info", &used.info}, {"tf", &used.tf}};
  for (std::size_t i = 0; i < std::size(roles); ++i) {
    for (std::size_t j = i + 1; j < std::size(roles); ++j) {
      if (!roles[i].second->empty() && *roles[i].second == *roles[j].second) {
        throw InputError("--topics", 0, std::string(roles[i].first) + " and " + roles[j].first + " both read " +
                                            *roles[i].second + " of " + bag + "; each role needs a topic of its own");
      }
    }
  }
  if (used.info.empty() && !used.rgb.empty()) {
    // The colour camera's calibration: beside the image topic, as image_pipeline names it.
    const std::string sibling = used.rgb.substr(0, used.rgb.rfind('/') + 1) + "camera_info";
    const auto is_info = [](const std::string& t) { return t == rosbag_io::kCameraInfoType; };
    used.info = FindTopic(types, {sibling}, is_info, "rgb");
  }
  if (types.count("/pose") && types.count("/camera/depth/image")) {
    *layout = "TUM RGB-D fr2 pioneer";
  } else if (types.count("/base_odometry/odom") || types.count("/robot_pose_ekf/odom_combined")) {
    *layout = "MIT Stata Center";
  } else {
    *layout = "found by topic types";
  }
  return used;
}

std::map<std::string, std::string> TopicTypes(const std::vector<rosbag_io::TopicSummary>& topics) {
  std::map<std::string, std::string> types;
  for (const auto& t : topics) types[t.topic] = t.type;
  return types;
}

// The camera's frame in the base frame, from the first transform of every tf edge (the
// mounting does not move), chained through whatever frames lie between: nullopt without a chain.
std::optional<Eigen::Isometry3d> MountingFromTf(const BagReader& reader, const std::string& bag, const std::string& topic,
                                                const std::string& base, const std::string& camera) {
  if (topic.empty()) return std::nullopt;
  std::map<std::string, std::vector<std::pair<std::string, Eigen::Isometry3d>>> edges;  // child in parent
  std::set<std::pair<std::string, std::string>> seen;
  reader.ForEachTransform(topic, [&](const rosbag_io::Transform& t, const rosbag_io::MessageRef& message) {
    const std::string parent = StripSlash(t.parent), child = StripSlash(t.child);
    if (!seen.insert({parent, child}).second) return;
    const Eigen::Isometry3d child_in_parent =
        CheckedPose(t.translation, t.rotation, bag, reader.Describe(message) + ", " + parent + " to " + child);
    edges[parent].emplace_back(child, child_in_parent);
    edges[child].emplace_back(parent, child_in_parent.inverse());
  });
  // Breadth first from the base: the pose of every reached frame in the base frame.
  std::map<std::string, Eigen::Isometry3d> in_base{{base, Eigen::Isometry3d::Identity()}};
  std::deque<std::string> queue{base};
  while (!queue.empty()) {
    const std::string frame = queue.front();
    queue.pop_front();
    if (frame == camera) return in_base.at(frame);
    for (const auto& [next, next_in_frame] : edges[frame]) {
      if (in_base.count(next)) continue;
      in_base[next] = in_base.at(frame) * next_in_frame;
      queue.push_back(next);
    }
  }
  return std::nullopt;
}

// The odometry in the order of its stamps, which must increase (as odometry.txt's must).
std::vector<StampedPose> ReadOdometry(const BagReader& reader, const std::string& bag, const std::string& topic,
                                      std::string* base_frame) {
  struct Reading {
    StampedPose pose;
    const rosbag_io::MessageRef* message;
  };
  std::vector<Reading> readings;
  for (const rosbag_io::MessageRef* m : reader.Messages(topic)) {
    const rosbag_io::Pose p = reader.ReadPose(*m);
    readings.push_back({{p.stamp.Seconds(), CheckedPose(p.position, p.orientation, bag, reader.Describe(*m))}, m});
    if (base_frame->empty() && !p.child_frame_id.empty()) *base_frame = StripSlash(p.child_frame_id);
  }
  std::stable_sort(readings.begin(), readings.end(),
                   [](const Reading& a, const Reading& b) { return a.pose.timestamp < b.pose.timestamp; });
  std::vector<StampedPose> odometry;
  for (std::size_t i = 0; i < readings.size(); ++i) {
    if (i > 0 && readings[i].pose.timestamp == readings[i - 1].pose.timestamp) {
      throw InputError(bag, 0, reader.Describe(*readings[i].message) + ": its stamp " +
                                   std::to_string(readings[i].pose.timestamp) + " is that of message " +
                                   std::to_string(readings[i - 1].message->number) +
                                   " too; odometry stamps must increase");
    }
    odometry.push_back(readings[i].pose);
  }
  return odometry;
}

// The images in the order of their stamps, which must increase (as rgb.txt's must).
void SortByStamp(const BagReader& reader, const std::string& bag, std::vector<rosbag_io::ImageRef>* refs) {
  std::stable_sort(refs->begin(), refs->end(), [](const auto& a, const auto& b) { return a.stamp < b.stamp; });
  for (std::size_t i = 1; i < refs->size(); ++i) {
    if ((*refs)[i].stamp == (*refs)[i - 1].stamp) {
      throw InputError(bag, 0, reader.Describe(*(*refs)[i].message) + ": its header stamp " +
                                   std::to_string((*refs)[i].stamp.Seconds()) + " is that of message " +
                                   std::to_string((*refs)[i - 1].message->number) +
                                   " too; a sequence's images need increasing stamps");
    }
  }
}

}  // namespace

bool IsBagFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[13] = {};
  in.read(magic, sizeof(magic));
  return in.gcount() == sizeof(magic) && std::memcmp(magic, "#ROSBAG V2.0\n", sizeof(magic)) == 0;
}

BagTopics ParseBagTopics(const std::string& text) {
  BagTopics topics;
  std::size_t from = 0;
  while (from < text.size()) {
    const std::size_t comma = std::min(text.find(',', from), text.size());
    const std::string entry = text.substr(from, comma - from);
    from = comma + 1;
    const std::size_t equals = entry.find('=');
    if (equals == std::string::npos || equals == 0 || equals + 1 == entry.size()) {
      throw InputError("--topics", 0, "'" + entry + "' is not role=/topic (roles: rgb, depth, odom, info, tf)");
    }
    const std::string role = entry.substr(0, equals), topic = entry.substr(equals + 1);
    std::string* slot = role == "rgb"     ? &topics.rgb
                        : role == "depth" ? &topics.depth
                        : role == "odom"  ? &topics.odom
                        : role == "info"  ? &topics.info
                        : role == "tf"    ? &topics.tf
                                          : nullptr;
    if (slot == nullptr) throw InputError("--topics", 0, "unknown role '" + role + "' (roles: rgb, depth, odom, info, tf)");
    *slot = topic;
  }
  return topics;
}

double BagTopicInfo::RateHz() const {
  return messages > 1 && last_s > first_s ? static_cast<double>(messages - 1) / (last_s - first_s) : 0.0;
}

namespace {

// The bag opened as a reader; every failure an InputError naming it.
std::shared_ptr<const BagReader> OpenBagReader(const fs::path& path) {
  if (!fs::is_regular_file(path)) throw InputError(path.string(), 0, "no such bag file");
  if (!IsBagFile(path)) throw InputError(path.string(), 0, "is not a ROS1 bag (no #ROSBAG V2.0 header)");
  try {
    return std::make_shared<const BagReader>(path.string());
  } catch (const BagError& e) {
    throw InputError(path.string(), 0, e.what());
  }
}

BagDescription Describe(const BagReader& reader, const fs::path& path, const BagTopics& overrides) {
  BagDescription d;
  const std::vector<rosbag_io::TopicSummary> topics = reader.Topics();
  double start = 0.0, end = 0.0;
  for (const auto& t : topics) {
    d.topics.push_back({t.topic, t.type, t.messages, t.first_s, t.last_s});
    if (t.messages == 0) continue;
    start = start == 0.0 ? t.first_s : std::min(start, t.first_s);
    end = std::max(end, t.last_s);
  }
  d.start_s = start;
  d.duration_s = end - start;
  d.used = ChooseTopics(TopicTypes(topics), overrides, path.string(), &d.layout);
  return d;
}

}  // namespace

BagDescription DescribeBag(const fs::path& path, const BagTopics& overrides) {
  return Describe(*OpenBagReader(path), path, overrides);
}

std::string FormatBagDescription(const fs::path& path, const BagDescription& d) {
  std::string text;
  char line[512];
  std::snprintf(line, sizeof(line), "%s: %.1f s from %.6f, %zu topics\n", path.string().c_str(), d.duration_s,
                d.start_s, d.topics.size());
  text += line;
  for (const BagTopicInfo& t : d.topics) {
    std::snprintf(line, sizeof(line), "  %-40s %-40s %8llu msgs %7.2f Hz\n", t.topic.c_str(), t.type.c_str(),
                  static_cast<unsigned long long>(t.messages), t.RateHz());
    text += line;
  }
  text += "layout: " + d.layout + "\n";
  for (const auto& [role, topic, what] :
       {std::tuple{"rgb", d.used.rgb, "colour images"}, std::tuple{"depth", d.used.depth, "depth images"},
        std::tuple{"info", d.used.info, "camera intrinsics"}, std::tuple{"odom", d.used.odom, "wheel odometry"},
        std::tuple{"tf", d.used.tf, "camera mounting (base_link to the camera's frame)"}}) {
    text += std::string("  ") + role + ": " + (topic.empty() ? "(none found; --topics " + std::string(role) + "=TOPIC)" : topic) +
            "  " + what + "\n";
  }
  return text;
}

Sequence Sequence::OpenBag(const fs::path& path, const SequenceOptions& options) {
  const std::string file = path.string();
  const std::shared_ptr<const BagReader> opened = OpenBagReader(path);
  const BagReader& reader = *opened;
  const BagDescription description = Describe(reader, path, options.topics);
  const BagTopics& topics = description.used;
  for (const auto& [role, topic] : {std::pair{"rgb", topics.rgb}, std::pair{"depth", topics.depth},
                                    std::pair{"odom", topics.odom}}) {
    if (topic.empty()) {
      throw InputError(file, 0, std::string("no ") + role + " topic found (name it with --topics " + role +
                                    "=TOPIC; `roomslam info` lists the bag's topics)");
    }
  }
  Sequence sequence;
  sequence.folder_ = path;
  try {
    auto refs = reader.ImageRefs({topics.rgb, topics.depth});
    std::vector<rosbag_io::ImageRef>& rgb = refs[0];
    std::vector<rosbag_io::ImageRef>& depth = refs[1];
    if (rgb.empty() || depth.empty()) {
      throw InputError(file, 0, "empty sequence: no messages on " + (rgb.empty() ? topics.rgb : topics.depth));
    }
    SortByStamp(reader, file, &rgb);
    SortByStamp(reader, file, &depth);
    std::string base_frame;
    const std::vector<StampedPose> odometry = ReadOdometry(reader, file, topics.odom, &base_frame);
    if (odometry.empty()) throw InputError(file, 0, "no odometry: topic " + topics.odom + " holds no messages");
    if (base_frame.empty()) base_frame = "base_link";

    SensorSetup& sensor = sequence.sensor_;
    if (const auto preset = CameraPreset(options.camera_preset); !options.camera_preset.empty() && preset) {
      sensor = *preset;
    } else if (!options.camera_preset.empty()) {
      throw InputError("--camera", 0, "unknown camera preset '" + options.camera_preset + "' (known: fr1, fr2, fr3, ros)");
    }
    if (options.camera_preset.empty()) {
      const auto infos = topics.info.empty() ? std::vector<const rosbag_io::MessageRef*>{} : reader.Messages(topics.info);
      if (infos.empty()) {
        throw InputError(file, 0, "no camera_info (name its topic with --topics info=TOPIC, or choose --camera "
                                  "fr1|fr2|fr3|ros)");
      }
      const rosbag_io::CameraInfo info = reader.ReadCameraInfo(*infos.front());
      CheckCameraInfo(info, file, reader.Describe(*infos.front()));
      sensor.camera.fx = info.k[0], sensor.camera.cx = info.k[2];
      sensor.camera.fy = info.k[4], sensor.camera.cy = info.k[5];
      sensor.camera.width = static_cast<int>(info.width), sensor.camera.height = static_cast<int>(info.height);
    }
    for (const auto& [topic, ref] : {std::pair{topics.rgb, &rgb.front()}, std::pair{topics.depth, &depth.front()}}) {
      if (static_cast<int>(ref->width) != sensor.camera.width || static_cast<int>(ref->height) != sensor.camera.height) {
        throw InputError(file, 0, "topic " + topic + ": images are " + std::to_string(ref->width) + "x" + std::to_string(ref->height) +
                                       " but the camera_info (" + (topics.info.empty() ? options.camera_preset : topics.info) +
                                       ") says " + std::to_string(sensor.camera.width) + "x" +
                                       std::to_string(sensor.camera.height));
      }
    }
    const std::string& depth_encoding = depth.front().encoding;
    if (!IsReadableDepthEncoding(depth_encoding)) {
      throw InputError(file, 0, "topic " + topics.depth + ": depth encoding '" + depth_encoding + "' is not one roomslam reads (32FC1, 16UC1)");
    }
    sensor.camera.depth_factor = depth_encoding == "32FC1" ? 5000.0 : 1000.0;
    const std::string& rgb_encoding = rgb.front().encoding;
    if (!IsReadableColorEncoding(rgb_encoding)) {
      throw InputError(file, 0, "topic " + topics.rgb + ": colour encoding '" + rgb_encoding +
                                          "' is not one roomslam reads (rgb8, bgr8, rgba8, bgra8, mono8)");
    }

    const std::string camera_frame = StripSlash(rgb.front().frame_id);
    const auto mounting = MountingFromTf(reader, file, topics.tf, base_frame, camera_frame);
    if (mounting && mounting->translation().norm() > kMaxMountingM) {
      throw InputError(file, 0, "topic " + topics.tf + ": the camera is mounted " +
                                    std::to_string(mounting->translation().norm()) + " m from " + base_frame +
                                    ", more than the " + std::to_string(static_cast<int>(kMaxMountingM)) + " m a mounting may be");
    }
    // A placeholder transform (an identity, say) would point the optical axis up or down: a
    // camera that maps the floor plan looks roughly level, so one steeper than 45 degrees is
    // not taken for the mounting.
    const double elevation_deg =
        mounting ? std::asin(std::clamp(mounting->linear()(2, 2), -1.0, 1.0)) / kDegree : 0.0;
    char level_camera[64];
    std::snprintf(level_camera, sizeof(level_camera), "a level camera at %.1f m assumed", kPresetCameraHeight);
    if (options.extrinsics) {
      sensor.camera_in_base = *options.extrinsics;
      sensor.description = "bag " + path.filename().string() + ": mounting from --extrinsics";
    } else if (mounting && std::fabs(elevation_deg) <= 45.0) {
      sensor.camera_in_base = *mounting;
      sensor.description = "bag " + path.filename().string() + ": mounting from tf (" + base_frame + " to " + camera_frame + ")";
    } else if (mounting) {
      sensor.camera_in_base = LevelForwardCamera(0.0, kPresetCameraHeight);
      char text[64];
      std::snprintf(text, sizeof(text), "%.0f", elevation_deg);
      sensor.description = "bag " + path.filename().string() + ": tf from " + base_frame + " to " + camera_frame +
                           " points the optical axis " + text + " degrees from level (a placeholder), " + level_camera;
    } else {
      sensor.camera_in_base = LevelForwardCamera(0.0, kPresetCameraHeight);
      sensor.description = "bag " + path.filename().string() + ": no tf from " + base_frame + " to " +
                           (camera_frame.empty() ? std::string("the camera") : camera_frame) +
                           ", " + level_camera;
    }
    sensor.groundtruth_frame = SensorSetup::Frame::kBase;
    if (!options.groundtruth_file.empty()) sequence.LoadGroundTruthFile(options);

    std::vector<double> rgb_times, depth_times;
    for (const auto& r : rgb) rgb_times.push_back(r.stamp.Seconds());
    for (const auto& r : depth) depth_times.push_back(r.stamp.Seconds());
    auto frames = std::make_shared<BagFrames>(opened, file, sensor.camera.depth_factor);
    for (const auto& [i, j] : sequence.AddFrames(rgb_times, depth_times, odometry, options)) {
      frames->AddFrame(rgb[i], depth[j]);
    }
    sequence.bag_ = std::move(frames);
    sequence.dropped_frames_ = static_cast<int>(rgb.size() - sequence.frames_.size());
    if (sequence.frames_.empty()) {
      throw InputError(file, 0, "no usable frame: no colour image has a depth image within " +
                                    std::to_string(options.association_tolerance_s) + " s and odometry around it");
    }
  } catch (const BagError& e) {
    throw InputError(file, 0, e.what());
  }
  if (!options.detections_file.empty()) {
    sequence.AttachDetections(options.detections_file, options.association_tolerance_s);
  }
  return sequence;
}

}  // namespace roomslam
