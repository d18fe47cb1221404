#!/usr/bin/env bash
# sceam-sim make-house, run and bench as a user runs them: the files each promises, and one
# line on stderr with exit status 2 for bad input. Coarse sensors keep it to seconds.
set -euo pipefail
bin="$1"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
total=0
check() {  # name, expected status, command...
  local name=$1 want=$2
  shift 2
  total=$((total + 1))
  local status=0
  "$@" >"$tmp/out" 2>"$tmp/err" || status=$?
  if [[ $status -ne $want ]]; then
    echo "FAIL $name: exit $status, wanted $want; stderr: $(tail -c 300 "$tmp/err")"
    failures=$((failures + 1))
  elif [[ $want -eq 2 ]] && [[ $(wc -l <"$tmp/err") -ne 1 ]]; then
    echo "FAIL $name: wanted one line on stderr, got: $(cat "$tmp/err")"
    failures=$((failures + 1))
  else
    echo "ok   $name"
  fi
}
expect() {  # name, python assertion over the files in $tmp
  total=$((total + 1))
  if /usr/bin/python3 -c "import json, csv, os, sys; t = sys.argv[1]; $2" "$tmp"; then
    echo "ok   $1"
  else
    echo "FAIL $1"
    failures=$((failures + 1))
  fi
}
coarse=(--beams 180 --rate 4 --max-time 300)

check "make-house" 0 "$bin/sceam-sim" make-house --rooms 3 --seed 2 --out "$tmp/house.json"
expect "house json" '
h = json.load(open(t + "/house.json"))
assert h["outer"] and len(h["meta"]["rooms"]) == 3 and h["meta"]["seed"] == 2, h["meta"]'
check "run" 0 "$bin/sceam-sim" run --plan "$tmp/house.json" --strategy nearest_frontier --seed 4 \
  --out "$tmp/run" "${coarse[@]}"
expect "run files" '
m = json.load(open(t + "/run/metrics.json"))
assert m["strategy"] == "nearest_frontier" and m["seed"] == 4
assert 0 < m["metrics"]["area_explored"] <= 1 and m["metrics"]["rooms"] == 3
missed = m["metrics"]["rooms_missed"]
assert len(missed) == 3 - m["metrics"]["rooms_visited"], missed
assert all(len(r["bounds"]) == 4 and r["area_m2"] >= 6 for r in missed), missed
assert m["wall_clock"]["decision_total_s"] > 0 and m["truth"]["room_truth"] == "generated"
rows = list(csv.DictReader(open(t + "/run/trajectory.csv")))
assert len(rows) == m["counts"]["scans"] and "est_x" in rows[0]
assert open(t + "/run/map.pgm", "rb").read(2) == b"P5"
assert "image: map.pgm" in open(t + "/run/map.yaml").read()
header, pixels = open(t + "/run/traversable.pgm", "rb").read().split(b"\n255\n", 1)
fields = [line for line in header.split(b"\n") if not line.startswith(b"#")]
width, height = map(int, b" ".join(fields).split()[1:3])
assert len(pixels) == width * height and set(pixels) <= {0, 205, 254}, set(pixels)
lines = dict(l.split(": ", 1) for l in open(t + "/run/traversable.yaml").read().splitlines())
resolution = float(lines["resolution"])
origin = [float(v) for v in lines["origin"].strip("[]").split(",")]
assert lines["image"] == "traversable.pgm" and abs(resolution - 0.1) < 1e-9, lines
# The robot started at the most open spot: its centre may stand there.
col = int((m["start"][0] - origin[0]) // resolution)
row = height - 1 - int((m["start"][1] - origin[1]) // resolution)
assert pixels[row * width + col] == 254, pixels[row * width + col]
assert 0 in set(pixels) and 205 in set(pixels)
assert json.load(open(t + "/run/polygons.geojson"))["type"] == "MultiPolygon"'
echo '{"mapping": {"grid": {"resolution_m": 0.1}}}' >"$tmp/coarse_grid.json"
check "run with a config" 0 "$bin/sceam-sim" run --plan "$tmp/house.json" --seed 4 \
  --config "$tmp/coarse_grid.json" --out "$tmp/run_config" "${coarse[@]}"
expect "the config's grid, and metrics.json records the config" '
lines = dict(l.split(": ", 1) for l in open(t + "/run_config/map.yaml").read().splitlines())
assert abs(float(lines["resolution"]) - 0.1) < 1e-9, lines
config = json.load(open(t + "/run_config/metrics.json"))["config"]
assert config["mapping"]["grid"]["resolution_m"] == 0.1, config["mapping"]["grid"]
assert config["mapping"]["grid"]["no_return_clear_m"] == 0, config["mapping"]["grid"]
json.dump(config, open(t + "/recorded_config.json", "w"))'
# The recorded config is the whole of a run's session options: it repeats the run.
check "run again from the recorded config" 0 "$bin/sceam-sim" run --plan "$tmp/house.json" \
  --seed 4 --config "$tmp/recorded_config.json" --out "$tmp/run_recorded" "${coarse[@]}"
expect "the same run" '
first, again = (json.load(open(t + d + "/metrics.json")) for d in ["/run_config", "/run_recorded"])
for run in (first, again): run.pop("wall_clock")
assert first == again, [k for k in first if first[k] != again[k]]'
echo '{"mapping": {"grid": {"no_return_clear_m": -1}}}' >"$tmp/bad_config.json"
check "bad config" 2 "$bin/sceam-sim" bench --plans "$tmp/house.json" --runs 1 \
  --config "$tmp/bad_config.json" --out "$tmp/bench_bad"
expect "bad config named" '
err = open(t + "/err").read()
assert "config.mapping.grid.no_return_clear_m" in err, err
assert not os.path.exists(t + "/bench_bad")'
check "bench" 0 "$bin/sceam-sim" bench --plans "$tmp/house.json" --houses 1 --house-rooms 2 \
  --strategies sceam,hybrid50 --runs 2 --jobs 2 --out "$tmp/bench" "${coarse[@]}"
expect "bench files" '
md = open(t + "/bench/summary.md").read()
assert "| sceam | 4 |" in md and "| hybrid50 | 4 |" in md, md
assert len(open(t + "/bench/runs.csv").read().splitlines()) == 9
assert len(open(t + "/bench/runs.jsonl").read().splitlines()) == 8
assert "area_explored_percent" in open(t + "/bench/summary.csv").read()
by_plan = open(t + "/bench/by_plan.md").read().splitlines()
assert len(by_plan) == 4 and by_plan[0].startswith("| plan | explorable % | sceam: area %"), by_plan
assert all(row.count(" / ") == 6 for row in by_plan[2:]), by_plan'
expect "bench charts" '
from PIL import Image
for name in ["area_explored", "path_length", "sim_time", "rooms_visited"]:
    image = Image.open(t + "/bench/charts/" + name + ".png").convert("RGB")
    assert image.size == (800, 480), (name, image.size)
    assert image.getpixel((0, 0)) == (247, 248, 252), name
    assert len(set(image.getdata())) > 4, name'
check "unknown strategy" 2 "$bin/sceam-sim" run --plan "$tmp/house.json" --strategy wander
check "missing plan" 2 "$bin/sceam-sim" run --plan "$tmp/none.json"
check "start in a wall" 2 "$bin/sceam-sim" run --plan "$tmp/house.json" --start 500,1
check "bench without plans" 2 "$bin/sceam-sim" bench --runs 1
check "unwritable house" 2 "$bin/sceam-sim" make-house --out "$tmp/no/such/dir/house.json"
echo "$((total - failures)) passed, $failures failed"
[[ $failures -eq 0 ]]
