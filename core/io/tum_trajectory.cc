#include "core/io/tum_trajectory.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/text.h"
#include "core/io/text_table.h"

namespace roomslam {
namespace {

// A quaternion's components are normalised on reading, but only a roughly unit one is a
// rotation someone wrote down.
constexpr double kMaxQuaternion = 1e3;

}  // namespace

std::vector<StampedPose> ReadTumTrajectory(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::vector<StampedPose> poses;
  ForEachTextRow(path, [&](const TextRow& row) {
    ExpectFieldCount(file, row, 8, "timestamp tx ty tz qx qy qz qw");
    double v[8];
    static constexpr const char* kNames[8] = {"timestamp", "tx", "ty", "tz",
                                              "qx",        "qy", "qz", "qw"};
    v[0] = ParseTimestamp(file, row, 0);
    for (int i = 1; i < 4; ++i) v[i] = ParsePosition(file, row, i, kNames[i]);
    for (int i = 4; i < 8; ++i) v[i] = ParseFiniteDouble(file, row, i, kNames[i], -kMaxQuaternion, kMaxQuaternion);
    Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
    if (q.norm() < 1e-9) throw InputError(file, row.line, "the quaternion is zero");
    if (!poses.empty() && v[0] <= poses.back().timestamp) {
      throw InputError(file, row.line, "timestamps must increase (this line is not after the one before)");
    }
    StampedPose pose;
    pose.timestamp = v[0];
    pose.pose.linear() = q.normalized().toRotationMatrix();
    pose.pose.translation() = Eigen::Vector3d(v[1], v[2], v[3]);
    poses.push_back(pose);
  });
  return poses;
}

std::vector<StampedPose> ReadStataPoses(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::vector<StampedPose> poses;
  bool first = true;
  ForEachTextRow(path, [&](const TextRow& row) {
    std::string line;
    for (const std::string& field : row.fields) line += field;
    const TextRow values{row.line, SplitAtCommas(line)};
    const bool header = first && values.fields[0].find_first_of("0123456789") == std::string::npos;
    first = false;
    if (header) return;
    ExpectFieldCount(file, values, 4, "t_us,x,y,theta");
    double v[4];
    static constexpr const char* kNames[4] = {"t_us", "x", "y", "theta"};
    v[0] = ParseFiniteDouble(file, values, 0, kNames[0], -kMaxTimestampS * 1e6, kMaxTimestampS * 1e6);
    for (int i = 1; i < 3; ++i) v[i] = ParsePosition(file, values, i, kNames[i]);
    v[3] = ParseFiniteDouble(file, values, 3, kNames[3], -kMaxAngleRad, kMaxAngleRad);
    StampedPose pose;
    pose.timestamp = v[0] * 1e-6;
    if (!poses.empty() && pose.timestamp <= poses.back().timestamp) {
      throw InputError(file, row.line, "timestamps must increase (this line is not after the one before)");
    }
    pose.pose = ToIsometry(Pose2(v[1], v[2], v[3]));
    poses.push_back(pose);
  });
  return poses;
}

std::vector<StampedPose> ReadGroundTruthFile(const std::filesystem::path& path, bool* describes_base) {
  // MIT Stata's files separate their fields with commas; TUM's with spaces.
  const std::optional<TextRow> first = FirstTextRow(path);
  const bool stata = first && std::any_of(first->fields.begin(), first->fields.end(), [](const std::string& field) {
    return field.find(',') != std::string::npos;
  });
  if (describes_base) *describes_base = stata;
  return stata ? ReadStataPoses(path) : ReadTumTrajectory(path);
}

std::string FormatTimestamp(double t) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.6f", t);
  return text;
}

std::string FormatTumLine(const StampedPose& pose) {
  const Eigen::Vector3d t = pose.pose.translation();
  Eigen::Quaterniond q(pose.pose.rotation());
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();  // one of the two equal quaternions, for diffs
  char line[256];
  std::snprintf(line, sizeof(line), "%.6f %.6f %.6f %.6f %.9f %.9f %.9f %.9f\n", pose.timestamp,
                t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w());
  return line;
}

void WriteTumTrajectory(const std::filesystem::path& path, const std::vector<StampedPose>& poses,
                        const std::vector<std::string>& header) {
  std::string text;
  for (const std::string& line : header) text += "# " + line + "\n";
  for (const StampedPose& pose : poses) text += FormatTumLine(pose);
  WriteFileAtomically(path, text);
}

Eigen::Isometry3d ToIsometry(const Pose2& pose) {
  Eigen::Isometry3d result = Eigen::Isometry3d::Identity();
  result.linear() = Eigen::AngleAxisd(pose.theta(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  result.translation() = Eigen::Vector3d(pose.x(), pose.y(), 0.0);
  return result;
}

Pose2 ToPose2(const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d x_axis = pose.rotation().col(0);
  return Pose2(pose.translation().x(), pose.translation().y(), std::atan2(x_axis.y(), x_axis.x()));
}

}  // namespace roomslam
