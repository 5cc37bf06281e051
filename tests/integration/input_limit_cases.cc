// What an input may be: a regular file (a FIFO with no writer, a device, /dev/zero are refused
// before they are read), of at most a stated size; a frame's images decoded afresh, never another
// frame's pixels; flags within their bounds. Each refused with exit 2, naming the file or flag.

#include <sys/stat.h>

#include <opencv2/imgcodecs.hpp>

#include "tests/integration/bad_input_cases.h"

namespace roomslam::bad_input {
namespace {

std::uint32_t Crc32(const std::string& bytes) {
  std::uint32_t crc = 0xffffffffu;
  for (const unsigned char b : bytes) {
    crc ^= b;
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

// The PNG at `path` with byte `at` of its IHDR data set to `value` (0..3 width, 4..7 height, 8 bit
// depth, 9 colour type), and the chunk's CRC made to match again unless `break_crc`.
void EditIhdr(const fs::path& path, std::vector<std::pair<int, unsigned char>> edits, bool break_crc) {
  std::string png = ReadText(path);
  ASSERT_EQ(png.substr(12, 4), "IHDR") << path;
  for (const auto& [at, value] : edits) png[static_cast<std::size_t>(16 + at)] = static_cast<char>(value);
  std::uint32_t crc = Crc32(png.substr(12, 17));
  if (break_crc) crc = ~crc;
  for (int i = 0; i < 4; ++i) png[static_cast<std::size_t>(29 + i)] = static_cast<char>(crc >> (24 - 8 * i));
  WriteText(path, png);
}

void Fifo(const fs::path& path) {
  fs::remove(path);
  ASSERT_EQ(::mkfifo(path.c_str(), 0644), 0) << path;
}

// A JSON file padded with spaces to `mib` MiB before its last brace.
void Pad(const fs::path& path, int mib) {
  std::string text = ReadText(path);
  const std::size_t brace = text.rfind('}');
  text.insert(brace, std::string(static_cast<std::size_t>(mib) << 20, ' '));
  WriteText(path, text);
}

const char* kNotAFile = "is not a regular file (a FIFO, a socket or a device)";
const char* kMap = R"({"format": "roomslam-map/1", "objects": [], "rooms": [{"id": 0, "walls": [
  {"id": 0, "rho": 0, "theta": 10000, "real": true}, {"id": 1, "rho": 4, "theta": 0, "real": true},
  {"id": 2, "rho": 3, "theta": 1.5708, "real": true}, {"id": 3, "rho": 0, "theta": 1.5708, "real": true}],
  "polygon": [[0, 0], [4, 0], [4, 3], [0, 3]]}]})";

