#!/usr/bin/python3
"""Streams a CARMEN log's FLASER scans into a sceamd session over REST, 50 per request.

    scripts/replay_carmen.py URL LOG [--session NAME] [--every N]

Beam i of an N-beam FLASER fans from -90 degrees (CARMEN's convention); readings at the
sensor maximum (81.91, 50) are no-returns (null).
"""
import argparse, json, math, sys, urllib.request

NO_RETURN = (81.91, 81.83, 50.0)


def request(method, url, body=None):
    data = None if body is None else json.dumps(body).encode()
    req = urllib.request.Request(url, data=data, method=method,
                                 headers={"Content-Type": "application/json"})
    with urllib.request.urlopen(req, timeout=60) as response:
        return json.loads(response.read() or b"null")


def flaser_scans(path, every):
    seq = 0
    with open(path) as log:
        for number, line in enumerate(log, 1):
            fields = line.split()
            if not fields or fields[0] != "FLASER":
                continue
            n = int(fields[1])
            ranges = [float(v) for v in fields[2:2 + n]]
            x, y, theta = (float(v) for v in fields[2 + n:5 + n])
            stamp = float(fields[-1])
            seq += 1
            if seq % every:
                continue
            resolution = math.pi / (n if n in (180, 360) else n - 1)
            yield {"seq": seq, "stamp": stamp, "angle_min": -math.pi / 2,
                   "angle_increment": resolution, "range_min": 0.0, "range_max": 50.0,
                   "ranges": [None if r in NO_RETURN or r >= 50.0 else r for r in ranges],
                   "pose": {"x": x, "y": y, "theta": theta}}


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("url")
    parser.add_argument("log")
    parser.add_argument("--every", type=int, default=1, help="send every Nth scan")
    args = parser.parse_args()
    session = request("POST", f"{args.url}/v1/sessions", {})
    sid = session["id"]
    batch, sent = [], 0
    for scan in flaser_scans(args.log, args.every):
        batch.append(scan)
        if len(batch) == 50:
            request("POST", f"{args.url}/v1/sessions/{sid}/scans", {"scans": batch})
            sent += len(batch)
            batch = []
            print(f"\rreplayed {sent} scans", end="", file=sys.stderr)
    if batch:
        request("POST", f"{args.url}/v1/sessions/{sid}/scans", {"scans": batch})
        sent += len(batch)
    print(f"\rreplayed {sent} scans into session {sid}", file=sys.stderr)
    print(sid)


if __name__ == "__main__":
    main()
