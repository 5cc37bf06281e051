#include "core/io/rosbag/ros_schemas.h"

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2_msgs/TFMessage.h>

#include <map>

#include "core/io/rosbag/ros_types.h"

namespace roomslam::rosbag_io {
namespace {

template <typename Message>
MessageSchema SchemaOf() {
  return {ros::message_traits::MD5Sum<Message>::value(), ros::message_traits::Definition<Message>::value()};
}

}  // namespace

const MessageSchema* FindMessageSchema(const std::string& type) {
  static const std::map<std::string, MessageSchema> schemas = {
      {kImageType, SchemaOf<sensor_msgs::Image>()},
      {kCameraInfoType, SchemaOf<sensor_msgs::CameraInfo>()},
      {kOdometryType, SchemaOf<nav_msgs::Odometry>()},
      {kPoseCovarianceType, SchemaOf<geometry_msgs::PoseWithCovarianceStamped>()},
      {kPoseStampedType, SchemaOf<geometry_msgs::PoseStamped>()},
      {kTfType, SchemaOf<tf2_msgs::TFMessage>()},
      {kTfOldType, SchemaOf<tf2_msgs::TFMessage>()},  // the same message under tf's older name
  };
  const auto it = schemas.find(type);
  return it == schemas.end() ? nullptr : &it->second;
}

}  // namespace roomslam::rosbag_io
