#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine and runs the main job: builds sceam, starts sceamd
# with its embedded defaults (127.0.0.1:8080, ./data), gives one session a bundled
# floor plan (viewpoints and mesh at once) and replays a bundled laser log into another
# over REST, then leaves the daemon running for the browser.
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

plan_session=$(curl -fsS -X POST "$url/v1/sessions" -H 'Content-Type: application/json' -d '{}' |
  /usr/bin/python3 -c 'import json, sys; print(json.load(sys.stdin)["id"])')
curl -fsS -X PUT "$url/v1/sessions/$plan_session/floorplan" -H 'Content-Type: application/json' \
  --data-binary @examples/plans/house_nine_rooms.json >/dev/null
echo "floor plan session $plan_session: viewpoints"
curl -fsS "$url/v1/sessions/$plan_session/viewpoints"
echo
log_session=$(/usr/bin/python3 scripts/replay_carmen.py "$url" examples/aces-corrected.log)
echo "laser log session $log_session:"
curl -fsS "$url/v1/sessions/$log_session"
echo
cat <<MESSAGE

sceamd is running at $url/ (Ctrl-C stops it). Try:
  curl $url/v1/sessions
  curl $url/v1/sessions/$plan_session/mesh?format=ply -o mesh.ply
  curl "$url/v1/sessions/$log_session/occupancy?format=png" -o aces.png
  curl $url/v1/sessions/$log_session/polygon
MESSAGE
wait $daemon
