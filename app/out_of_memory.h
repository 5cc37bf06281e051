#pragma once

namespace roomslam::app {

// Libraries that roomslam draws and decodes with (Mesa and its LLVM, tcmalloc's own metadata) do
// not all survive an allocation that fails: under an address-space limit (ulimit -v) they crash
// with SIGSEGV or abort. A crash that comes while the address space is all but used up is such an
// out-of-memory failure: it is reported as one, with exit status 1. Any other crash keeps its
// signal (and its core dump), as a bug should. Not installed in sanitizer builds, whose own
// handlers report crashes.
void ReportCrashesOutOfMemory();

}  // namespace roomslam::app
