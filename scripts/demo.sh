#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine and runs the main job: builds sceam, starts sceamd
# with its embedded defaults (127.0.0.1:8080, ./data), lets the simulated robot explore
# the bundled nine-room house through it over REST (scans, plans, goal results, until
# done), then leaves the daemon running for the browser.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)" --target sceamd sceam-sim

url=http://127.0.0.1:8080
build/bin/sceamd &
daemon=$!
trap 'kill $daemon 2>/dev/null' EXIT
for _ in $(seq 1 50); do
  curl -fsS "$url/healthz" >/dev/null 2>&1 && break
  sleep 0.2
done

echo "The simulated robot explores examples/plans/house_nine_rooms.json through sceamd..."
build/bin/sceam-sim run --server "$url" --plan examples/plans/house_nine_rooms.json --seed 1 --out demo-run
session=$(curl -fsS "$url/v1/sessions" | /usr/bin/python3 -c '
import json, sys
sessions = json.load(sys.stdin)["sessions"]
print(max(sessions, key=lambda s: s["created_at"])["id"])')
cat <<MESSAGE

sceamd is running at $url/ (Ctrl-C stops it); the run's files are in demo-run/.
Open http://127.0.0.1:8080/ in a browser, or try:
  curl $url/v1/sessions
  curl $url/v1/sessions/$session/trajectory
  curl "$url/v1/sessions/$session/occupancy?format=png" -o house.png
  curl "$url/v1/sessions/$session/mesh?format=ply" -o mesh.ply
  curl -N $url/v1/sessions/$session/events          # live events of the next run's plans
  curl $url/v1/sessions/$session/export -o run.jsonl # attach to a bug report
MESSAGE
wait $daemon
