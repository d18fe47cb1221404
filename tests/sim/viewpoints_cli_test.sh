#!/usr/bin/env bash
# sceam-sim viewpoints as a user runs it: JSON on stdout for every plan format, and one
# line on stderr with exit status 2 for a bad file.
set -euo pipefail
bin="$1"
shared="$2"
examples="$3"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
check() {  # name, expected status, command...
  local name=$1 want=$2
  shift 2
  local status=0
  "$@" >"$tmp/out" 2>"$tmp/err" || status=$?
  if [[ $status -ne $want ]]; then
    echo "FAIL $name: exit $status, wanted $want; stderr: $(cat "$tmp/err")"
    failures=$((failures + 1))
  elif [[ $want -eq 0 ]] && ! /usr/bin/python3 -c '
import json, sys
out = json.load(open(sys.argv[1]))
assert out["viewpoints"] and all(len(v) == 2 for v in out["viewpoints"]), out
assert out["mesh"]["width"] > 1 and out["mesh"]["height"] > 1
assert out["timings_ms"]["total"] > 0 and "gp_predict" in out["timings_ms"]' "$tmp/out"; then
    echo "FAIL $name: bad JSON output: $(head -c 300 "$tmp/out")"
    failures=$((failures + 1))
  elif [[ $want -eq 2 ]] && [[ $(wc -l <"$tmp/err") -ne 1 ]]; then
    echo "FAIL $name: wanted one line on stderr, got: $(cat "$tmp/err")"
    failures=$((failures + 1))
  else
    echo "ok   $name"
  fi
}
check "json plan" 0 "$bin/sceam-sim" viewpoints --plan "$examples/two_rooms.json"
check "method preset with the reference's samples" 0 "$bin/sceam-sim" viewpoints \
  --plan "$shared/anchors/plans/lshape.json" --preset method \
  --samples-file "$shared/anchors/python_ref/expected/lshape.samples.json"
check "houseexpo" 0 "$bin/sceam-sim" viewpoints --plan "$shared/data/houseexpo/0004d52d1aeeb8ae6de39d6bd993e992.json"
check "map yaml" 0 "$bin/sceam-sim" viewpoints --plan "$shared/data/maps/turtlebot3_world/map.yaml"
check "bare png with resolution" 0 "$bin/sceam-sim" viewpoints \
  --plan "$shared/data/room_segmentation/ipa_room_segmentation/office_d/office_d.png" --resolution 0.05
echo '{"outer": [[0,0],[2,2],[2,0],[0,2]]}' >"$tmp/bowtie.json"
check "self-intersecting plan" 2 "$bin/sceam-sim" viewpoints --plan "$tmp/bowtie.json"
echo '{"outer": [[0,0],' >"$tmp/broken.json"
check "broken json" 2 "$bin/sceam-sim" viewpoints --plan "$tmp/broken.json"
check "missing file" 2 "$bin/sceam-sim" viewpoints --plan "$tmp/none.json"
check "bare png without resolution" 2 "$bin/sceam-sim" viewpoints \
  --plan "$shared/data/room_segmentation/ipa_room_segmentation/office_d/office_d.png"
printf 'P5\n10 10\n255\nshort' >"$tmp/truncated.pgm"
check "truncated pgm" 2 "$bin/sceam-sim" viewpoints --plan "$tmp/truncated.pgm" --resolution 0.05
echo '{"X": [[1, 2]], "y": []}' >"$tmp/samples.json"
check "mismatched samples file" 2 "$bin/sceam-sim" viewpoints --plan "$examples/two_rooms.json" \
  --samples-file "$tmp/samples.json"
passed=$(( 11 - failures ))
echo "$passed passed, $failures failed"
[[ $failures -eq 0 ]]
