#!/usr/bin/env bash
# Simulates each bundled world (10 Hz, seed 1) at an image size (320x240 unless told) and a
# simulator profile (default unless told), runs RoomSLAM on it and prints the README's accuracy
# table.
# Usage: scripts/accuracy_table.sh [WIDTHxHEIGHT] [work folder] [default|realistic]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="$root/build/bin/roomslam"
size="${1:-320x240}"
width="${size%x*}"
height="${size#*x}"
work="${2:-$(mktemp -d)}"
profile="${3:-default}"
echo "| world | frames | path | odometry ATE | RoomSLAM ATE | rooms (true) | worst overlap | objects | median object error | duplicates | no true object within 0.6 m |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
for world in demo l_shape ring suite t_junction hall small_rooms; do
  sim=$("$bin" simulate "$root/assets/worlds/$world.json" -o "$work/$world" --width "$width" --height "$height" --rate 10 \
        --profile "$profile")
  out=$("$bin" run "$work/$world" -o "$work/$world-out")
  frames=$(sed -E 's/simulated ([0-9]+) frames \(([0-9.]+) m.*/\1/' <<<"$sim")
  length=$(sed -E 's/simulated ([0-9]+) frames \(([0-9.]+) m.*/\2/' <<<"$sim")
  ate=$(grep -oE 'ate_rmse_m=[0-9.]+' <<<"$out" | cut -d= -f2)
  odo=$(grep -oE 'odometry alone: [0-9.]+' <<<"$out" | cut -d' ' -f3)
  map=$(grep 'map vs world' <<<"$out")
  rooms=$(sed -E 's/.*: ([0-9]+) rooms mapped for ([0-9]+) true.*/\1 (\2)/' <<<"$map")
  overlap=$(sed -E 's/.*worst room overlap ([0-9.]+ %).*/\1/' <<<"$map")
  pattern='.*; ([0-9]+) objects of the world.s classes, median error ([0-9.]+ m), ([0-9]+) duplicates; ([0-9]+) of all ([0-9]+) objects.*'
  objects=$(sed -E "s/$pattern/\1/" <<<"$map")
  median=$(sed -E "s/$pattern/\2/" <<<"$map")
  dups=$(sed -E "s/$pattern/\3/" <<<"$map")
  unmatched=$(sed -E "s/$pattern/\4 of \5/" <<<"$map")
  echo "| $world | $frames | $length m | $odo m | $ate m | $rooms | $overlap | $objects | $median | $dups | $unmatched |"
done
