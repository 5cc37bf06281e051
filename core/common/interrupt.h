#pragma once

namespace roomslam {

// A request to stop, made by a signal handler and read by the loops that can stop early (the
// run over a sequence, the simulator, the viewer). The handler side is async-signal-safe.

// The signal that asked to stop (SIGINT, SIGTERM), or 0.
int InterruptSignal();
inline bool InterruptRequested() { return InterruptSignal() != 0; }
// Records `signal`; returns how many requests there have been, this one included.
int RequestInterrupt(int signal);

// Thrown by a loop that stops on a request without a result to keep (the simulator): main()
// exits with 128 + signal after the destructors have removed what was half-written.
struct Interrupted {
  int signal = 0;
};

}  // namespace roomslam
