#!/usr/bin/env bash
# Fault and load trials against a real sceamd (not in CI: they take minutes and measure
# the wall clock). Builds sceamd into build/ unless SCEAMD names a binary, then runs
# scripts/faults.py: kill -9 trials (every acknowledged scan survives, the database passes
# SQLite's integrity check) and the load trial (16 streaming sessions, idle keep-alive,
# slowloris and event-stream clients; /healthz within 100 ms; p99 latency; memory).
# Usage: scripts/faults.sh [--trials N] [--seconds S] [--only kill|load] [--seed N]
set -euo pipefail
cd "$(dirname "$0")/.."
if [[ -z "${SCEAMD:-}" ]]; then
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build build -j"$(nproc)" --target sceamd
  SCEAMD=build/bin/sceamd
fi
exec /usr/bin/python3 -B scripts/faults.py --sceamd "$SCEAMD" "$@"
