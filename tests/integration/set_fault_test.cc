// Faults while a command writes a set of outputs that is more than one folder's files, and faults
// of the machine around it: `simulate --bag` interrupted, or out of file space, while it writes
// the bag; `demo` killed while it maps; a display that does not answer; an address space too
// small to render in. Each checks the exit status, the message and what is left.

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "tests/integration/cli_util.h"
#include "tests/test_util.h"

namespace roomslam {
namespace {

namespace fs = std::filesystem;
using testing::Outcome;
using testing::Process;
using testing::ReadText;
using testing::RunRoomslam;
using testing::TempDir;
using testing::WaitFor;
using testing::WriteText;

std::vector<std::string> Entries(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(folder)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

const std::string kDemoWorld = std::string(ROOMSLAM_SOURCE_DIR) + "/assets/worlds/demo.json";

// A set that `simulate --bag` wrote before: its folder and its bag, markers that must stay.
void WritePreviousSimulation(const fs::path& dir) {
  WriteText(dir / "seq" / "rgb.txt", "# the previous sequence\n");
  WriteText(dir / "s.bag", "the previous bag");
  WriteText(dir / "s.detections.txt", "# the previous detections\n");
}

void ExpectPreviousSimulation(const fs::path& dir) {
  EXPECT_EQ(ReadText(dir / "seq" / "rgb.txt"), "# the previous sequence\n");
  EXPECT_EQ(ReadText(dir / "s.bag"), "the previous bag");
  EXPECT_EQ(ReadText(dir / "s.detections.txt"), "# the previous detections\n");
  EXPECT_EQ(Entries(dir / "seq"), (std::vector<std::string>{"rgb.txt"}));
}

class SimulateBagInterrupted : public ::testing::TestWithParam<int> {};

TEST_P(SimulateBagInterrupted, WhileTheBagIsWrittenLeavesThePreviousSetWhole) {
  const int signal = GetParam();
  TempDir dir;
  WritePreviousSimulation(dir.path());
  Process sim({"simulate", kDemoWorld, "-o", (dir / "seq").string(), "--width", "64", "--height", "48", "--rate", "10",
               "--bag", (dir / "s.bag").string()},
              dir / "log.txt");
  // The bag's temporary file: the sequence is simulated and the bag is being written.
  ASSERT_TRUE(WaitFor(dir / (".s.tmp-" + std::to_string(sim.pid()) + ".bag"))) << ReadText(dir / "log.txt");
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  sim.Signal(signal);
  EXPECT_EQ(sim.Wait(), 128 + signal) << ReadText(dir / "log.txt");
  EXPECT_NE(ReadText(dir / "log.txt").find(signal == SIGINT ? "interrupted by SIGINT" : "interrupted by SIGTERM"),
            std::string::npos);
  ExpectPreviousSimulation(dir.path());
  EXPECT_EQ(Entries(dir.path()), (std::vector<std::string>{".seq.lock", "log.txt", "s.bag", "s.detections.txt", "seq"}));
}

INSTANTIATE_TEST_SUITE_P(Signals, SimulateBagInterrupted, ::testing::Values(SIGINT, SIGTERM),
                         [](const ::testing::TestParamInfo<int>& p) { return p.param == SIGINT ? "Sigint" : "Sigterm"; });

// A file size limit makes the bag's writes fail as a full disk does (the images, a few KB each,
// fit): the error is reported, and nothing of the new set replaces the previous one.
TEST(SimulateBag, AWriteThatFailsLeavesThePreviousSetWhole) {
  TempDir dir;
  WritePreviousSimulation(dir.path());
  WriteText(dir / "box.json", testing::kBoxWorldJson);
  const Outcome sim = RunRoomslam("simulate " + (dir / "box.json").string() + " -o " + (dir / "seq").string() +
                                      " --width 64 --height 48 --rate 30 --bag " + (dir / "s.bag").string(),
                                  "bash -c 'ulimit -f 1024; exec \"$0\" \"$@\"'");
  EXPECT_EQ(sim.status, 1) << sim.output;
  EXPECT_NE(sim.output.find("s.bag: cannot write: File too large"), std::string::npos) << sim.output;
  ExpectPreviousSimulation(dir.path());
  EXPECT_EQ(Entries(dir.path()),
            (std::vector<std::string>{".seq.lock", "box.json", "s.bag", "s.detections.txt", "seq"}));
}

TEST(Demo, KilledWhileItMapsLeavesThePreviousDemoWhole) {
  TempDir dir;
  const fs::path out = dir / "demo";
  WriteText(out / "sequence" / "rgb.txt", "# the previous demo's sequence\n");
  WriteText(out / "map.json", "the previous map");
  Process demo({"demo", "-o", out.string(), "--width", "64", "--height", "48"}, dir / "log.txt");
  // The simulated sequence is whole (sequence.json is its last file): mapping has begun.
  ASSERT_TRUE(WaitFor(dir / (".demo.tmp-" + std::to_string(demo.pid())) / "sequence" / "sequence.json"))
      << ReadText(dir / "log.txt");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  demo.Signal(SIGKILL);
  EXPECT_EQ(demo.Wait(), 128 + SIGKILL);
  EXPECT_EQ(Entries(out), (std::vector<std::string>{"map.json", "sequence"}));
  EXPECT_EQ(ReadText(out / "map.json"), "the previous map");
  EXPECT_EQ(Entries(out / "sequence"), (std::vector<std::string>{"rgb.txt"}));
  EXPECT_EQ(ReadText(out / "sequence" / "rgb.txt"), "# the previous demo's sequence\n");
}

// A small sequence of the box world, for the viewer, as DIR/seq.
void SimulateBox(const TempDir& dir) {
  WriteText(dir / "box.json", testing::kBoxWorldJson);
  const Outcome sim = RunRoomslam("simulate " + (dir / "box.json").string() + " -o " + (dir / "seq").string() +
                                  " --width 64 --height 48 --rate 2");
  ASSERT_EQ(sim.status, 0) << sim.output;
}

TEST(View, ADisplayThatNoServerServesIsRefused) {
  TempDir dir;
  SimulateBox(dir);
  const Outcome view = RunRoomslam("view " + (dir / "seq").string(), "DISPLAY=:99");
  EXPECT_EQ(view.status, 2) << view.output;
  EXPECT_NE(view.output.find("DISPLAY: cannot open the X display ':99'"), std::string::npos) << view.output;
}

// A stale forwarding: something accepts the connection but never answers the X protocol.
TEST(View, ADisplayThatNeverAnswersIsRefusedInTime) {
  TempDir dir;
  SimulateBox(dir);
  const int listener = ::socket(AF_INET, SOCK_STREAM, 0);
  ASSERT_GE(listener, 0);
  sockaddr_in address = {};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  int display = 0;
  for (display = 70; display < 100; ++display) {  // X display N listens on port 6000 + N
    address.sin_port = htons(static_cast<std::uint16_t>(6000 + display));
    if (::bind(listener, reinterpret_cast<sockaddr*>(&address), sizeof(address)) == 0) break;
  }
  ASSERT_LT(display, 100);
  ASSERT_EQ(::listen(listener, 4), 0);  // the kernel accepts; nobody replies
  const auto start = std::chrono::steady_clock::now();
  const Outcome view = RunRoomslam("view " + (dir / "seq").string(), "DISPLAY=127.0.0.1:" + std::to_string(display));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ::close(listener);
  EXPECT_EQ(view.status, 2) << view.output;
  EXPECT_NE(view.output.find("does not answer"), std::string::npos) << view.output;
  EXPECT_LT(seconds, 60.0);
}

// Under an address-space limit the renderer's libraries crash on an allocation that fails; that
// is an out-of-memory failure, exit 1 with a message, never a signal. (Below about 400 MB the
// program's libraries cannot even be loaded: the loader or tcmalloc stops it before roomslam's code
// runs.)
TEST(OutOfMemory, DrawingAFloorPlanUnderAnAddressSpaceLimitEndsWithAMessageNotASignal) {
  TempDir dir;
  WriteText(dir / "map.json", R"({"format": "roomslam-map/1", "rooms": [], "objects": [
    {"id": 0, "class": "chair", "position": [1, 2], "room": 0, "observations": 3}]})");
  for (const int kilobytes : {480000, 540000, 620000, 4000000}) {
    SCOPED_TRACE(kilobytes);
    const Outcome plan =
        RunRoomslam("floorplan " + (dir / "map.json").string() + " -o " + (dir / "plan.png").string(),
                    "bash -c 'ulimit -v " + std::to_string(kilobytes) + "; exec \"$0\" \"$@\"'");
    EXPECT_LT(plan.status, 2) << plan.output;
    if (plan.status == 1) {
      EXPECT_NE(plan.output.find("roomslam: "), std::string::npos) << plan.output;
    }
    if (kilobytes == 4000000) {
      EXPECT_EQ(plan.status, 0) << plan.output;
    }
  }
}

}  // namespace
}  // namespace roomslam
