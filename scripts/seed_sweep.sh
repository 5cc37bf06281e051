#!/usr/bin/env bash
# Simulates every bundled world at a simulator profile for several seeds (320x240, 10 Hz), runs
# RoomSLAM on each and prints one table row per run, with the realism issue's bounds checked:
# ATE at most 0.10 m and 25 % of the odometry's (default profile) or 0.25 m and 50 % (realistic),
# worst room overlap at most 10 %, every true room the path enters at least 80 % inside mapped
# rooms, median object error under 0.25 m, no duplicates, at most 10 %
# of the mapped objects with no true object of their class within 0.6 m.
# Usage: scripts/seed_sweep.sh [default|realistic] [seeds, e.g. "1 2 3"] [work folder]
# WORLDS="home open_plan" picks bundled worlds (all of them by default).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="$root/build/bin/roomslam"
profile="${1:-default}"
seeds="${2:-1 2 3}"
work="${3:-$(mktemp -d)}"
if [[ "$profile" == realistic ]]; then max_ate=0.25; max_ratio=0.50; else max_ate=0.10; max_ratio=0.25; fi
echo "| world | seed | odometry ATE | RoomSLAM ATE | ratio | rooms (true) | worst overlap | least covered | median object error | duplicates | no true object within 0.6 m | bounds |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
for world in ${WORLDS:-demo l_shape ring suite t_junction hall small_rooms home open_plan corridor40 studio}; do
  for seed in $seeds; do
    sequence="$work/$world-$profile-$seed"
    "$bin" simulate "$root/assets/worlds/$world.json" -o "$sequence" --width 320 --height 240 --rate 10 \
        --seed "$seed" --profile "$profile" > /dev/null
    out=$("$bin" run "$sequence" -o "$sequence-out")
    ate=$(grep -oE 'ate_rmse_m=[0-9.]+' <<<"$out" | cut -d= -f2)
    odo=$(grep -oE 'odometry alone: [0-9.]+' <<<"$out" | cut -d' ' -f3)
    map=$(grep 'map vs world' <<<"$out")
    pattern='.*: ([0-9]+) rooms mapped for ([0-9]+) true; worst room overlap ([0-9.]+) %; ([0-9]+) objects of the world.s classes, median error ([0-9.]+) m, ([0-9]+) duplicates; ([0-9]+) of all ([0-9]+) objects.* the least covered ([0-9.]+) %.*'
    read -r mapped true_rooms overlap median dups unmatched all covered <<<"$(sed -E "s/$pattern/\1 \2 \3 \5 \6 \7 \8 \9/" <<<"$map")"
    verdict=$(awk -v a="$ate" -v o="$odo" -v ov="$overlap" -v med="$median" -v d="$dups" -v u="$unmatched" \
        -v n="$all" -v c="$covered" -v ma="$max_ate" -v mr="$max_ratio" 'BEGIN {
          f = "";
          if (a > ma) f = f " ATE"; if (a > mr * o) f = f " ratio"; if (ov > 10) f = f " overlap"; if (c < 80) f = f " coverage";
          if (med >= 0.25) f = f " objects"; if (d > 0) f = f " duplicates"; if (n > 0 && u > 0.1 * n) f = f " unmatched";
          print (f == "" ? "met" : "missed:" f) }')
    ratio=$(awk -v a="$ate" -v o="$odo" 'BEGIN { printf "%.0f %%", 100 * a / o }')
    echo "| $world | $seed | $odo m | $ate m | $ratio | $mapped ($true_rooms) | $overlap % | $covered % | $median m | $dups | $unmatched of $all | $verdict |"
  done
done
