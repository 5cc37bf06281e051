#!/usr/bin/env bash
# The soak run: a long generated sequence (100,000 frames at 160x120 through about 200 rooms by
# default) mapped while its resident memory is sampled; see scripts/soak.py. Takes about an hour
# on a 2-core machine and a few GB of disk in build/soak/ while it runs.
# Usage: scripts/soak.sh [--frames N]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
[ -x "$root/build/bin/roomslam" ] || "$root/scripts/build.sh"
cd "$root"
python3 scripts/soak.py --work build/soak --binary build/bin/roomslam "$@"
