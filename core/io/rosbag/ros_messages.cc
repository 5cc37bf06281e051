#include "core/io/rosbag/ros_messages.h"

#include <cmath>
#include <cstring>

namespace roomslam::rosbag_io {
namespace {

// Reads a message's fields in order, each bounded by the bytes left; `field` names what is read
// in the error.
class Cursor {
 public:
  explicit Cursor(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}

  std::uint8_t U8(const char* field) { return Take(1, field)[0]; }
  std::uint32_t U32(const char* field) {
    const std::uint8_t* b = Take(4, field);
    return std::uint32_t{b[0]} | std::uint32_t{b[1]} << 8 | std::uint32_t{b[2]} << 16 | std::uint32_t{b[3]} << 24;
  }
  double F64(const char* field) {
    const std::uint8_t* b = Take(8, field);
    std::uint64_t bits = 0;
    for (int i = 7; i >= 0; --i) bits = bits << 8 | b[i];
    double value;
    std::memcpy(&value, &bits, 8);
    return value;
  }
  Stamp Time(const char* field) {
    Stamp stamp;
    stamp.sec = U32(field);
    stamp.nsec = U32(field);
    if (stamp.nsec >= 1000000000u) {
      throw MessageError(std::string("field '") + field + "': " + std::to_string(stamp.nsec) +
                         " nanoseconds, not less than a second");
    }
    return stamp;
  }
  // A count of elements of at least `element_bytes` each, held to what the message has left.
  std::uint32_t Count(const char* field, std::size_t element_bytes) {
    const std::uint32_t count = U32(field);
    if (static_cast<std::uint64_t>(count) * element_bytes > Left()) {
      throw MessageError(std::string("field '") + field + "': " + std::to_string(count) + " elements of " +
                         std::to_string(element_bytes) + " bytes or more run past the message's end (" +
                         std::to_string(Left()) + " bytes left)");
    }
    return count;
  }
  std::string String(const char* field) {
    const std::uint32_t length = Count(field, 1);
    const std::uint8_t* b = Take(length, field);
    return std::string(reinterpret_cast<const char*>(b), length);
  }
  std::vector<double> F64Array(const char* field) {
    std::vector<double> values(Count(field, 8));
    for (double& v : values) v = F64(field);
    return values;
  }
  void Skip(std::size_t count, const char* field) { Take(count, field); }
  std::span<const std::uint8_t> Bytes(std::size_t count, const char* field) { return {Take(count, field), count}; }
  std::size_t Left() const { return bytes_.size() - at_; }
  void ExpectEnd(const char* type) const {
    if (Left() != 0) {
      throw MessageError(std::to_string(Left()) + " bytes are left after the last field of " + type +
                         " (a message of another layout?)");
    }
  }

 private:
  const std::uint8_t* Take(std::size_t count, const char* field) {
    if (count > Left()) {
      throw MessageError(std::string("field '") + field + "': " + std::to_string(count) +
                         " bytes run past the message's end (" + std::to_string(Left()) + " bytes left)");
    }
    const std::uint8_t* start = bytes_.data() + at_;
    at_ += count;
    return start;
  }

  std::span<const std::uint8_t> bytes_;
  std::size_t at_ = 0;
};

// std_msgs/Header: seq, stamp, frame_id.
void ReadHeader(Cursor* in, Stamp* stamp, std::string* frame_id) {
  in->U32("header.seq");
  *stamp = in->Time("header.stamp");
  *frame_id = in->String("header.frame_id");
}

// geometry_msgs/Pose: position, then orientation x y z w.
void ReadPose(Cursor* in, Pose* pose) {
  for (double& v : pose->position) v = in->F64("pose.position");
  for (double& v : pose->orientation) v = in->F64("pose.orientation");
}

ImageHeader ReadImageFields(Cursor* in) {
  ImageHeader h;
  ReadHeader(in, &h.stamp, &h.frame_id);
  h.height = in->U32("height");
  h.width = in->U32("width");
  h.encoding = in->String("encoding");
  h.big_endian = in->U8("is_bigendian") != 0;
  h.step = in->U32("step");
  return h;
}

class Writer {
 public:
  void U8(std::uint8_t v) { bytes_.push_back(v); }
  void U32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) bytes_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void F64(double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, 8);
    for (int i = 0; i < 8; ++i) bytes_.push_back(static_cast<std::uint8_t>(bits >> (8 * i)));
  }
  void Time(const Stamp& s) { U32(s.sec), U32(s.nsec); }
  void String(const std::string& s) {
    U32(static_cast<std::uint32_t>(s.size()));
    bytes_.insert(bytes_.end(), s.begin(), s.end());
  }
  void Header(const Stamp& stamp, const std::string& frame_id) { U32(0), Time(stamp), String(frame_id); }
  void Bytes(const std::vector<std::uint8_t>& data) { bytes_.insert(bytes_.end(), data.begin(), data.end()); }
  std::vector<std::uint8_t> Take() { return std::move(bytes_); }

 private:
  std::vector<std::uint8_t> bytes_;
};

}  // namespace

Stamp Stamp::FromSeconds(double seconds) {
  const double whole = std::floor(seconds);
  auto nsec = static_cast<std::int64_t>(std::llround((seconds - whole) * 1e9));
  auto sec = static_cast<std::int64_t>(whole);
  if (nsec >= 1000000000) sec += 1, nsec -= 1000000000;
  return {static_cast<std::uint32_t>(sec), static_cast<std::uint32_t>(nsec)};
}

