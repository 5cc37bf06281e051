#pragma once

namespace roomslam {

// Checks that the X display the viewer is to open answers: DISPLAY is set and names a display
// that accepts a connection within a few seconds (a stale SSH forwarding, or a display that no
// server serves, would otherwise hang or crash inside VTK's window code). Throws InputError
// naming DISPLAY otherwise.
void CheckXDisplay();

}  // namespace roomslam
