#include "tests/tools/reference_bag.h"

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2_msgs/TFMessage.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <string_view>

namespace roomslam::reference_bag {
namespace {

ros::Time ToRos(const Stamp& s) { return ros::Time(s.sec, s.nsec); }
Stamp FromRos(const ros::Time& t) { return {t.sec, t.nsec}; }

std::string Unreadable(const rosbag::BagException& e) {
  return std::string("not a readable ROS1 bag (truncated or damaged?): ") + e.what();
}

template <typename Header>
void CopyHeader(const Header& header, Stamp* stamp, std::string* frame_id) {
  *stamp = FromRos(header.stamp);
  *frame_id = header.frame_id;
}

template <typename RosPose>
void CopyPose(const RosPose& p, Pose* pose) {
  pose->position = {p.position.x, p.position.y, p.position.z};
  pose->orientation = {p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w};
}

}  // namespace

struct BagReader::Impl {
  rosbag::Bag bag;
};

BagReader::BagReader(const std::string& path) : impl_(std::make_unique<Impl>()) {
  try {
    impl_->bag.open(path, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    throw BagError(Unreadable(e));
  }
}

BagReader::~BagReader() = default;

std::vector<TopicSummary> BagReader::Topics() const {
  std::map<std::string, TopicSummary> topics;
  try {
    rosbag::View view(impl_->bag);
    for (const rosbag::ConnectionInfo* c : view.getConnections()) {
      TopicSummary& t = topics[c->topic];
      t.topic = c->topic;
      t.type = c->datatype;
    }
    for (const std::string& name : [&] {
           std::vector<std::string> names;
           for (const auto& [n, unused] : topics) names.push_back(n);
           return names;
         }()) {
      rosbag::View topic_view(impl_->bag, rosbag::TopicQuery(name));
      TopicSummary& t = topics[name];
      t.messages = topic_view.size();
      if (t.messages > 0) {
        t.first_s = topic_view.getBeginTime().toSec();
        t.last_s = topic_view.getEndTime().toSec();
      }
    }
  } catch (const rosbag::BagException& e) {
    throw BagError(Unreadable(e));
  }
  std::vector<TopicSummary> list;
  for (auto& [name, t] : topics) list.push_back(std::move(t));
  return list;
}

std::vector<std::vector<ImageRef>> BagReader::ImageRefs(const std::vector<std::string>& topics) const {
  std::vector<std::vector<ImageRef>> refs(topics.size());
  try {
    rosbag::View view(impl_->bag, rosbag::TopicQuery(topics));
    for (const rosbag::MessageInstance& m : view) {
      const std::string& topic = m.getTopic();
      std::size_t slot = 0;
      while (slot < topics.size() && topics[slot] != topic) ++slot;
      if (slot == topics.size()) continue;
      const auto image = m.instantiate<sensor_msgs::Image>();
      if (!image) throw BagError("topic " + topic + " holds " + m.getDataType() + ", not " + kImageType);
      ImageRef ref;
      ref.bag_time = FromRos(m.getTime());
      CopyHeader(image->header, &ref.stamp, &ref.frame_id);
      ref.encoding = image->encoding;
      ref.width = image->width;
      ref.height = image->height;
      refs[slot].push_back(std::move(ref));
    }
  } catch (const rosbag::BagException& e) {
    throw BagError(Unreadable(e));
  }
  return refs;
}

Image BagReader::ReadImage(const std::string& topic, const ImageRef& ref) const {
  try {
    rosbag::View view(impl_->bag, rosbag::TopicQuery(topic), ToRos(ref.bag_time), ToRos(ref.bag_time));
    for (const rosbag::MessageInstance& m : view) {
      const auto image = m.instantiate<sensor_msgs::Image>();
      if (!image || !(FromRos(image->header.stamp) == ref.stamp)) continue;
      Image out;
      CopyHeader(image->header, &out.stamp, &out.frame_id);
      out.encoding = image->encoding;
      out.width = image->width;
      out.height = image->height;
      out.step = image->step;
      out.big_endian = image->is_bigendian != 0;
      out.data = std::move(image->data);
      return out;
    }
  } catch (const rosbag::BagException& e) {
    throw BagError(Unreadable(e));
  }
  throw BagError("topic " + topic + ": the image stamped " + std::to_string(ref.stamp.Seconds()) +
                 " is no longer in the bag");
}

std::optional<CameraInfo> BagReader::FirstCameraInfo(const std::string& topic) const {
  try {
    rosbag::View view(impl_->bag, rosbag::TopicQuery(topic));
    for (const rosbag::MessageInstance& m : view) {
      const auto info = m.instantiate<sensor_msgs::CameraInfo>();
      if (!info) throw BagError("topic " + topic + " holds " + m.getDataType() + ", not " + kCameraInfoType);
      CameraInfo out;
      CopyHeader(info->header, &out.stamp, &out.frame_id);
      out.width = info->width;
      out.height = info->height;
      for (int i = 0; i < 9; ++i) out.k[i] = info->K[i];
      out.distortion_model = info->distortion_model;
      out.d.assign(info->D.begin(), info->D.end());
      return out;
    }
  } catch (const rosbag::BagException& e) {
    throw BagError(Unreadable(e));
  }
  return std::nullopt;
}

std::vector<Pose> BagReader::Poses(const std::string& topic) const {
  std::vector<Pose> poses;
  try {
    rosbag::View view(impl_->bag, rosbag::TopicQuery(topic));
    for (const rosbag::MessageInstance& m : view) {
      Pose pose;
      if (const auto odometry = m.instantiate<nav_msgs::Odometry>()) {
        CopyHeader(odometry->header, &pose.stamp, &pose.frame_id);
        pose.child_frame_id = odometry->child_frame_id;
        CopyPose(odometry->pose.pose, &pose);
      } else if (const auto with_covariance = m.instantiate<geometry_msgs::PoseWithCovarianceStamped>()) {
        CopyHeader(with_covariance->header, &pose.stamp, &pose.frame_id);
        CopyPose(with_covariance->pose.pose, &pose);
      } else if (const auto stamped = m.instantiate<geometry_msgs::PoseStamped>()) {
        CopyHeader(stamped->header, &pose.stamp, &pose.frame_id);
        CopyPose(stamped->pose, &pose);
      } else {
        throw BagError("topic " + topic + " holds " + m.getDataType() + ", not a pose (" + kOdometryType + ", " +
                       kPoseCovarianceType + " or " + kPoseStampedType + ")");
      }
      poses.push_back(std::move(pose));
    }
  } catch (const rosbag::BagException& e) {
    throw BagError(Unreadable(e));
  }
  return poses;
}

void BagReader::ForEachTransform(const std::string& topic, const std::function<void(const Transform&)>& visit) const {
  try {
    rosbag::View view(impl_->bag, rosbag::TopicQuery(topic));
    for (const rosbag::MessageInstance& m : view) {
      const auto tf = m.instantiate<tf2_msgs::TFMessage>();  // tf/tfMessage has the same MD5 sum
      if (!tf) throw BagError("topic " + topic + " holds " + m.getDataType() + ", not " + kTfType);
      for (const auto& t : tf->transforms) {
        Transform out;
        out.stamp = FromRos(t.header.stamp);
        out.parent = t.header.frame_id;
        out.child = t.child_frame_id;
        out.translation = {t.transform.translation.x, t.transform.translation.y, t.transform.translation.z};
        out.rotation = {t.transform.rotation.x, t.transform.rotation.y, t.transform.rotation.z, t.transform.rotation.w};
        visit(out);
      }
    }
  } catch (const rosbag::BagException& e) {
    throw BagError(Unreadable(e));
  }
}

struct BagWriter::Impl {
  rosbag::Bag bag;
};

BagWriter::BagWriter(const std::string& path, Compression compression) : impl_(std::make_unique<Impl>()) {
  try {
    impl_->bag.open(path, rosbag::bagmode::Write);
    impl_->bag.setCompression(compression == Compression::kBz2   ? rosbag::compression::BZ2
                              : compression == Compression::kLz4 ? rosbag::compression::LZ4
                                                                 : rosbag::compression::Uncompressed);
  } catch (const rosbag::BagException& e) {
    throw BagError(Unreadable(e));
  }
}

BagWriter::~BagWriter() = default;

void BagWriter::WriteImage(const std::string& topic, const Image& image) {
  sensor_msgs::Image m;
  m.header.stamp = ToRos(image.stamp);
  m.header.frame_id = image.frame_id;
  m.encoding = image.encoding;
  m.width = image.width;
  m.height = image.height;
  m.step = image.step;
  m.is_bigendian = image.big_endian;
  m.data = image.data;
  impl_->bag.write(topic, m.header.stamp, m);
}

void BagWriter::WriteCameraInfo(const std::string& topic, const CameraInfo& info) {
  sensor_msgs::CameraInfo m;
  m.header.stamp = ToRos(info.stamp);
  m.header.frame_id = info.frame_id;
  m.width = info.width;
  m.height = info.height;
  for (int i = 0; i < 9; ++i) m.K[i] = info.k[i];
  m.distortion_model = info.distortion_model;
  m.D = info.d;
  m.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  m.P = {info.k[0], 0, info.k[2], 0, 0, info.k[4], info.k[5], 0, 0, 0, 1, 0};
  impl_->bag.write(topic, m.header.stamp, m);
}

void BagWriter::WriteOdometry(const std::string& topic, const Pose& pose) {
  nav_msgs::Odometry m;
  m.header.stamp = ToRos(pose.stamp);
  m.header.frame_id = pose.frame_id;
  m.child_frame_id = pose.child_frame_id;
  m.pose.pose.position.x = pose.position[0];
  m.pose.pose.position.y = pose.position[1];
  m.pose.pose.position.z = pose.position[2];
  m.pose.pose.orientation.x = pose.orientation[0];
  m.pose.pose.orientation.y = pose.orientation[1];
  m.pose.pose.orientation.z = pose.orientation[2];
  m.pose.pose.orientation.w = pose.orientation[3];
  impl_->bag.write(topic, m.header.stamp, m);
}

void BagWriter::WriteTransforms(const std::string& topic, const std::vector<Transform>& transforms,
                                const std::string& type_name) {
  if (transforms.empty()) return;
  tf2_msgs::TFMessage m;
  for (const Transform& t : transforms) {
    geometry_msgs::TransformStamped s;
    s.header.stamp = ToRos(t.stamp);
    s.header.frame_id = t.parent;
    s.child_frame_id = t.child;
    s.transform.translation.x = t.translation[0];
    s.transform.translation.y = t.translation[1];
    s.transform.translation.z = t.translation[2];
    s.transform.rotation.x = t.rotation[0];
    s.transform.rotation.y = t.rotation[1];
    s.transform.rotation.z = t.rotation[2];
    s.transform.rotation.w = t.rotation[3];
    m.transforms.push_back(s);
  }
  auto header = boost::make_shared<ros::M_string>();
  (*header)["type"] = type_name;
  (*header)["md5sum"] = ros::message_traits::md5sum(m);
  (*header)["message_definition"] = ros::message_traits::definition(m);
  (*header)["callerid"] = "/roomslam";
  (*header)["latching"] = "0";
  impl_->bag.write(topic, m.transforms.front().header.stamp, m, header);
}

void BagWriter::Close() {
  try {
    impl_->bag.close();
  } catch (const rosbag::BagException& e) {
    throw BagError(Unreadable(e));
  }
}

}  // namespace roomslam::reference_bag
