#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: install, build, and run `roomslam demo`, which
# simulates the bundled world, maps it headless and writes the pictures into roomslam-demo/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
"$root/scripts/build.sh" -DROOMSLAM_BUILD_TESTS=OFF
cd "$root"
./build/bin/roomslam demo -o roomslam-demo "$@"
