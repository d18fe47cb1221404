#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz, clang with ASan + UBSan) into build-fuzz/ (or
# the build SCEAM_FUZZ_BUILD names, e.g. scripts/sanitize.sh's build-asan) and runs each
# for SECONDS (default 20), seeded from the kept corpus tests/fuzz/corpus/<target>/.
# New inputs go to <build>/corpus/<target>/ and findings to <build>/artifacts/;
# with --merge, the new inputs that add coverage are merged into the kept corpus.
# Usage: [SCEAM_FUZZ_BUILD=DIR] scripts/fuzz.sh [SECONDS] [--merge] [TARGET...]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=20
merge=0
targets=()
for arg in "$@"; do
  case "$arg" in
    --merge) merge=1 ;;
    [0-9]*) seconds="$arg" ;;
    *) targets+=("$arg") ;;
  esac
done
if ((${#targets[@]} == 0)); then
  targets=(fuzz_scan_json fuzz_session_config fuzz_floor_plan_json fuzz_floor_plan_multipart
           fuzz_raster_image fuzz_map_yaml fuzz_carmen_log fuzz_session_import)
fi

build="${SCEAM_FUZZ_BUILD:-build-fuzz}"
if [[ ! -f "$build/build.ninja" ]]; then
  cmake -S . -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CXX_FLAGS_RELEASE="-O1 -gline-tables-only" -DSCEAM_FUZZ=ON -DBUILD_TESTING=OFF
fi
cmake --build "$build" -j"${SCEAM_JOBS:-$(nproc)}" --target "${targets[@]}"

mkdir -p "$build/artifacts"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
failed=()
total_runs=0
for target in "${targets[@]}"; do
  work="$build/corpus/$target"
  mkdir -p "$work"
  log="$build/$target.log"
  status=0
  "$build/bin/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$build/artifacts/$target-" \
    "$work" "tests/fuzz/corpus/$target" >"$log" 2>&1 || status=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  coverage=$(grep -o 'cov: [0-9]*' "$log" | tail -1 || true)
  total_runs=$((total_runs + ${runs:-0}))
  if ((status != 0)); then
    failed+=("$target")
    echo "$target: FAILED after ${runs:-?} runs (exit $status); see $log and $build/artifacts/"
    grep -m5 -E 'ERROR|SUMMARY|uncaught|Test unit written' "$log" || true
  else
    echo "$target: ${runs:-?} runs in ${seconds} s, ${coverage:-cov: ?}"
  fi
  if ((merge)); then
    "$build/bin/$target" -merge=1 "tests/fuzz/corpus/$target" "$work" >>"$log" 2>&1
  fi
done
echo "fuzz: ${#targets[@]} targets, $total_runs runs, ${#failed[@]} failed"
((${#failed[@]} == 0))
