// roomslam: a thin main. It parses the command line, runs the chosen subcommand and maps errors
// to exit codes: 0 success, 2 bad usage or bad input, 1 any other failure, 128 + the signal when
// SIGINT (130) or SIGTERM (143) stopped it.

#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <new>
#include <vector>
#include <string>

#include "app/commands.h"
#include "app/out_of_memory.h"
#include "core/common/error.h"
#include "core/common/interrupt.h"
#include "core/common/text.h"

namespace {

// The first signal asks the running action to stop; the second ends the process at once
// (async-signal-safe: an atomic store and _exit).
void OnInterrupt(int signal) {
  if (roomslam::RequestInterrupt(signal) >= 2) ::_exit(128 + signal);
}

// A signal the process was started with ignored (SIGINT of a background job, nohup) stays
// ignored, as shells expect.
void HandleInterrupts() {
  struct sigaction action = {};
  action.sa_handler = OnInterrupt;
  sigemptyset(&action.sa_mask);
  for (const int signal : {SIGINT, SIGTERM}) {
    struct sigaction previous = {};
    ::sigaction(signal, nullptr, &previous);
    if (previous.sa_handler != SIG_IGN) ::sigaction(signal, &action, nullptr);
  }
}

}  // namespace

int main(int argc, char** argv) {
  // Past a file size limit (ulimit -f) a write then fails with EFBIG, reported as any write error,
  // instead of the signal ending the process.
  ::signal(SIGXFSZ, SIG_IGN);
  roomslam::app::ReportCrashesOutOfMemory();
  CLI::App app{"roomslam: RoomSLAM mapping of objects, walls and rooms from RGB-D and odometry"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "roomslam 0.1.0");
  using namespace roomslam::app;
  const std::vector<Command> commands = {AddDemoCommand(app), AddSimulateCommand(app),
                                         AddRunCommand(app), AddViewCommand(app),
                                         AddEvalCommand(app), AddConfigCommand(app),
                                         AddFloorPlanCommand(app), AddPlotStatsCommand(app),
                                         AddBenchCommand(app), AddInfoCommand(app),
                                         AddImportCommand(app), AddCalibrateCommand(app),
                                         AddExportCommand(app)};

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& help) {
    return app.exit(help);
  } catch (const CLI::CallForAllHelp& help) {
    return app.exit(help);
  } catch (const CLI::CallForVersion& version) {
    return app.exit(version);
  } catch (const CLI::ParseError& error) {
    // A first word that is no command, rather than CLI11's "A subcommand is required".
    bool known = false;
    std::string names;
    for (const Command& command : commands) {
      known = known || (argc > 1 && command.app->get_name() == argv[1]);
      names += (names.empty() ? "" : ", ") + command.app->get_name();
    }
    if (argc > 1 && argv[1][0] != '-' && !known) {
      std::fprintf(stderr, "roomslam: unknown command '%s' (commands: %s; see --help)\n", argv[1], names.c_str());
      return 2;
    }
    app.exit(error);
    return 2;
  }

  try {
    for (const Command& command : commands) {
      if (!command.app->parsed()) continue;
      if (command.interruptible) HandleInterrupts();
      command.action();
    }
  } catch (const roomslam::Interrupted& interrupted) {
    std::fprintf(stderr, "roomslam: interrupted by %s\n", interrupted.signal == SIGINT ? "SIGINT" : "SIGTERM");
    return 128 + interrupted.signal;
  } catch (const roomslam::InputError& error) {
    std::fprintf(stderr, "roomslam: %s\n", error.what());
    return 2;
  } catch (const std::filesystem::filesystem_error& error) {
    // A path the file system would not take (a name too long for it, say) is the user's; any other
    // failure of the file system is not.
    const bool bad_path = error.code() == std::errc::filename_too_long || error.code() == std::errc::invalid_argument;
    std::fprintf(stderr, "roomslam: %s: %s\n", roomslam::ShortPath(error.path1().string()).c_str(),
                 error.code().message().c_str());
    return bad_path ? 2 : 1;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "roomslam: out of memory\n");
    return 1;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "roomslam: error: %s\n", error.what());
    return 1;
  }
  return 0;
}
