// Bad bags: files that are no bags, damaged records, and messages whose bytes or numbers are not
// what their types say (written by tests/tools/foreign_bag.py --fault, a writer that is not
// roomslam's). Each is refused with exit 2, the message naming the bag, the topic and the message.

#include "tests/integration/bad_input_cases.h"

namespace roomslam::bad_input {
namespace {

const char* kRunBag = "run {dir}/f.bag -o {out} --detections {dir}/f.detections.txt";

std::vector<Case> BagCases() {
  const auto none = [](const fs::path&, const fs::path&) {};
  const auto fault = [](const char* name) {
    return [name](const fs::path& s, const fs::path& d) { ForeignBag(s, d, name); };
  };
  return {
      {"BagThatIsNotABag", [](auto&, auto& d) { WriteText(d / "x.bag", "#ROSBAG V2.0\nthis is no bag"); },
       "run {dir}/x.bag -o {out}", 2, {"x.bag"}},
      {"BagEmptyFile", [](auto&, auto& d) { WriteText(d / "x.bag", ""); }, "run {dir}/x.bag -o {out}", 2, {"x.bag"}},
      {"BagInfoOfAMissingBag", none, "info {dir}/none.bag", 2, {"none.bag"}, Left::kNoOutput},
      {"BagImportIntoAFolderOfOtherFiles", [](auto&, auto& d) { WriteText(d / "mine" / "notes.txt", "x"); },
       "import {dir}/seq.bag -o {dir}/mine", 2, {"mine: exists and holds 'notes.txt'"}, Left::kNoOutput},
      {"BagCutShort", [](auto&, auto& d) { WriteText(d / "seq.bag", ReadText(d / "seq.bag").substr(0, 20000)); },
       "run {dir}/seq.bag -o {out}", 2, {"seq.bag: not a readable ROS1 bag (truncated or damaged?)"}},
      {"BagInfoOfABagCutShort", [](auto&, auto& d) { WriteText(d / "seq.bag", ReadText(d / "seq.bag").substr(0, 20000)); },
       "info {dir}/seq.bag", 2, {"seq.bag: not a readable ROS1 bag"}, Left::kNoOutput},
      {"BagRecordStatesGigabytes",
       [](auto&, auto& d) { std::string bag = ReadText(d / "seq.bag"); bag.replace(13, 4, "\xff\xff\xff\x7f"); WriteText(d / "seq.bag", bag); },
       "run {dir}/seq.bag -o {out}", 2, {"seq.bag: not a readable ROS1 bag", "states a header of 2147483647 bytes"}},
      // A connection's field stating more bytes than the connection holds (found by fuzzing the
      // bag library roomslam used before its own reader). The index's connections are not
      // compressed, so the text is found there.
      {"BagConnectionFieldLongerThanItsData",
       [](auto&, auto& d) {
         std::string bag = ReadText(d / "seq.bag");
         const std::size_t field = bag.rfind("message_definition=");
         ASSERT_NE(field, std::string::npos);
         bag.replace(field - 4, 4, std::string("\xff\xff\x00\x00", 4));
         WriteText(d / "seq.bag", bag);
       },
       "run {dir}/seq.bag -o {out}", 2, {"seq.bag: not a readable ROS1 bag", "is a connection: a field of 65535 bytes"}},
      {"BagTopicThatIsNotThere", none, "run {dir}/seq.bag -o {out} --topics rgb=/nothing", 2,
       {"seq.bag: no topic /nothing (--topics rgb=/nothing)"}},
      {"BagOneTopicForTwoRoles", none, "run {dir}/seq.bag -o {out} --topics rgb=/camera/depth/image", 2,
       {"--topics: rgb and depth both read /camera/depth/image"}},
      {"BagCalibrateWrite", none, "calibrate {dir}/seq.bag --write", 2, {"seq.bag: --write stores the mounting"},
       Left::kNoOutput},
      {"BagDetectionsMalformed", [](auto&, auto& d) { WriteText(d / "d.txt", "1.0 chair 0.9 1 2 3\n"); },
       "run {dir}/seq.bag -o {out} --detections {dir}/d.txt", 2, {"d.txt:1: expected 7 fields"}},

      // Numbers: every one read from a bag is checked as a folder's are.
      {"BagForeignReadsWhole", fault(""), kRunBag, 0, {"processed"}, Left::kNewRun},
      {"BagOdometryNan", fault("nan-odometry"), kRunBag, 2,
       {"f.bag: topic /pose, message 3 (nav_msgs/Odometry", "position.x: nan is not a finite number"}},
      {"BagOdometryNanImport", fault("nan-odometry"), "import {dir}/f.bag -o {dir}/imported", 2,
       {"f.bag: topic /pose, message 3", "position.x: nan"}, Left::kNoOutput},
      {"BagMountingNan", fault("nan-tf"), kRunBag, 2,
       {"f.bag: topic /tf, message 1 (tf/tfMessage", "base_link to openni_rgb_optical_frame: position.z: nan"}},
      {"BagMountingNanCalibrate", fault("nan-tf"), "calibrate {dir}/f.bag", 2, {"f.bag: topic /tf, message 1"},
       Left::kNoOutput},
      {"BagMountingNanImport", fault("nan-tf"), "import {dir}/f.bag -o {dir}/imported", 2, {"f.bag: topic /tf"},
       Left::kNoOutput},
      {"BagCameraInfoNan", fault("nan-camera-info"), kRunBag, 2,
       {"f.bag: topic /camera/rgb/camera_info, message 1", "K[0] (fx): nan is not a finite number"}},
      {"BagEveryMessageAtOneStamp", fault("one-stamp"), kRunBag, 2,
       {"f.bag: topic /camera/rgb/image_color, message 2", "a sequence's images need increasing stamps"}},
      {"BagStampNanosecondsPastASecond", fault("late-nanoseconds"), kRunBag, 2,
       {"f.bag: topic /pose, message 1", "field 'header.stamp': 1000000000 nanoseconds"}},

      // Lengths inside a message: bounded by the message, named, never allocated first.
      {"BagFrameIdPastItsMessage", fault("long-frame-id"), kRunBag, 2,
       {"f.bag: topic /camera/rgb/image_color, message 1", "field 'header.frame_id': 2147483647 elements"}},
      {"BagImageDataPastItsMessage", fault("long-data"), kRunBag, 2,
       {"f.bag: topic /camera/depth/image, message 1", "its data hold 2147483647 bytes"}},
      {"BagTransformCountPastItsMessage", fault("many-transforms"), kRunBag, 2,
       {"f.bag: topic /tf, message 1", "field 'transforms': 2147483647 elements"}},
      {"BagRecordPastItsChunk", fault("record-past-chunk"), kRunBag, 2,
       {"f.bag: not a readable ROS1 bag", "bytes of data, past the chunk's end"}},
      {"BagRecordPastItsChunkInfo", fault("record-past-chunk"), "info {dir}/f.bag", 2, {"past the chunk's end"},
       Left::kNoOutput},
  };
}

}  // namespace

INSTANTIATE_TEST_SUITE_P(Bags, BadInput, ::testing::ValuesIn(BagCases()), CaseName);

}  // namespace roomslam::bad_input
