#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (build-fuzz/) and runs each for a bounded time on a copy of its
# seed corpus, as many at once as there are cores. A crash leaves the input in build-fuzz/crashes/ and fails
# the script.
# Usage: deploy/fuzz.sh [--seconds N]   (per target; default 60)
set -euo pipefail
top="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds=60
[[ "${1:-}" == "--seconds" ]] && seconds="$2"
build="$top/build-fuzz"
"$top/deploy/install-deps.sh" >/dev/null
options=(-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DTHERMOLIO_BUILD_FUZZ=ON -DTHERMOLIO_BUILD_TESTS=OFF
         -DTHERMOLIO_BUILD_BENCH=OFF)
cmake -S "$top" -B "$build" -G Ninja "${options[@]}" >/dev/null
# Only the fuzz targets (and what they link), not the programs.
THERMOLIO_TARGETS="$(cut -d' ' -f1 "$build/fuzz-targets.txt" | tr '\n' ' ')" "$top/deploy/build.sh" "$build" "${options[@]}"
mkdir -p "$build/crashes"
# One fuzzer a core at a time (THERMOLIO_FUZZ_JOBS, default nproc): each runs its full time on one core,
# so running them side by side shortens the phase without shortening any fuzzer's run.
jobs="${THERMOLIO_FUZZ_JOBS:-$(nproc)}"
run_one() {  # NAME CORPUS: exit status 0 when the fuzzer found nothing
  local name="$1" corpus="$2" work="$build/corpus/$1"
  mkdir -p "$work"
  [[ -d "$corpus" ]] && cp -n "$corpus"/* "$work"/ 2>/dev/null || true
  echo "fuzz: $name for ${seconds} s (seeds: $(ls "$work" | wc -l))"
  if ! "$build/bin/$name" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
       -artifact_prefix="$build/crashes/$name-" "$work" >"$build/$name.log" 2>&1; then
    echo "fuzz: $name FAILED; log: $build/$name.log"; tail -40 "$build/$name.log"; return 1
  fi
  grep -E "stat::number_of_executed_units|Done [0-9]+ runs" "$build/$name.log" | tail -2 | sed "s/^/fuzz: $name: /"
}
status=0
running=0
while read -r name corpus; do
  [[ -n "$name" ]] || continue
  if (( running >= jobs )); then
    wait -n || status=1
    running=$((running - 1))
  fi
  run_one "$name" "$corpus" &
  running=$((running + 1))
done < "$build/fuzz-targets.txt"
while (( running > 0 )); do
  wait -n || status=1
  running=$((running - 1))
done
exit $status
