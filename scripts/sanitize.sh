#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer: configures
# build-asan/ with clang (-O1 -g0: a CGAL file takes about 90 s under the sanitizers even
# so), builds everything and runs ctest. The same build holds the libFuzzer targets
# (SCEAM_FUZZ), so that CI compiles the libraries under the sanitizers once:
# `SCEAM_FUZZ_BUILD=build-asan scripts/fuzz.sh` runs them. Sanitizer reports of every
# process, sceamd started by the API tests included, go to build-asan/sanitizer-logs/; any
# report fails the run, since a daemon's report at exit would not change a test's outcome.
# Usage: scripts/sanitize.sh [ctest arguments...]
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
cmake -S . -B build-asan -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_FLAGS_RELEASE="-O1 -g0" -DSCEAM_SANITIZE=ON -DSCEAM_FUZZ=ON -DBUILD_TESTING=ON \
  -DSCEAM_BENCHMARKS=OFF
cmake --build build-asan -j"${SCEAM_JOBS:-$(nproc)}"
logs="$root/build-asan/sanitizer-logs"
rm -rf "$logs"
mkdir -p "$logs"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:log_path=$logs/asan:strict_string_checks=1:detect_stack_use_after_return=1"
export LSAN_OPTIONS="suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:log_path=$logs/ubsan"
status=0
ctest --test-dir build-asan --output-on-failure -j"${SCEAM_JOBS:-$(nproc)}" "$@" || status=$?
reports=("$logs"/*)
if [[ -e "${reports[0]}" ]]; then
  echo "sanitize: ${#reports[@]} sanitizer report(s):"
  for report in "${reports[@]}"; do
    echo "== $report"
    head -40 "$report"
  done
  status=1
fi
exit "$status"
