#!/usr/bin/env bash
# Builds the libFuzzer targets (clang-14, AddressSanitizer and UndefinedBehaviorSanitizer) in
# build-sanitize/ and runs each for SECONDS (default 60) on its seed corpus in
# tests/fuzz/corpus/, in parallel on every core. New inputs go to build-sanitize/fuzz/corpus/;
# a crash leaves its input in build-sanitize/fuzz/ and fails the script.
# Usage: scripts/fuzz.sh [SECONDS] [TARGET...]   (TARGET: frame_list trajectory ... bag_messages)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-60}"
shift || true
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(frame_list trajectory detections sequence_json world config map_json map_outputs image bag bag_messages)
fi
"$root/scripts/setup.sh"
"$root/scripts/sanitize_build.sh" "${targets[@]/#/fuzz_}"

work="$root/build-sanitize/fuzz"
mkdir -p "$work"
export ASAN_OPTIONS="detect_leaks=1:allocator_may_return_null=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
status=0
pids=()
for target in "${targets[@]}"; do
  mkdir -p "$work/corpus/$target"
  (
    cd "$work"
    # -rss_limit_mb: a parser that allocates without bound fails; -max_len covers the seeds.
    "$root/build-sanitize/bin/fuzz_$target" "$work/corpus/$target" "$root/tests/fuzz/corpus/$target" \
      -max_total_time="$seconds" -rss_limit_mb=2048 -max_len=65536 -timeout=10 \
      -artifact_prefix="$work/$target-" -print_final_stats=1 > "$work/$target.log" 2>&1
  ) &
  pids+=($!)
  # At most one fuzzer per core.
  while [ "$(jobs -rp | wc -l)" -ge "$(nproc)" ]; do sleep 1; done
done
for i in "${!pids[@]}"; do
  if ! wait "${pids[$i]}"; then
    echo "fuzz: ${targets[$i]} FAILED, see $work/${targets[$i]}.log"
    tail -n 30 "$work/${targets[$i]}.log"
    status=1
  fi
done
for target in "${targets[@]}"; do
  runs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$work/$target.log" | grep -o '[0-9]*$' || echo "?")
  echo "fuzz: $target: $runs executions in ${seconds} s"
done
exit $status
