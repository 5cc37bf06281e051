#!/usr/bin/env bash
# Installs what is missing, builds everything and runs the whole test suite with CTest.
#   scripts/test.sh [CTEST ARGS...]             the Release build in build/
#   scripts/test.sh --sanitize [CTEST ARGS...]  clang-14 with AddressSanitizer and
#                                               UndefinedBehaviorSanitizer, in build-asan/ (no
#                                               fuzzing hooks): the whole suite, hours
#   scripts/test.sh --sanitize-unit [ARGS...]   the same sanitizers on the unit tests only (label
#                                               core), in build-sanitize/, which the fuzz targets
#                                               share, building only what they need (CI)
#   scripts/test.sh --thread [CTEST ARGS...]    ThreadSanitizer, in build-tsan/, on the tests of
#                                               the background optimiser, the frame reader's
#                                               workers and the history writer
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
mode="${1:-}"
"$root/scripts/setup.sh"

# LeakSanitizer's tracer now and then crashes while it stops a process's threads at exit
# ("Tracer caught signal 11", "LeakSanitizer has encountered a fatal error": google/sanitizers
# issue 1353): the leak check itself failed, no leak was reported. The tests that failed are
# then run once more, saying so; a test that fails for any other reason fails again there.
sanitized_ctest() {
  local dir="$1"
  shift
  ctest --test-dir "$dir" --output-on-failure "$@" && return 0
  grep -q "LeakSanitizer has encountered a fatal error" "$dir/Testing/Temporary/LastTest.log" || return 1
  echo "test.sh: LeakSanitizer's tracer crashed above (google/sanitizers issue 1353, not a leak); the failed tests once more"
  ctest --test-dir "$dir" --output-on-failure --rerun-failed "$@"
}

case "$mode" in
  --sanitize)
    shift
    # Everything the suite runs, the executable its integration tests call included.
    "$root/scripts/sanitize_build.sh" --no-fuzz all
    export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
    export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
    sanitized_ctest "$root/build-asan" --parallel "$(nproc)" "$@"
    ;;
  --sanitize-unit)
    shift
    "$root/scripts/sanitize_build.sh" core_common_test core_types_test core_io_test core_sim_test core_eval_test \
      core_frontend_test core_slam_test core_pipeline_test
    export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
    export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
    sanitized_ctest "$root/build-sanitize" --parallel "$(nproc)" -L core "$@"
    ;;
  --thread)
    shift
    "$root/scripts/sanitize_build.sh" --thread slam_accuracy_test core_pipeline_test core_io_test
    export TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 suppressions=$root/tests/sanitizers/tsan.supp"
    ctest --test-dir "$root/build-tsan" --output-on-failure --parallel "$(nproc)" -R 'SlamBackground|FrameReader|RunHistory' "$@"
    ;;
  *)
    "$root/scripts/build.sh" -DROOMSLAM_BUILD_TESTS=ON
    ctest --test-dir "$root/build" --output-on-failure --parallel "$(nproc)" "$@"
    ;;
esac
