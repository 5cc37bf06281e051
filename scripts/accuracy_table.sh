#!/usr/bin/env bash
# Simulates each bundled world (10 Hz, default noise, seed 1) at an image size (320x240 unless
# told), runs RoomSLAM on it and prints the README's accuracy table.
# Usage: scripts/accuracy_table.sh [WIDTHxHEIGHT] [work folder]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="$root/build/bin/roomslam"
size="${1:-320x240}"
width="${size%x*}"
height="${size#*x}"
work="${2:-$(mktemp -d)}"
echo "| world | frames | path | odometry ATE | RoomSLAM ATE | rooms (true) | worst overlap | objects | median object error | duplicates |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
for world in demo l_shape ring suite t_junction hall small_rooms; do
  sim=$("$bin" simulate "$root/assets/worlds/$world.json" -o "$work/$world" --width "$width" --height "$height" --rate 10)
  out=$("$bin" run "$work/$world" -o "$work/$world-out")
  frames=$(sed -E 's/simulated ([0-9]+) frames \(([0-9.]+) m.*/\1/' <<<"$sim")
  length=$(sed -E 's/simulated ([0-9]+) frames \(([0-9.]+) m.*/\2/' <<<"$sim")
  ate=$(grep -oE 'ate_rmse_m=[0-9.]+' <<<"$out" | cut -d= -f2)
  odo=$(grep -oE 'odometry alone: [0-9.]+' <<<"$out" | cut -d' ' -f3)
  map=$(grep 'map vs world' <<<"$out")
  rooms=$(sed -E 's/.*: ([0-9]+) rooms mapped for ([0-9]+) true.*/\1 (\2)/' <<<"$map")
  overlap=$(sed -E 's/.*worst room overlap ([0-9.]+ %).*/\1/' <<<"$map")
  objects=$(sed -E 's/.*; ([0-9]+) objects, median error ([0-9.]+ m), ([0-9]+) duplicates/\1/' <<<"$map")
  median=$(sed -E 's/.*; ([0-9]+) objects, median error ([0-9.]+ m), ([0-9]+) duplicates/\2/' <<<"$map")
  dups=$(sed -E 's/.*; ([0-9]+) objects, median error ([0-9.]+ m), ([0-9]+) duplicates/\3/' <<<"$map")
  echo "| $world | $frames | $length m | $odo m | $ate m | $rooms | $overlap | $objects | $median | $dups |"
done
