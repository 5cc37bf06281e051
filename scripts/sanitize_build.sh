#!/usr/bin/env bash
# Configures build-sanitize/ (clang-14, -DROOMSLAM_SANITIZE=address: AddressSanitizer and
# UndefinedBehaviorSanitizer, with the libFuzzer targets) or, with --thread, build-tsan/
# (ThreadSanitizer), and builds the targets named. Used by scripts/test.sh --sanitize and
# scripts/fuzz.sh.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
folder="$root/build-sanitize"
flags=(-DROOMSLAM_SANITIZE=address -DROOMSLAM_FUZZ=ON)
if [ "${1:-}" = "--thread" ]; then
  shift
  folder="$root/build-tsan"
  flags=(-DROOMSLAM_SANITIZE=thread)
fi
mkdir -p "$folder"
cmake -S "$root" -B "$folder" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang-14 \
  -DCMAKE_CXX_COMPILER=clang++-14 -DROOMSLAM_BUILD_TESTS=ON "${flags[@]}" > "$folder/configure.log" 2>&1 ||
  { cat "$folder/configure.log"; exit 1; }
cmake --build "$folder" --parallel "$(nproc)" --target "$@"
