// The cases of files of the sequence, the configuration, worlds, maps and evaluation; the fixture
// and the check every case of bad_input_cases.h makes.

#include <cstring>

#include "tests/integration/bad_input_cases.h"

namespace roomslam::bad_input {
namespace {

using testing::Outcome;
using testing::RunRoomslam;
using testing::TempDir;

std::vector<Case> Cases() {
  const auto none = [](const fs::path&, const fs::path&) {};
  return {
      // The command line.
      {"NoSubcommand", none, "", 2, {"A subcommand is required"}},
      {"UnknownSubcommand", none, "frobnicate", 2, {"unknown command 'frobnicate'"}},
      {"RunWithoutOutput", none, "run {seq}", 2, {"--output is required"}},
      {"RunWithoutSequence", none, "run -o {out}", 2, {"SEQ is required"}},
      {"MissingSequenceFolder", none, "run {dir}/none -o {out}", 2, {"{dir}/none: no such sequence folder or bag"}},
      {"SequenceIsAPlainFile", [](auto&, auto& d) { WriteText(d / "f.txt", "x"); }, "run {dir}/f.txt -o {out}", 2,
       {"f.txt: is neither a sequence folder nor a ROS1 bag"}},
      {"UnknownEstimator", none, "run {seq} -o {out} --estimator magic", 2, {"unknown estimator 'magic'"}},
      {"UnknownTrajectoryFrame", none, "run {seq} -o {out} --trajectory-frame world", 2, {"unknown frame 'world'"}},
      {"NegativeSnapshotEvery", none, "run {seq} -o {out} --snapshot-every -1", 2, {"--snapshot-every", ">= 0"}},
      {"SnapshotEveryNotANumber", none, "run {seq} -o {out} --snapshot-every many", 2, {"--snapshot-every"}},
      // The exports and the video: refused before any work.
      {"CloudOfAnUnknownFormat", none, "run {seq} -o {out} --cloud {out}/cloud.xyz", 2, {"--cloud", ".ply or .pcd"}},
      {"GridNotYaml", none, "run {seq} -o {out} --grid {out}/grid.png", 2, {"--grid", "FILE.yaml"}},
      {"GridResolutionZero", none, "run {seq} -o {out} --grid {out}/g.yaml --grid-resolution 0", 2,
       {"--grid-resolution", "between 0.005 and 10"}},
      {"CloudEveryZero", none, "run {seq} -o {out} --cloud {out}/c.ply --cloud-every 0", 2, {"--cloud-every", ">= 1"}},
      {"VideoNotOgv", none, "run {seq} -o {out} --video {out}/run.mp4", 2, {"--video", "Ogg Theora"}},
      {"VideoEveryZero", none, "run {seq} -o {out} --video {out}/run.ogv --video-every 0", 2, {"--video-every"}},
      {"ExportWithNothingAsked", none, "export {out}", 2, {"nothing to write"}},
      {"ExportOfAFolderWithoutAMap", none, "export {dir} --geojson {dir}/m.geojson", 2, {"map.json"}},
      {"ExtrinsicsWithThreeNumbers", none, "run {seq} -o {out} --extrinsics \"1 2 3\"", 2, {"--extrinsics"}},
      {"ExtrinsicsWithNan", none, "run {seq} -o {out} --extrinsics \"0 0 1 nan 0 0\"", 2, {"--extrinsics"}},
      {"MalformedTopics", none, "run {seq} -o {out} --topics rgb", 2, {"--topics"}},
      {"UnknownTopicRole", none, "run {seq} -o {out} --topics sound=/mic", 2, {"--topics", "sound"}},
      {"MissingConfig", none, "run {seq} -o {out} --config {dir}/none.json", 2, {"{dir}/none.json: no such file"}},
      {"MissingOdometryFlagFile", none, "run {seq} -o {out} --odometry {dir}/none.txt", 2,
       {"{dir}/none.txt: no such file"}},
      {"MissingGroundTruthFlagFile", none, "run {seq} -o {out} --groundtruth {dir}/none.txt", 2,
       {"{dir}/none.txt: no such file"}},
      {"MissingDetectionsFlagFile", none, "run {seq} -o {out} --detections {dir}/none.txt", 2,
       {"{dir}/none.txt: no such file"}},
      {"UnknownCameraPreset", [](auto& s, auto&) { fs::remove(s / "sequence.json"); },
       "run {seq} -o {out} --camera kinect9", 2, {"unknown camera preset 'kinect9'"}},
      {"OutputIsAFile", none, "run {seq} -o {seq}/rgb.txt", 2, {"-o: '{seq}/rgb.txt' lies among the files of the sequence SEQ"}},
      {"OutputHoldsOtherFiles", [](auto&, auto& d) { WriteText(d / "mine" / "thesis.tex", "precious"); },
       "run {seq} -o {dir}/mine", 2, {"mine: exists and holds 'thesis.tex'"}},
      {"OutputIsTheSequence", none, "run {seq} -o {seq}", 2, {"-o: '{seq}' is the sequence SEQ", "which this command reads"}},
      {"SimulateRateNotANumber", none, "simulate {dir}/w.json -o {out} --rate banana", 2, {"--rate"}},
      {"SimulateNegativeRate", [](auto&, auto& d) { World(d, std::string(kWalls) + R"("path": [[1, 1], [3, 1]]})"); },
       "simulate {dir}/w.json -o {out} --rate -3", 2, {"--rate"}},
      {"SimulateZeroWidth", [](auto&, auto& d) { World(d, std::string(kWalls) + R"("path": [[1, 1], [3, 1]]})"); },
       "simulate {dir}/w.json -o {out} --width 0", 2, {"--width"}},
      {"SimulateUnknownProfile", [](auto&, auto& d) { World(d, std::string(kWalls) + R"("path": [[1, 1], [3, 1]]})"); },
       "simulate {dir}/w.json -o {out} --profile kind", 2, {"unknown profile 'kind'"}},
      {"SimulateUnknownProfileParameter",
       [](auto&, auto& d) { World(d, std::string(kWalls) + R"("path": [[1, 1], [3, 1]]})"); },
       "simulate {dir}/w.json -o {out} --profile-set depth.magic=1", 2, {"depth.magic"}},
      {"SimulateProfileParameterNotANumber",
       [](auto&, auto& d) { World(d, std::string(kWalls) + R"("path": [[1, 1], [3, 1]]})"); },
       "simulate {dir}/w.json -o {out} --profile-set detections.false_per_frame=lots", 2,
       {"detections.false_per_frame"}},

      // The sequence folder's index files.
      {"MissingRgbTxt", [](auto& s, auto&) { fs::remove(s / "rgb.txt"); }, kRun, 2, {"rgb.txt: no such file"}},
      {"MissingDepthTxt", [](auto& s, auto&) { fs::remove(s / "depth.txt"); }, kRun, 2, {"depth.txt: no such file"}},
      {"RgbTxtIsAFolder", [](auto& s, auto&) { fs::remove(s / "rgb.txt"); fs::create_directory(s / "rgb.txt"); },
       kRun, 2, {"rgb.txt: is a folder"}},
      {"EmptyRgbTxt", [](auto& s, auto&) { WriteText(s / "rgb.txt", "# color images\n"); }, kRun, 2,
       {"rgb.txt: lists no images: an empty sequence"}},
      {"RgbTxtThreeFields", [](auto& s, auto&) { ReplaceLine(s / "rgb.txt", 5, "0.5 rgb/0.500000.png extra"); },
       kRun, 2, {"rgb.txt:5: expected 2 fields"}},
      {"RgbTxtOneField", [](auto& s, auto&) { ReplaceLine(s / "rgb.txt", 6, "1.0"); }, kRun, 2,
       {"rgb.txt:6: expected 2 fields"}},
      {"RgbTxtTimestampNotANumber", [](auto& s, auto&) { ReplaceLine(s / "rgb.txt", 4, "zero rgb/0.000000.png"); },
       kRun, 2, {"rgb.txt:4: expected a finite number for the timestamp, got 'zero'"}},
      {"RgbTxtTimestampNan", [](auto& s, auto&) { ReplaceLine(s / "rgb.txt", 4, "nan rgb/0.000000.png"); }, kRun, 2,
       {"rgb.txt:4: expected a finite number for the timestamp"}},
      {"RgbTxtTimestampInfinite", [](auto& s, auto&) { ReplaceLine(s / "rgb.txt", 4, "inf rgb/0.000000.png"); },
       kRun, 2, {"rgb.txt:4: expected a finite number"}},
      {"RgbTxtTimestampOverflows", [](auto& s, auto&) { ReplaceLine(s / "rgb.txt", 4, "1e999 rgb/0.000000.png"); },
       kRun, 2, {"rgb.txt:4: the timestamp '1e999' is out of range"}},
      {"RgbTxtTimestampBeyondAnyClock",
       [](auto& s, auto&) { ReplaceLine(s / "rgb.txt", 4, "1e300 rgb/0.000000.png"); }, kRun, 2,
       {"rgb.txt:4: the timestamp 1e300 is outside"}},
      {"RgbTxtTimestampWithTrailingText",
       [](auto& s, auto&) { ReplaceLine(s / "rgb.txt", 4, "0.0s rgb/0.000000.png"); }, kRun, 2,
       {"rgb.txt:4: expected a finite number for the timestamp, got '0.0s'"}},
      {"RgbTxtTimestampsDecrease", [](auto& s, auto&) { Append(s / "rgb.txt", "0.25 rgb/0.000000.png\n"); }, kRun, 2,
       {"rgb.txt:", "timestamps must increase"}},
      {"RgbTxtTimestampRepeated", [](auto& s, auto&) { ReplaceLine(s / "rgb.txt", 5, "0.000000 rgb/0.500000.png"); },
       kRun, 2, {"rgb.txt:5: timestamps must increase"}},
      {"RgbTxtVeryLongLine", [](auto& s, auto&) { ReplaceLine(s / "rgb.txt", 5, "0.5 " + std::string(10'000'000, 'x')); },
       kRun, 2, {"rgb.txt:5: line longer than 4096 characters: '0.5 xxxx"}},
      {"RgbTxtNulByte", [](auto& s, auto&) { ReplaceLine(s / "rgb.txt", 5, std::string("0.5 rgb\0x.png", 13)); }, kRun,
       2, {"rgb.txt:5: holds a NUL byte"}},
      {"RgbTxtPathAboveTheFolder", [](auto& s, auto&) { ReplaceLine(s / "rgb.txt", 4, "0.0 ../../../../etc/passwd"); },
       kRun, 2, {"rgb.txt:4: the image path '../../../../etc/passwd' leaves the sequence folder"}},
      {"RgbTxtAbsolutePath", [](auto& s, auto&) { ReplaceLine(s / "rgb.txt", 4, "0.0 /etc/passwd"); }, kRun, 2,
       {"rgb.txt:4: the image path '/etc/passwd' leaves the sequence folder"}},
      {"RgbTxtPathDownAndUpAgain", [](auto& s, auto&) { ReplaceLine(s / "rgb.txt", 4, "0.0 rgb/../../seq/rgb/0.000000.png"); },
       kRun, 2, {"rgb.txt:4: the image path", "leaves the sequence folder"}},
      {"RgbTxtListsAMissingImage", [](auto& s, auto&) { ReplaceLine(s / "rgb.txt", 6, "1.0 rgb/none.png"); }, kRun, 2,
       {"rgb.txt:6: image rgb/none.png does not exist"}},
      {"RgbTxtListsAFolder", [](auto& s, auto&) { ReplaceLine(s / "rgb.txt", 6, "1.0 rgb"); }, kRun, 2,
       {"rgb.txt:6: image rgb does not exist"}},
      {"DepthTxtTimestampNan", [](auto& s, auto&) { ReplaceLine(s / "depth.txt", 4, "nan depth/0.000000.png"); }, kRun,
       2, {"depth.txt:4: expected a finite number for the timestamp"}},
      {"DepthTxtPathAboveTheFolder", [](auto& s, auto&) { ReplaceLine(s / "depth.txt", 4, "0.0 ../x.png"); }, kRun, 2,
       {"depth.txt:4: the image path '../x.png' leaves the sequence folder"}},
      {"NoDepthWithinTheTolerance",
       [](auto& s, auto&) { WriteText(s / "depth.txt", "# depth\n1000.0 depth/0.000000.png\n"); }, kRun, 2,
       {"no usable frame"}},
      {"RgbTxtWithByteOrderMark", [](auto& s, auto&) { WriteText(s / "rgb.txt", "\xEF\xBB\xBF" + ReadText(s / "rgb.txt")); },
       kRun, 0, {"processed"}, Left::kNewRun},
      {"RgbTxtWithCrLfLineEnds",
       [](auto& s, auto&) {
         std::string text, in = ReadText(s / "rgb.txt");
         for (const char c : in) text += c == '\n' ? std::string("\r\n") : std::string(1, c);
         WriteText(s / "rgb.txt", text);
       },
       kRun, 0, {"processed"}, Left::kNewRun},

      // The images.
      {"DepthImageEightBit", [](auto& s, auto&) { fs::copy_file(ListedImage(s, "rgb.txt", 3), ListedImage(s, "depth.txt", 3), fs::copy_options::overwrite_existing); },
       kRun, 2, {"depth/1.000000.png: a depth image must be 16-bit single-channel"}},
      {"ColourImageSixteenBit", [](auto& s, auto&) { fs::copy_file(ListedImage(s, "depth.txt", 2), ListedImage(s, "rgb.txt", 2), fs::copy_options::overwrite_existing); },
       kRun, 2, {"rgb/0.500000.png: a colour image must be 8-bit"}},
      {"DepthImageTruncated",
       [](auto& s, auto&) { const fs::path p = ListedImage(s, "depth.txt", 4); WriteText(p, ReadText(p).substr(0, 60)); },
       kRun, 2, {"depth/1.500000.png: cannot decode image"}},
      {"DepthImageEmptyFile", [](auto& s, auto&) { WriteText(ListedImage(s, "depth.txt", 4), ""); }, kRun, 2,
       {"depth/1.500000.png: not a PNG or JPEG image"}},
      {"DepthImageIsText", [](auto& s, auto&) { WriteText(ListedImage(s, "depth.txt", 4), "not a png, but long enough\n"); },
       kRun, 2, {"depth/1.500000.png: not a PNG or JPEG image"}},
      {"DepthImageInAnotherFormat", [](auto& s, auto&) { WriteText(ListedImage(s, "depth.txt", 4), "P5\n64 48\n65535\n" + std::string(6144, '\1')); },
       kRun, 2, {"depth/1.500000.png: not a PNG or JPEG image"}},
      {"DepthImageOfTheWrongSize",
       [](auto& s, auto&) { fs::copy_file(ListedImage(s, "depth.txt", 1), s / "small.png"); Replace(s / "sequence.json", "\"width\": 64", "\"width\": 80"); },
       kRun, 2, {"depth/0.000000.png: is 64x48 but the camera", "is 80x48"}},
      {"DepthImageDeclaresAGigapixel", [](auto& s, auto&) { WriteText(ListedImage(s, "depth.txt", 2), PngHeader(40000, 40000)); },
       kRun, 2, {"depth/0.500000.png: the image is 40000x40000 pixels, more than the 16777216", "not decoded"}},
      {"ColourImageDeclaresAGigapixel", [](auto& s, auto&) { WriteText(ListedImage(s, "rgb.txt", 2), PngHeader(100000, 20000)); },
       kRun, 2, {"rgb/0.500000.png: the image is 100000x20000 pixels"}},
      {"ColourImageMissingOnDisk", [](auto& s, auto&) { fs::remove(ListedImage(s, "rgb.txt", 3)); }, kRun, 2,
       {"rgb.txt:6: image rgb/1.000000.png does not exist"}},

      // The odometry.
      {"MissingOdometry", [](auto& s, auto&) { fs::remove(s / "odometry.txt"); }, kRun, 2,
       {"odometry.txt: no such file; RoomSLAM needs the robot's odometry"}},
      {"OdometrySevenFields", [](auto& s, auto&) { ReplaceLine(s / "odometry.txt", 4, "0.5 1 1 0 0 0 1"); }, kRun, 2,
       {"odometry.txt:4: expected 8 fields"}},
      {"OdometryPositionNan", [](auto& s, auto&) { ReplaceLine(s / "odometry.txt", 4, "0.5 nan 1 0 0 0 0 1"); }, kRun,
       2, {"odometry.txt:4: expected a finite number for the tx"}},
      {"OdometryPositionHuge", [](auto& s, auto&) { ReplaceLine(s / "odometry.txt", 4, "0.5 1e308 1 0 0 0 0 1"); },
       kRun, 2, {"odometry.txt:4: the tx (m) 1e308 is outside [-100000, 100000]"}},
      {"OdometryPositionOverflows", [](auto& s, auto&) { ReplaceLine(s / "odometry.txt", 4, "0.5 1 -1e999 0 0 0 0 1"); },
       kRun, 2, {"odometry.txt:4: the ty (m) '-1e999' is out of range"}},
      {"OdometryZeroQuaternion", [](auto& s, auto&) { ReplaceLine(s / "odometry.txt", 4, "0.5 1 1 0 0 0 0 0"); }, kRun,
       2, {"odometry.txt:4: the quaternion is zero"}},
      {"OdometryQuaternionHuge", [](auto& s, auto&) { ReplaceLine(s / "odometry.txt", 4, "0.5 1 1 0 0 0 1e300 1"); },
       kRun, 2, {"odometry.txt:4: the qz 1e300 is outside"}},
      {"OdometryTimestampsDecrease", [](auto& s, auto&) { ReplaceLine(s / "odometry.txt", 5, "0.1 1 1 0 0 0 0 1"); },
       kRun, 2, {"odometry.txt:5: timestamps must increase"}},
      {"OdometryEmpty", [](auto& s, auto&) { WriteText(s / "odometry.txt", "# nothing\n"); }, kRun, 2,
       {"odometry.txt: holds no poses"}},
      {"OdometryOnAnotherClock",
       [](auto& s, auto&) { WriteText(s / "odometry.txt", "5000 0 0 0 0 0 0 1\n5001 0 0 0 0 0 0 1\n"); }, kRun, 2,
       {"no usable frame"}},
      {"OdometryIsBinary", [](auto& s, auto&) { WriteText(s / "odometry.txt", std::string("\x01\x02\0\x03", 4)); },
       kRun, 2, {"odometry.txt:1: holds a NUL byte"}},

      // The ground truth (optional, but checked when present).
      {"GroundTruthPositionHuge", [](auto& s, auto&) { ReplaceLine(s / "groundtruth.txt", 5, "1.0 1e308 1 0 0 0 0 1"); },
       kRun, 2, {"groundtruth.txt:5: the tx (m) 1e308 is outside"}},
      {"GroundTruthMalformed", [](auto& s, auto&) { ReplaceLine(s / "groundtruth.txt", 5, "1.0 1 1"); }, kRun, 2,
       {"groundtruth.txt:5: expected 8 fields"}},
      {"StataGroundTruthHeadingNan",
       [](auto&, auto& d) { WriteText(d / "gt.poses", "t_us,x,y,theta\n0,1,1,0\n500000,1.2,1,nan\n"); },
       "run {seq} -o {out} --groundtruth {dir}/gt.poses", 2, {"gt.poses:3: expected a finite number for the theta"}},
      {"StataGroundTruthThreeFields", [](auto&, auto& d) { WriteText(d / "gt.poses", "t_us,x,y,theta\n0,1,1\n"); },
       "run {seq} -o {out} --groundtruth {dir}/gt.poses", 2, {"gt.poses:2: expected 4 fields"}},

      // The detections.
      {"DetectionsSixFields", [](auto& s, auto&) { ReplaceLine(s / "detections.txt", 2, "0.0 chair 0.8 0 0 10"); }, kRun,
       2, {"detections.txt:2: expected 7 fields"}},
      {"DetectionScoreAboveOne", [](auto& s, auto&) { ReplaceLine(s / "detections.txt", 2, "0.0 chair 1.5 0 0 10 10"); },
       kRun, 2, {"detections.txt:2: the score 1.5 is outside [0, 1]"}},
      {"DetectionBoxReversed", [](auto& s, auto&) { ReplaceLine(s / "detections.txt", 2, "0.0 chair 0.8 10 0 5 10"); },
       kRun, 2, {"detections.txt:2: the box has x_max < x_min"}},
      {"DetectionCornerNan", [](auto& s, auto&) { ReplaceLine(s / "detections.txt", 2, "0.0 chair 0.8 0 nan 10 10"); },
       kRun, 2, {"detections.txt:2: expected a finite number for the y_min"}},
      {"DetectionCornerHuge", [](auto& s, auto&) { ReplaceLine(s / "detections.txt", 2, "0.0 chair 0.8 0 0 1e12 10"); },
       kRun, 2, {"detections.txt:2: the x_max 1e12 is outside"}},
      {"DetectionTimestampOverflows", [](auto& s, auto&) { ReplaceLine(s / "detections.txt", 2, "1e400 chair 0.8 0 0 1 1"); },
       kRun, 2, {"detections.txt:2: the timestamp '1e400' is out of range"}},

      // sequence.json.
      {"SequenceJsonMissingWithoutPreset", [](auto& s, auto&) { fs::remove(s / "sequence.json"); }, kRun, 2,
       {"sequence.json: no such file", "--camera"}},
      {"SequenceJsonNotJson", [](auto& s, auto&) { WriteText(s / "sequence.json", "{\"camera\": "); }, kRun, 2,
       {"sequence.json: not valid JSON"}},
      {"SequenceJsonEmpty", [](auto& s, auto&) { WriteText(s / "sequence.json", ""); }, kRun, 2,
       {"sequence.json: not valid JSON"}},
      {"SequenceJsonIsAnArray", [](auto& s, auto&) { WriteText(s / "sequence.json", "[1, 2]"); }, kRun, 2,
       {"sequence.json: expected a JSON object"}},
      {"SequenceJsonNumberOverflows", [](auto& s, auto&) { Replace(s / "sequence.json", "\"fx\": 52.5", "\"fx\": 1e999"); },
       kRun, 2, {"sequence.json:6: a number out of range", "1e999"}},
      {"SequenceJsonNegativeFocalLength", [](auto& s, auto&) { Replace(s / "sequence.json", "\"fx\": 52.5", "\"fx\": -52.5"); },
       kRun, 2, {"sequence.json: key 'camera.fx'"}},
      {"SequenceJsonFocalLengthAsText", [](auto& s, auto&) { Replace(s / "sequence.json", "\"fx\": 52.5", "\"fx\": \"52.5\""); },
       kRun, 2, {"sequence.json: key 'camera.fx': expected a number"}},
      {"SequenceJsonHugeCentre", [](auto& s, auto&) { Replace(s / "sequence.json", "\"cx\": 31.5", "\"cx\": 1e300"); },
       kRun, 2, {"sequence.json: key 'camera.cx'"}},
      {"SequenceJsonZeroWidth", [](auto& s, auto&) { Replace(s / "sequence.json", "\"width\": 64", "\"width\": 0"); },
       kRun, 2, {"sequence.json: key 'camera.width': expected 1 to 16384 pixels"}},
      {"SequenceJsonFractionalWidth", [](auto& s, auto&) { Replace(s / "sequence.json", "\"width\": 64", "\"width\": 64.5"); },
       kRun, 2, {"sequence.json: key 'camera.width': expected an integer"}},
      {"SequenceJsonTooManyPixels",
       [](auto& s, auto&) { Replace(s / "sequence.json", "\"width\": 64", "\"width\": 16000"); Replace(s / "sequence.json", "\"height\": 48", "\"height\": 16000"); },
       kRun, 2, {"sequence.json: key 'camera': width x height is more than"}},
      {"SequenceJsonMissingCamera", [](auto& s, auto&) { Replace(s / "sequence.json", "\"camera\":", "\"kamera\":"); },
       kRun, 2, {"sequence.json: key 'camera': missing"}},
      {"SequenceJsonCameraPoseMissingYaw", [](auto& s, auto&) { Replace(s / "sequence.json", "\"yaw\": -1.5707963267948963,", ""); },
       kRun, 2, {"sequence.json: key 'camera_pose.yaw': missing"}},
      {"SequenceJsonCameraHeightHuge", [](auto& s, auto&) { Replace(s / "sequence.json", "\"z\": 1.0", "\"z\": 1e200"); },
       kRun, 2, {"sequence.json: key 'camera_pose.z'"}},
      {"SequenceJsonBadGroundTruthFrame", [](auto& s, auto&) { Replace(s / "sequence.json", "\"groundtruth_frame\": \"base\"", "\"groundtruth_frame\": \"map\""); },
       kRun, 2, {"sequence.json: key 'groundtruth_frame': expected \"base\" or \"camera\""}},
      {"SequenceJsonWithByteOrderMark", [](auto& s, auto&) { WriteText(s / "sequence.json", "\xEF\xBB\xBF" + ReadText(s / "sequence.json")); },
       kRun, 0, {"processed"}, Left::kNewRun},
      {"SequenceWorldJsonBroken", [](auto& s, auto&) { WriteText(s / "world.json", "{\"format\": "); }, kRun, 2,
       {"world.json: not valid JSON"}},

      // The configuration.
      {"ConfigUnknownKey", [](auto&, auto& d) { WriteText(d / "c.json", R"({"format": "roomslam-config/1", "rooms": {"doorway": 1}})"); },
       "run {seq} -o {out} --config {dir}/c.json", 2, {"c.json: key 'rooms.doorway': unknown key"}},
      {"ConfigUnknownSection", [](auto&, auto& d) { WriteText(d / "c.json", R"({"format": "roomslam-config/1", "roomz": {}})"); },
       "run {seq} -o {out} --config {dir}/c.json", 2, {"c.json: key 'roomz': unknown section"}},
      {"ConfigWrongType", [](auto&, auto& d) { WriteText(d / "c.json", R"({"format": "roomslam-config/1", "rooms": {"doorway_m": "wide"}})"); },
       "run {seq} -o {out} --config {dir}/c.json", 2, {"c.json: key 'rooms.doorway_m': expected a number"}},
      {"ConfigOutOfRange", [](auto&, auto& d) { WriteText(d / "c.json", R"({"format": "roomslam-config/1", "rooms": {"doorway_m": -1}})"); },
       "run {seq} -o {out} --config {dir}/c.json", 2, {"c.json: key 'rooms.doorway_m': must lie in"}},
      {"ConfigNumberOverflows", [](auto&, auto& d) { WriteText(d / "c.json", "{\"format\": \"roomslam-config/1\",\n \"rooms\": {\"doorway_m\": 1e999}}"); },
       "run {seq} -o {out} --config {dir}/c.json", 2, {"c.json:2: a number out of range"}},
      {"ConfigNotJson", [](auto&, auto& d) { WriteText(d / "c.json", "rooms.doorway_m = 1"); },
       "run {seq} -o {out} --config {dir}/c.json", 2, {"c.json: not valid JSON"}},
      {"ConfigWrongFormat", [](auto&, auto& d) { WriteText(d / "c.json", R"({"format": "roomslam-config/9"})"); },
       "run {seq} -o {out} --config {dir}/c.json", 2, {"c.json: key 'format'"}},
      {"ConfigCheckedByTheConfigCommand", [](auto&, auto& d) { WriteText(d / "c.json", R"({"format": "roomslam-config/1", "rooms": {"doorway": 1}})"); },
       "config --config {dir}/c.json", 2, {"c.json: key 'rooms.doorway': unknown key"}, Left::kNoOutput},

      // World files (simulate).
      {"WorldMissing", none, kSim, 2, {"w.json: no such file"}, Left::kNoOutput},
      {"WorldNotJson", [](auto&, auto& d) { WriteText(d / "w.json", "walls: []"); }, kSim, 2, {"w.json: not valid JSON"}, Left::kNoOutput},
      {"WorldWrongFormat", [](auto&, auto& d) { WriteText(d / "w.json", R"({"format": "roomslam-world/7", "walls": [], "path": []})"); },
       kSim, 2, {"w.json: key 'format'"}, Left::kNoOutput},
      {"WorldWallWithoutEnd", [](auto&, auto& d) { World(d, R"("walls": [{"from": [0, 0]}], "path": [[1, 1], [2, 1]]})"); },
       kSim, 2, {"w.json: key 'walls[0].to': missing"}, Left::kNoOutput},
      {"WorldWallOfNoLength", [](auto&, auto& d) { World(d, R"("walls": [{"from": [1, 1], "to": [1, 1]}], "path": [[1, 1], [2, 1]]})"); },
       kSim, 2, {"w.json: key 'walls[0]': a wall needs two distinct end points"}, Left::kNoOutput},
      {"WorldWallEndOverflows", [](auto&, auto& d) { World(d, "\"walls\": [{\"from\": [0, 0],\n\"to\": [1e999, 0]}], \"path\": [[1, 1], [2, 1]]}"); },
       kSim, 2, {"w.json:2: a number out of range"}, Left::kNoOutput},
      {"WorldWallEndFarAway", [](auto&, auto& d) { World(d, R"("walls": [{"from": [0, 0], "to": [1e7, 0]}], "path": [[1, 1], [2, 1]]})"); },
       kSim, 2, {"w.json: key 'walls[0].to[0]': expected a number in [-100000.0, 100000.0]"}, Left::kNoOutput},
      {"WorldPathOfOneWaypoint", [](auto&, auto& d) { World(d, std::string(kWalls) + R"("path": [[1, 1]]})"); }, kSim, 2,
       {"w.json: key 'path': the path needs at least 2 waypoints"}, Left::kNoOutput},
      {"WorldPathWaypointFarAway", [](auto&, auto& d) { World(d, std::string(kWalls) + R"("path": [[1, 1], [1e9, 1]]})"); },
       kSim, 2, {"w.json: key 'path[1][0]'"}, Left::kNoOutput},
      {"WorldPathTooLongToSimulate", [](auto&, auto& d) { World(d, std::string(kWalls) + R"("path": [[1, 1], [90000, 1], [1, 1]]})"); },
       "simulate {dir}/w.json -o {dir}/sim --width 64 --height 48 --rate 30", 2,
       {"w.json: key 'path': the path takes", "more than the 2000000 frames"}, Left::kNoOutput},
      {"WorldPathRepeatsAWaypoint", [](auto&, auto& d) { World(d, std::string(kWalls) + R"("path": [[1, 1], [1, 1]]})"); },
       kSim, 2, {"w.json: key 'path[1]': repeats the waypoint before it"}, Left::kNoOutput},
      {"WorldObjectOfNoClass", [](auto&, auto& d) { World(d, std::string(kWalls) + R"("objects": [{"class": "spaceship", "position": [1, 2], "size": [1, 1, 1]}], "path": [[1, 1], [2, 1]]})"); },
       kSim, 2, {"w.json: key 'objects[0].class': 'spaceship' is not a COCO class name"}, Left::kNoOutput},
      {"WorldObjectNegativeSize", [](auto&, auto& d) { World(d, std::string(kWalls) + R"("objects": [{"class": "chair", "position": [1, 2], "size": [1, -1, 1]}], "path": [[1, 1], [2, 1]]})"); },
       kSim, 2, {"w.json: key 'objects[0].size'"}, Left::kNoOutput},
      {"WorldObjectHugeSize", [](auto&, auto& d) { World(d, std::string(kWalls) + R"("objects": [{"class": "chair", "position": [1, 2], "size": [1, 1e9, 1]}], "path": [[1, 1], [2, 1]]})"); },
       kSim, 2, {"w.json: key 'objects[0].size': expected positive width, depth and height of at most"}, Left::kNoOutput},
      {"WorldRoomOfTwoCorners", [](auto&, auto& d) { World(d, std::string(kWalls) + R"("rooms": [{"polygon": [[0, 0], [1, 0]]}], "path": [[1, 1], [2, 1]]})"); },
       kSim, 2, {"w.json: key 'rooms[0].polygon': a room polygon needs at least 3 corners"}, Left::kNoOutput},
      {"WorldWallsNotAnArray", [](auto&, auto& d) { World(d, R"("walls": {"a": 1}, "path": [[1, 1], [2, 1]]})"); },
       kSim, 2, {"w.json: key 'walls': expected an array"}, Left::kNoOutput},
      {"SimulateIntoAFolderOfOtherFiles",
       [](auto&, auto& d) { World(d, std::string(kWalls) + R"("path": [[1, 1], [2, 1]]})"); WriteText(d / "mine" / "notes.txt", "x"); },
       "simulate {dir}/w.json -o {dir}/mine --width 64 --height 48 --rate 2", 2, {"mine: exists and holds 'notes.txt'"},
       Left::kNoOutput},
      {"SimulateIntoAFile", [](auto&, auto& d) { World(d, std::string(kWalls) + R"("path": [[1, 1], [2, 1]]})"); },
       "simulate {dir}/w.json -o {dir}/w.json --width 64 --height 48 --rate 2", 2, {"-o: the output set in '{dir}/w.json' would replace", "(WORLD), which this command reads"},
       Left::kNoOutput},

      // map.json (floorplan).
      {"FloorPlanMissingMap", none, "floorplan {dir}/map.json -o {dir}/p.png", 2, {"map.json: no such file"}, Left::kNoOutput},
      {"FloorPlanMapWrongFormat", [](auto&, auto& d) { WriteText(d / "map.json", R"({"format": "roomslam-map/0", "rooms": []})"); },
       "floorplan {dir}/map.json -o {dir}/p.png", 2, {"map.json: key 'format'"}, Left::kNoOutput},
      {"FloorPlanMapTruncated", [](auto&, auto& d) { WriteText(d / "map.json", std::string(kMapStart) + R"("rooms": [{"id": 1, )"); },
       "floorplan {dir}/map.json -o {dir}/p.png", 2, {"map.json: not valid JSON"}, Left::kNoOutput},
      {"FloorPlanObjectPositionAsText",
       [](auto&, auto& d) { WriteText(d / "map.json", std::string(kMapStart) + R"("rooms": [], "objects": [{"id": 1, "class": "chair", "position": "here", "room": 0, "observations": 3}]})"); },
       "floorplan {dir}/map.json -o {dir}/p.png", 2, {"map.json: key 'objects[0].position': expected an array of 2 numbers"},
       Left::kNoOutput},
      {"FloorPlanObjectFarAway",
       [](auto&, auto& d) { WriteText(d / "map.json", std::string(kMapStart) + R"("rooms": [], "objects": [{"id": 1, "class": "chair", "position": [1e30, 0], "room": 0, "observations": 3}]})"); },
       "floorplan {dir}/map.json -o {dir}/p.png", 2, {"map.json: key 'objects[0].position[0]'"}, Left::kNoOutput},
      {"FloorPlanNumberOverflows",
       [](auto&, auto& d) { WriteText(d / "map.json", std::string(kMapStart) + "\n\"rooms\": [],\n \"objects\": [{\"position\": [1e999, 0]}]}"); },
       "floorplan {dir}/map.json -o {dir}/p.png", 2, {"map.json:3: a number out of range"}, Left::kNoOutput},

      // eval and plot-stats.
      {"EvalMissingGroundTruth", none, "eval --gt {dir}/none.txt --est {seq}/groundtruth.txt", 2, {"none.txt: no such file"},
       Left::kNoOutput},
      {"EvalEstimateMalformed", [](auto&, auto& d) { WriteText(d / "est.txt", "1.0 0 0 0 0 0 0 1\n2.0 0 0\n"); },
       "eval --gt {seq}/groundtruth.txt --est {dir}/est.txt", 2, {"est.txt:2: expected 8 fields"}, Left::kNoOutput},
      {"EvalEstimateHugePosition", [](auto&, auto& d) { WriteText(d / "est.txt", "1.0 1e300 0 0 0 0 0 1\n"); },
       "eval --gt {seq}/groundtruth.txt --est {dir}/est.txt", 2, {"est.txt:1: the tx (m) 1e300 is outside"}, Left::kNoOutput},
      {"PlotStatsWrongHeader", [](auto&, auto& d) { WriteText(d / "stats.csv", "frame,nodes\n1,2\n"); },
       "plot-stats {dir}/stats.csv -o {dir}/p.png", 2, {"stats.csv:1: expected the header"}, Left::kNoOutput},
      {"PlotStatsNanValue",
       [](auto&, auto& d) { WriteText(d / "stats.csv", "frame,timestamp,room,nodes,edges,frontend_ms,backend_ms\n0,0,1,nan,2,1,1\n"); },
       "plot-stats {dir}/stats.csv -o {dir}/p.png", 2, {"stats.csv:2: expected a finite number for the nodes"}, Left::kNoOutput},
      {"PlotStatsNegativeTime",
       [](auto&, auto& d) { WriteText(d / "stats.csv", "frame,timestamp,room,nodes,edges,frontend_ms,backend_ms\n0,0,1,3,2,1,-5\n"); },
       "plot-stats {dir}/stats.csv -o {dir}/p.png", 2, {"stats.csv:2: the backend_ms -5 is outside"}, Left::kNoOutput},
  };
}

}  // namespace

// The sequence, its bag and a run of it that every case copies: made once for all of them.
void BadInput::SetUpTestSuite() {
  fixture_ = testing::SharedFixture("bad_input", [](const fs::path& dir) {
    WriteText(dir / "box.json", testing::kBoxWorldJson);
    const Outcome sim = RunRoomslam("simulate " + (dir / "box.json").string() + " -o " + (dir / "seq").string() +
                                    " --width 64 --height 48 --rate 2 --bag " + (dir / "seq.bag").string());
    ASSERT_EQ(sim.status, 0) << sim.output;
    const Outcome run = RunRoomslam("run " + (dir / "seq").string() + " -o " + (dir / "previous").string());
    ASSERT_EQ(run.status, 0) << run.output;
  });
}

namespace {

// Every file below `folder` with its content, but what lies in `except` and the hidden lock
// files at the top (a lock file stays, by design).
std::map<std::string, std::string> Contents(const fs::path& folder, const fs::path& except = {}) {
  std::map<std::string, std::string> files;
  if (!fs::exists(folder)) return files;
  for (auto it = fs::recursive_directory_iterator(folder); it != fs::recursive_directory_iterator(); ++it) {
    if (!except.empty() && it->path() == except) {
      it.disable_recursion_pending();
      continue;
    }
    const std::string name = it->path().filename().string();
    if (it.depth() == 0 && name.size() > 5 && name[0] == '.' && name.ends_with(".lock")) continue;
    if (it->is_regular_file()) files[fs::relative(it->path(), folder).string()] = ReadText(it->path());
  }
  return files;
}

// The names of the files that differ between two Contents (a failure lists these, not the bytes).
std::string Differences(const std::map<std::string, std::string>& a, const std::map<std::string, std::string>& b) {
  std::string names;
  for (const auto& [name, content] : a) {
    if (!b.count(name) || b.at(name) != content) names += " " + name;
  }
  for (const auto& [name, content] : b) {
    if (!a.count(name)) names += " " + name + " (new)";
  }
  return names;
}

TEST_P(BadInput, ExitsWithItsStatusNamesTheProblemAndLeavesOutAsItWas) {
  const Case& c = GetParam();
  TempDir dir;
  const fs::path seq = dir / "seq", out = dir / "out";
  ASSERT_TRUE(fs::exists(fixture_ / ".complete"));
  fs::copy(fixture_ / "seq", seq, fs::copy_options::recursive);
  fs::copy(fixture_ / "previous", out, fs::copy_options::recursive);
  fs::copy_file(fixture_ / "seq.bag", dir / "seq.bag");
  const auto previous = Contents(out);
  c.setup(seq, dir.path());
  if (HasFailure()) return;
  // Everything beside OUT (the sequence, the bag, the files a case made): a command that fails
  // changes none of it, and writes nothing new there.
  const auto inputs = Contents(dir.path(), out);
  const std::map<std::string, std::string> paths = {{"{seq}", seq.string()}, {"{out}", out.string()},
                                                    {"{dir}", dir.path().string()}};
  const Outcome outcome = RunRoomslam(Substitute(c.command, paths));
  EXPECT_EQ(outcome.status, c.status) << outcome.output;
  for (const std::string& message : c.messages) {
    EXPECT_NE(outcome.output.find(Substitute(message, paths)), std::string::npos)
        << "lacks '" << Substitute(message, paths) << "':\n" << outcome.output.substr(0, 2000);
  }
  EXPECT_EQ(outcome.output.find("internal error"), std::string::npos) << outcome.output;
  EXPECT_LT(outcome.output.size(), 4000u) << "a message quotes too much of the input";
  if (c.left == Left::kNewRun) {
    for (const char* name : {"map.json", "trajectory.txt", "stats.csv", "floorplan.png", "floorplan.svg"}) {
      EXPECT_TRUE(fs::is_regular_file(out / name)) << name;
    }
  } else {
    const auto now = Contents(out);
    EXPECT_TRUE(now == previous) << "OUT changed:" << Differences(previous, now);
  }
  if (outcome.status != 0) {
    const auto now = Contents(dir.path(), out);
    EXPECT_TRUE(now == inputs) << "a failed command changed its inputs:" << Differences(inputs, now);
  }
  // Beside OUT: no staging folder, no half-written file; at most the lock file of OUT.
  for (const auto& entry : fs::directory_iterator(dir.path())) {
    const std::string name = entry.path().filename().string();
    EXPECT_TRUE(name[0] != '.' || name == ".out.lock" || name == ".mine.lock") << "left behind: " << name;
  }
}

}  // namespace

INSTANTIATE_TEST_SUITE_P(Cases, BadInput, ::testing::ValuesIn(Cases()), CaseName);

}  // namespace roomslam::bad_input
