#!/usr/bin/env bash
# Configures a sanitizer build with clang-14 and builds the targets named:
#   sanitize_build.sh TARGETS...            build-sanitize/: AddressSanitizer and
#                                           UndefinedBehaviorSanitizer, with the libFuzzer targets
#                                           (every object carries libFuzzer's coverage hooks);
#                                           scripts/fuzz.sh and CI's unit tests share it
#   sanitize_build.sh --no-fuzz TARGETS...  build-asan/: the same sanitizers without the coverage
#                                           hooks, about twice as fast to run (the whole
#                                           suite, scripts/test.sh --sanitize)
#   sanitize_build.sh --thread TARGETS...   build-tsan/: ThreadSanitizer
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
folder="$root/build-sanitize"
flags=(-DROOMSLAM_SANITIZE=address -DROOMSLAM_FUZZ=ON)
if [ "${1:-}" = "--thread" ]; then
  shift
  folder="$root/build-tsan"
  flags=(-DROOMSLAM_SANITIZE=thread)
elif [ "${1:-}" = "--no-fuzz" ]; then
  shift
  folder="$root/build-asan"
  flags=(-DROOMSLAM_SANITIZE=address)
fi
mkdir -p "$folder"
cmake -S "$root" -B "$folder" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang-14 \
  -DCMAKE_CXX_COMPILER=clang++-14 -DROOMSLAM_BUILD_TESTS=ON "${flags[@]}" > "$folder/configure.log" 2>&1 ||
  { cat "$folder/configure.log"; exit 1; }
cmake --build "$folder" --parallel "$(nproc)" --target "$@"
