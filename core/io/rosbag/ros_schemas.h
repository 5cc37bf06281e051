#pragma once

// The md5 sums and definitions ROS1 gives the message types of ros_messages.h, as Debian's ROS1
// message headers declare them: a bag's connection names its type with both, and readers (rosbag,
// rqt_bag, rostopic) check the md5 sum and decode unknown types from the definition. This header
// is standard C++ only; the one file behind it includes ROS's headers (C++17, see CMakeLists).

#include <string>

namespace roomslam::rosbag_io {

struct MessageSchema {
  std::string md5sum, definition;
};

// nullptr for a type that is none of ros_messages.h's.
const MessageSchema* FindMessageSchema(const std::string& type);

}  // namespace roomslam::rosbag_io
