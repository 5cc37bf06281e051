#!/usr/bin/env bash
# Configures and builds roomslam in build/ (Release). Usage: scripts/build.sh [extra cmake args]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
mkdir -p "$root/build"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release "$@" > "$root/build/configure.log" 2>&1 ||
  { cat "$root/build/configure.log"; exit 1; }
cmake --build "$root/build" --parallel "$(nproc)"
