#!/usr/bin/env bash
# Installs what is needed, builds everything and runs every test through ctest.
# Usage: deploy/test.sh [--sanitize] [ctest options, e.g. -L unit]
#   --sanitize  build the unit tests in build-asan with AddressSanitizer + UndefinedBehaviorSanitizer and run
#               them, but for those labelled slow
set -euo pipefail
top="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$top/deploy/install-deps.sh"

if [[ "${1:-}" == "--sanitize" ]]; then
  shift
  build="$top/build-asan"
  # Only the unit tests are built and run, and those labelled "slow" are left out. -O1 (asserts still on)
  # runs the Eigen-heavy tests 10x faster than -O0 for the same compile time, and line tables (-g1) are all
  # the sanitizers' reports need (two calibration test programs built cold: 685 CPU-s against 714 at -O0 -g;
  # ExtrinsicSolver.TwentyNoisyStartsMeetTheTarget 6.5 s against 67). Clang (the sanitizers' home, and the
  # fuzzers' compiler) builds them: under the sanitizers it compiles our heaviest files 30-38 % faster than
  # GCC (calib/extrinsic's unity file 41 s against 60), and it checks the code with a second compiler's warnings.
  THERMOLIO_TARGETS=unit-tests "$top/deploy/build.sh" "$build" -DCMAKE_BUILD_TYPE=Debug \
    -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    "-DCMAKE_CXX_FLAGS_DEBUG=-O1 -g1" "-DCMAKE_C_FLAGS_DEBUG=-O1 -g1" -DTHERMOLIO_SANITIZE=address,undefined \
    -DTHERMOLIO_BUILD_BENCH=OFF
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
  set -- -L unit -LE slow "$@"
else
  build="$top/build"
  "$top/deploy/build.sh" "$build"
fi
cd "$build"
ctest --output-on-failure -j "${THERMOLIO_TEST_JOBS:-2}" "$@"