std::vector<Case> InputLimitCases() {
  const auto none = [](const fs::path&, const fs::path&) {};
  const auto world = [](const fs::path&, const fs::path& d) { World(d, std::string(kWalls) + R"("path": [[1, 1], [3, 1]]})"); };
  return {
      // Inputs that are no regular files: a FIFO that nobody writes would block the program.
      {"RgbTxtIsAFifo", [](auto& s, auto&) { Fifo(s / "rgb.txt"); }, kRun, 2, {"rgb.txt: ", kNotAFile}},
      {"DepthTxtIsAFifo", [](auto& s, auto&) { Fifo(s / "depth.txt"); }, kRun, 2, {"depth.txt: ", kNotAFile}},
      {"OdometryTxtIsAFifo", [](auto& s, auto&) { Fifo(s / "odometry.txt"); }, kRun, 2, {"odometry.txt: ", kNotAFile}},
      {"SequenceJsonIsAFifo", [](auto& s, auto&) { Fifo(s / "sequence.json"); }, kRun, 2, {"sequence.json: ", kNotAFile}},
      {"DetectionsTxtIsAFifo", [](auto& s, auto&) { Fifo(s / "detections.txt"); }, kRun, 2, {"detections.txt: ", kNotAFile}},
      {"GroundTruthTxtIsAFifo", [](auto& s, auto&) { Fifo(s / "groundtruth.txt"); }, kRun, 2, {"groundtruth.txt: ", kNotAFile}},
      {"ConfigIsAFifo", [](auto&, auto& d) { Fifo(d / "c.json"); }, "run {seq} -o {out} --config {dir}/c.json", 2,
       {"c.json: ", kNotAFile}},
      {"DetectorModelIsAFifo",
       [](auto&, auto& d) {
         Fifo(d / "m.onnx");
         WriteText(d / "c.json", R"({"format": "roomslam-config/1", "detector": {"type": "yolo", "model": ")" +
                                     (d / "m.onnx").string() + "\"}}");
       },
       "run {seq} -o {out} --config {dir}/c.json", 2, {"m.onnx: ", kNotAFile}},
      {"WorldIsAFifo", [](auto&, auto& d) { Fifo(d / "w.json"); }, kSim, 2, {"w.json: ", kNotAFile}, Left::kNoOutput},
      {"EvalGroundTruthIsAFifo", [](auto&, auto& d) { Fifo(d / "gt.txt"); },
       "eval --gt {dir}/gt.txt --est {out}/trajectory.txt", 2, {"gt.txt: ", kNotAFile}, Left::kNoOutput},
      {"FloorPlanMapIsAFifo", [](auto&, auto& d) { Fifo(d / "map.json"); }, "floorplan {dir}/map.json -o {dir}/p.png", 2,
       {"map.json: ", kNotAFile}, Left::kNoOutput},
      {"ConfigIsDevZero", none, "run {seq} -o {out} --config /dev/zero", 2, {"/dev/zero: ", kNotAFile}},
      {"SequenceJsonLinksToDevZero",
       [](auto& s, auto&) { fs::remove(s / "sequence.json"); fs::create_symlink("/dev/zero", s / "sequence.json"); }, kRun, 2,
       {"sequence.json: ", kNotAFile}},
      {"WorldIsDevZero", none, "simulate /dev/zero -o {dir}/sim", 2, {"/dev/zero: ", kNotAFile}, Left::kNoOutput},
      {"EvalGroundTruthFromStdin", none, "eval --gt /dev/stdin --est {out}/trajectory.txt < /dev/null", 2,
       {"/dev/stdin: ", kNotAFile}, Left::kNoOutput},
      // Inputs beyond their size: their parsed form would cost too much memory.
      {"SequenceJsonOverItsCap", [](auto& s, auto&) { Pad(s / "sequence.json", 2); }, kRun, 2,
       {"sequence.json: holds 2.0 MiB, more than the 1.0 MiB an input of its kind may hold"}},
      {"ConfigOverItsCap",
       [](auto&, auto& d) { WriteText(d / "c.json", R"({"format": "roomslam-config/1"})"); Pad(d / "c.json", 3); },
       "run {seq} -o {out} --config {dir}/c.json", 2, {"c.json: holds 3.0 MiB, more than the 1.0 MiB"}},
      {"WorldOverItsCap", [](auto&, auto& d) { World(d, std::string(kWalls) + R"("path": [[1, 1], [3, 1]]})"); Pad(d / "w.json", 17); },
       kSim, 2, {"w.json: holds 17.0 MiB, more than the 16.0 MiB"}, Left::kNoOutput},
      // A frame's boxes beyond a detector's: the lowest scored are dropped, with a warning.
      {"DetectionsOfTwentyThousandBoxesInAFrame",
       [](auto& s, auto&) {
         std::string text = ReadText(s / "detections.txt");
         for (int i = 0; i < 20000; ++i) text += "0.0 chair 0.3 " + std::to_string(i % 60) + " 1 " + std::to_string(i % 60 + 3) + " 9\n";
         WriteText(s / "detections.txt", text);
       },
       kRun, 0, {"1 frames held more than 300 detector boxes", "are dropped"}, Left::kNewRun},

      // Images: never another frame's pixels, never another size than the camera's.
      {"ColourPngHeaderCrcBrokenAtFrameFive", [](auto& s, auto&) { EditIhdr(ListedImage(s, "rgb.txt", 5), {}, true); },
       kRun, 2, {"rgb/2.000000.png: cannot decode image"}},
      {"ColourPngOfNoPixelsAtFrameFive",
       [](auto& s, auto&) { EditIhdr(ListedImage(s, "rgb.txt", 5), {{2, 0}, {3, 0}, {6, 0}, {7, 0}}, false); }, kRun, 2,
       {"rgb/2.000000.png: cannot decode image"}},
      {"ColourPngOfBitDepthSevenAtFrameFive", [](auto& s, auto&) { EditIhdr(ListedImage(s, "rgb.txt", 5), {{8, 7}}, false); },
       kRun, 2, {"rgb/2.000000.png: cannot decode image"}},
      {"ColourPngOfColourTypeFiveAtFrameFive", [](auto& s, auto&) { EditIhdr(ListedImage(s, "rgb.txt", 5), {{9, 5}}, false); },
       kRun, 2, {"rgb/2.000000.png: cannot decode image"}},
      {"DepthPngHeaderCrcBrokenAtFrameFive", [](auto& s, auto&) { EditIhdr(ListedImage(s, "depth.txt", 5), {}, true); },
       kRun, 2, {"depth/2.000000.png: cannot decode image"}},
      {"ColourImageOfAnotherSize",
       [](auto& s, auto&) { ASSERT_TRUE(cv::imwrite(ListedImage(s, "rgb.txt", 3).string(), cv::Mat(60, 80, CV_8UC3, cv::Scalar(90, 120, 150)))); },
       kRun, 2, {"rgb/1.000000.png: is 80x60 but the camera", "is 64x48"}},

      // The smaller ones: each names its file and line, or its flag.
      {"DepthTxtEmpty", [](auto& s, auto&) { WriteText(s / "depth.txt", "# depth maps\n"); }, kRun, 2,
       {"{seq}/depth.txt: lists no images"}},
      {"RgbTxtImagePathTooLongForAName",
       [](auto& s, auto&) { ReplaceLine(s / "rgb.txt", 5, "0.5 rgb/" + std::string(3990, 'x') + ".png"); }, kRun, 2,
       {"rgb.txt:5: the image path 'rgb/xxxx", "is too long for a file system"}},
      {"SequenceJsonOfAFutureFormat",
       [](auto& s, auto&) { Replace(s / "sequence.json", "roomslam-sequence/1", "roomslam-sequence/9"); }, kRun, 2,
       {"sequence.json: key 'format': expected \"roomslam-sequence/1\""}},
      {"SeedNegative", world, "simulate {dir}/w.json -o {dir}/sim --seed -1", 2, {"--seed: '-1' is not a whole number"},
       Left::kNoOutput},
      {"SeedBeyondSixtyFourBits", world, "simulate {dir}/w.json -o {dir}/sim --seed 99999999999999999999", 2,
       {"--seed: '99999999999999999999' is not a whole number"}, Left::kNoOutput},
      {"SeedWithASign", world, "simulate {dir}/w.json -o {dir}/sim --seed +5", 2, {"--seed"}, Left::kNoOutput},
      {"CameraPresetUnknownBesideSequenceJson", none, "run {seq} -o {out} --camera fr9", 2,
       {"--camera: unknown camera preset 'fr9'"}},
      {"EvalMaxDifferenceNegative", none, "eval --gt {seq}/groundtruth.txt --est {out}/trajectory.txt --max-difference -1",
       2, {"--max-difference: must be a time above 0"}, Left::kNoOutput},
      {"EvalMaxDifferenceNan", none, "eval --gt {seq}/groundtruth.txt --est {out}/trajectory.txt --max-difference nan", 2,
       {"--max-difference"}, Left::kNoOutput},
      {"EvalDeltaInfinite", none, "eval --gt {seq}/groundtruth.txt --est {out}/trajectory.txt --delta inf", 2,
       {"--delta"}, Left::kNoOutput},
      {"ViewWidthZero", none, "view {seq} --width 0", 2, {"--width"}, Left::kNoOutput},
      {"ViewUnknownKey", none, "view {seq} --keys space,bogus", 2, {"--keys: unknown key 'bogus'"}, Left::kNoOutput},
      {"ViewWaitOfNoTime", none, "view {seq} --keys wait:soon", 2, {"--keys: 'wait:soon'"}, Left::kNoOutput},
      {"ViewWithoutADisplay", none, "view {seq}", 2, {"DISPLAY: is not set"}, Left::kNoOutput},
      {"MapWallThetaFarOutside", [](auto&, auto& d) { WriteText(d / "map.json", kMap); },
       "floorplan {dir}/map.json -o {dir}/p.png", 2, {"map.json: key 'rooms[0].walls[0].theta'"}, Left::kNoOutput},
      {"ExtrinsicsGigametres", none, "run {seq} -o {out} --extrinsics '1e9 0 1 0 0 0'", 2,
       {"--extrinsics", "the x 1e+09 is outside [-1000, 1000] m"}},
      {"ExtrinsicsTwoKilometres", none, "run {seq} -o {out} --extrinsics '0 2000 1 0 0 0'", 2, {"the y 2000 is outside"}},
      {"ExtrinsicsAngleHuge", none, "run {seq} -o {out} --extrinsics '0 0 1 1e200 0 0'", 2, {"the roll 1e+200 is outside"}},
  };
}

}  // namespace

INSTANTIATE_TEST_SUITE_P(InputLimits, BadInput, ::testing::ValuesIn(InputLimitCases()), CaseName);

}  // namespace roomslam::bad_input
