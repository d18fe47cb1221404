#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine and runs every test: installs the packages, builds
# Release into build/, then runs ctest (unit, API and end-to-end tests, the format check
# and the room-hit score against ../shared).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=ON
cmake --build build -j"$(nproc)"
ctest --test-dir build --output-on-failure -j"$(nproc)" "$@"