bool IsPoseType(const std::string& type) {
  return type == kOdometryType || type == kPoseCovarianceType || type == kPoseStampedType;
}

bool IsTfType(const std::string& type) { return type == kTfType || type == kTfOldType; }

bool IsDecodedType(const std::string& type) {
  return type == kImageType || type == kCameraInfoType || IsPoseType(type) || IsTfType(type);
}

ImageHeader DecodeImageHeader(std::span<const std::uint8_t> bytes) {
  Cursor in(bytes);
  ImageHeader h = ReadImageFields(&in);
  h.data_bytes = in.U32("data");
  return h;
}

Image DecodeImage(std::span<const std::uint8_t> bytes) {
  Cursor in(bytes);
  const ImageHeader h = ReadImageFields(&in);
  Image image;
  image.stamp = h.stamp;
  image.frame_id = h.frame_id;
  image.encoding = h.encoding;
  image.width = h.width, image.height = h.height, image.step = h.step;
  image.big_endian = h.big_endian;
  const auto data = in.Bytes(in.Count("data", 1), "data");
  image.data.assign(data.begin(), data.end());
  in.ExpectEnd(kImageType);
  return image;
}

CameraInfo DecodeCameraInfo(std::span<const std::uint8_t> bytes) {
  Cursor in(bytes);
  CameraInfo info;
  ReadHeader(&in, &info.stamp, &info.frame_id);
  info.height = in.U32("height");
  info.width = in.U32("width");
  info.distortion_model = in.String("distortion_model");
  info.d = in.F64Array("D");
  for (double& v : info.k) v = in.F64("K");
  in.Skip(8 * (9 + 12), "R and P");
  in.Skip(4 * 2 + 4 * 4 + 1, "binning and roi");
  in.ExpectEnd(kCameraInfoType);
  return info;
}

Pose DecodePose(const std::string& type, std::span<const std::uint8_t> bytes) {
  Cursor in(bytes);
  Pose pose;
  ReadHeader(&in, &pose.stamp, &pose.frame_id);
  if (type == kOdometryType) pose.child_frame_id = in.String("child_frame_id");
  ReadPose(&in, &pose);
  if (type == kOdometryType) {
    in.Skip(8 * 36, "pose.covariance");
    in.Skip(8 * (6 + 36), "twist");
  } else if (type == kPoseCovarianceType) {
    in.Skip(8 * 36, "pose.covariance");
  } else if (type != kPoseStampedType) {
    throw MessageError(type + " is not a pose message");
  }
  in.ExpectEnd(type.c_str());
  return pose;
}

std::vector<Transform> DecodeTransforms(std::span<const std::uint8_t> bytes) {
  Cursor in(bytes);
  // A transform: a header (4 + 8 + 4 bytes at least), a child frame (4), 7 numbers.
  const std::uint32_t count = in.Count("transforms", 4 + 8 + 4 + 4 + 7 * 8);
  std::vector<Transform> transforms(count);
  for (Transform& t : transforms) {
    ReadHeader(&in, &t.stamp, &t.parent);
    t.child = in.String("child_frame_id");
    for (double& v : t.translation) v = in.F64("transform.translation");
    for (double& v : t.rotation) v = in.F64("transform.rotation");
  }
  in.ExpectEnd(kTfType);
  return transforms;
}

std::vector<std::uint8_t> EncodeImage(const Image& image) {
  Writer out;
  out.Header(image.stamp, image.frame_id);
  out.U32(image.height);
  out.U32(image.width);
  out.String(image.encoding);
  out.U8(image.big_endian ? 1 : 0);
  out.U32(image.step);
  out.U32(static_cast<std::uint32_t>(image.data.size()));
  out.Bytes(image.data);
  return out.Take();
}

std::vector<std::uint8_t> EncodeCameraInfo(const CameraInfo& info) {
  Writer out;
  out.Header(info.stamp, info.frame_id);
  out.U32(info.height);
  out.U32(info.width);
  out.String(info.distortion_model);
  out.U32(static_cast<std::uint32_t>(info.d.size()));
  for (const double v : info.d) out.F64(v);
  for (const double v : info.k) out.F64(v);
  for (const double v : {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0}) out.F64(v);  // R: no rectification
  const std::array<double, 12> p = {info.k[0], 0, info.k[2], 0, 0, info.k[4], info.k[5], 0, 0, 0, 1, 0};
  for (const double v : p) out.F64(v);
  for (int i = 0; i < 2 + 4; ++i) out.U32(0);  // binning, roi
  out.U8(0);                                    // roi.do_rectify
  return out.Take();
}

std::vector<std::uint8_t> EncodeOdometry(const Pose& pose) {
  Writer out;
  out.Header(pose.stamp, pose.frame_id);
  out.String(pose.child_frame_id);
  for (const double v : pose.position) out.F64(v);
  for (const double v : pose.orientation) out.F64(v);
  for (int i = 0; i < 36 + 6 + 36; ++i) out.F64(0.0);  // covariance, twist, its covariance
  return out.Take();
}

std::vector<std::uint8_t> EncodeTransforms(const std::vector<Transform>& transforms) {
  Writer out;
  out.U32(static_cast<std::uint32_t>(transforms.size()));
  for (const Transform& t : transforms) {
    out.Header(t.stamp, t.parent);
    out.String(t.child);
    for (const double v : t.translation) out.F64(v);
    for (const double v : t.rotation) out.F64(v);
  }
  return out.Take();
}

}  // namespace roomslam::rosbag_io
