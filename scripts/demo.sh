#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine and runs the main job: builds sceam, then finds the
# viewpoints of a bundled nine-room house with the default pipeline.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)" --target sceam-sim
build/bin/sceam-sim viewpoints --plan examples/plans/house_nine_rooms.json
