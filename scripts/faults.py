"""Fault and load trials against a real sceamd (not part of CI; scripts/faults.sh runs it).

kill:  TRIALS times, two clients stream scans into two sessions while sceamd is killed
       with SIGKILL at a random moment; after each kill the database must pass SQLite's
       integrity check, and after the restart every acknowledged scan must be there.
load:  16 sessions stream scans as fast as they are answered for SECONDS, beside idle
       keep-alive connections, slowloris clients and event streams up to the cap, while
       /healthz is probed every 50 ms: scan errors, latency percentiles, health latency
       and the daemon's resident memory are reported.

Prints one JSON document of figures; exits 1 if a requirement failed.
Usage: faults.py --sceamd BIN [--trials N] [--seconds S] [--only kill|load] [--seed N]
"""

import argparse
import http.client
import json
import math
import os
import random
import shutil
import socket
import sqlite3
import sys
import tempfile
import threading
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "api"))
import sceamd_harness  # noqa: E402
from sceamd_harness import Daemon, Room, loop_path  # noqa: E402


def stream_of(count, beams, seed):
    """Synthetic scans along a loop of the harness's room (cast once, reused)."""
    room = Room(10.0, 6.0, boxes=[(4.5, 2.5, 5.5, 3.5)])
    path = loop_path(room, 60)
    base = []
    for x, y, theta in path:
        scan = room.cast(x, y, theta, beams=beams)
        scan["pose"] = {"x": round(x, 6), "y": round(y, 6), "theta": round(theta, 6)}
        base.append(scan)
    rng = random.Random(seed)
    offset = rng.randrange(len(base))
    return [dict(base[(offset + k) % len(base)], seq=k, stamp=0.1 * k) for k in range(count)]


def percentile(values, p):
    if not values:
        return None
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(math.ceil(p / 100.0 * len(ordered))) - 1)]


def trend_per_minute(samples):
    """The least-squares slope of (seconds, value) samples, per minute: flat is about 0."""
    if len(samples) < 2:
        return None
    mean_t = sum(t for t, _ in samples) / len(samples)
    mean_v = sum(v for _, v in samples) / len(samples)
    spread = sum((t - mean_t) ** 2 for t, _ in samples)
    if spread == 0:
        return None
    slope = sum((t - mean_t) * (v - mean_v) for t, v in samples) / spread
    return round(slope * 60.0, 2)


def rss_mb(pid):
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1]) / 1024.0
    except OSError:
        return None
    return None


class Connection:
    """A keep-alive HTTP connection that reconnects when the daemon closes it."""

    def __init__(self, port, timeout=30):
        self.port = port
        self.timeout = timeout
        self.connection = None

    def request(self, method, path, body=None):
        for attempt in range(2):
            if self.connection is None:
                self.connection = http.client.HTTPConnection("127.0.0.1", self.port, timeout=self.timeout)
            try:
                headers = {"Content-Type": "application/json"} if body is not None else {}
                self.connection.request(method, path, body=body, headers=headers)
                response = self.connection.getresponse()
                data = response.read()
                if response.getheader("Connection", "").lower() == "close":
                    self.close()
                return response.status, data
            except (http.client.RemoteDisconnected, ConnectionResetError, BrokenPipeError,
                    http.client.CannotSendRequest):
                # An idle keep-alive connection the daemon timed out: retry once on a new one.
                self.close()
                if attempt == 1:
                    raise
        raise AssertionError("unreachable")

    def close(self):
        if self.connection is not None:
            self.connection.close()
            self.connection = None


# ------------------------------------------------------------------------------------
# kill -9


def integrity_check(db_path):
    connection = sqlite3.connect(db_path)
    try:
        return connection.execute("PRAGMA integrity_check").fetchone()[0]
    finally:
        connection.close()


def kill_trials(sceamd, trials, rng, workdir):
    data_dir = os.path.join(workdir, "kill-data")
    daemon = Daemon(data_dir).start()
    client = daemon.client()
    sids = [client.create_session(name=f"kill-{k}") for k in range(2)]
    # 60 distinct scans per session, renumbered without end.
    streams = {sid: stream_of(60, 180, k) for k, sid in enumerate(sids)}
    acknowledged = {sid: set() for sid in sids}
    next_index = {sid: 0 for sid in sids}
    results = []
    failures = []
    for trial in range(trials):
        stop = threading.Event()

        def stream(sid):
            scans = streams[sid]
            local = random.Random(rng.random())
            while not stop.is_set():
                first = next_index[sid]
                batch = [dict(scans[i % len(scans)], seq=i, stamp=0.1 * i)
                         for i in range(first, first + local.randint(1, 5))]
                body = json.dumps(batch[0] if len(batch) == 1 else {"scans": batch})
                connection = http.client.HTTPConnection("127.0.0.1", daemon.port, timeout=10)
                try:
                    connection.request("POST", f"/v1/sessions/{sid}/scans", body,
                                       {"Content-Type": "application/json"})
                    response = connection.getresponse()
                    reply = response.read()
                    if response.status == 200:
                        for ack in json.loads(reply)["scans"]:
                            acknowledged[sid].add(ack["seq"])
                        next_index[sid] += len(batch)
                    else:
                        failures.append(f"trial {trial}: scan answered {response.status}: {reply[:200]!r}")
                        return
                except (OSError, http.client.HTTPException):
                    return  # the daemon died under this request: it is not acknowledged
                finally:
                    connection.close()

        threads = [threading.Thread(target=stream, args=(sid,)) for sid in sids]
        for thread in threads:
            thread.start()
        time.sleep(rng.uniform(0.05, 1.5))
        daemon.kill()
        stop.set()
        for thread in threads:
            thread.join()
        integrity = integrity_check(os.path.join(data_dir, "sceam.db"))
        daemon.start()
        client = daemon.client()
        missing = 0
        for sid in sids:
            seqs = {p["seq"] for p in client.get(f"/v1/sessions/{sid}/trajectory").json()["poses"]}
            missing += len(acknowledged[sid] - seqs)
            # An unacknowledged last batch may or may not have been stored: continue after
            # whatever the daemon holds.
            last = client.get(f"/v1/sessions/{sid}").json()["last_seq"]
            next_index[sid] = 0 if last is None else last + 1
        results.append({"acknowledged": sum(len(a) for a in acknowledged.values()),
                        "missing": missing, "integrity": integrity})
        if missing or integrity != "ok":
            failures.append(f"trial {trial}: {missing} acknowledged scans missing, integrity {integrity!r}")
    daemon.stop()
    return {"trials": trials,
            "acknowledged_scans": results[-1]["acknowledged"] if results else 0,
            "missing_scans": sum(r["missing"] for r in results),
            "integrity_ok": sum(r["integrity"] == "ok" for r in results),
            "failures": failures}


# ------------------------------------------------------------------------------------
# load


def load_trial(sceamd, seconds, rng, workdir, sessions=16, idle=8, slowloris=8, streams=16):
    daemon = Daemon(os.path.join(workdir, "load-data"),
                    ["--threads", "64", "--max-streams", str(streams), "--keep-alive-s", "5"]).start()
    client = daemon.client()
    sids = [client.create_session(name=f"load-{k}") for k in range(sessions)]
    scans = stream_of(60, 360, 7)
    stop = threading.Event()
    lock = threading.Lock()
    latencies, errors, counts = [], [], [0]
    health = []
    memory = []

    def scan_client(sid, k):
        connection = Connection(daemon.port)
        seq = 0
        while not stop.is_set():
            scan = dict(scans[seq % len(scans)], seq=seq)
            start = time.perf_counter()
            try:
                status, body = connection.request("POST", f"/v1/sessions/{sid}/scans", json.dumps(scan))
            except (OSError, http.client.HTTPException) as error:
                status, body = 0, repr(error).encode()
            elapsed = time.perf_counter() - start
            with lock:
                if status == 200:
                    latencies.append(elapsed)
                    counts[0] += 1
                else:
                    errors.append(f"{status}: {body[:200]!r}")
            seq += 1
        connection.close()

    def idle_client():
        # One request, then silence until the daemon's keep-alive timeout closes it; then
        # again, so that idle connections are held all along.
        while not stop.is_set():
            connection = http.client.HTTPConnection("127.0.0.1", daemon.port, timeout=30)
            try:
                connection.request("GET", "/healthz")
                connection.getresponse().read()
                connection.sock.settimeout(1.0)
                while not stop.is_set():
                    try:
                        if connection.sock.recv(1) == b"":
                            break
                    except socket.timeout:
                        continue
            except (OSError, http.client.HTTPException):
                pass
            finally:
                connection.close()

    def slowloris_client():
        while not stop.is_set():
            try:
                with socket.create_connection(("127.0.0.1", daemon.port), timeout=30) as sock:
                    sock.sendall(b"POST /v1/sessions HTTP/1.1\r\nHost: x\r\n")
                    while not stop.is_set():
                        sock.sendall(b"X-Slow: 1\r\n")
                        time.sleep(1.0)
            except OSError:
                time.sleep(0.1)  # the daemon gave up on us: start again

    def event_client(sid, opened):
        connection = http.client.HTTPConnection("127.0.0.1", daemon.port, timeout=30)
        try:
            connection.request("GET", f"/v1/sessions/{sid}/events")
            response = connection.getresponse()
            opened.append(response.status)
            while not stop.is_set() and response.status == 200:
                if not response.fp.readline():
                    break
        except (OSError, http.client.HTTPException):
            pass
        finally:
            connection.close()

    def prober():
        while not stop.is_set():
            start = time.perf_counter()
            try:
                connection = http.client.HTTPConnection("127.0.0.1", daemon.port, timeout=10)
                connection.request("GET", "/healthz")
                ok = connection.getresponse().status == 200
                connection.close()
            except (OSError, http.client.HTTPException):
                ok = False
            health.append((time.perf_counter() - start, ok))
            memory_sample = rss_mb(daemon.process.pid)
            if memory_sample is not None:
                memory.append((time.monotonic(), memory_sample))
            time.sleep(0.05)

    opened = []
    threads = [threading.Thread(target=event_client, args=(sids[k % sessions], opened))
               for k in range(streams)]
    threads += [threading.Thread(target=idle_client) for _ in range(idle)]
    threads += [threading.Thread(target=slowloris_client) for _ in range(slowloris)]
    for thread in threads:
        thread.start()
    time.sleep(1.0)
    probe = http.client.HTTPConnection("127.0.0.1", daemon.port, timeout=10)
    probe.request("GET", f"/v1/sessions/{sids[0]}/events")
    beyond = probe.getresponse().status  # only the status: a 200 would be a stream
    probe.close()
    threads.append(threading.Thread(target=prober))
    threads += [threading.Thread(target=scan_client, args=(sid, k)) for k, sid in enumerate(sids)]
    for thread in threads[-(sessions + 1):]:
        thread.start()
    started = time.monotonic()
    time.sleep(seconds)
    stop.set()
    # Event streams end when the daemon stops (or at their next heartbeat).
    alive = daemon.alive()
    daemon.stop()
    for thread in threads:
        thread.join(timeout=30)
    shutil.rmtree(os.path.join(workdir, "load-data"), ignore_errors=True)
    health_ms = [h * 1e3 for h, _ in health]
    half = started + seconds / 2
    first_half = [m for t, m in memory if t < half]
    second_half = [m for t, m in memory if t >= half]
    return {
        "seconds": seconds, "sessions": sessions, "idle_connections": idle,
        "slowloris_clients": slowloris, "event_streams_opened": opened.count(200),
        "event_stream_beyond_cap": beyond,
        "scans": counts[0], "scans_per_s": round(counts[0] / seconds, 1), "scan_errors": len(errors),
        "first_errors": errors[:5],
        "scan_latency_ms": {"p50": round(percentile(latencies, 50) * 1e3, 2),
                            "p99": round(percentile(latencies, 99) * 1e3, 2),
                            "max": round(max(latencies) * 1e3, 2)} if latencies else None,
        "healthz": {"probes": len(health), "failed": sum(not ok for _, ok in health),
                    "p50_ms": round(percentile(health_ms, 50), 2),
                    "p99_ms": round(percentile(health_ms, 99), 2),
                    "max_ms": round(max(health_ms), 2),
                    "over_100ms": sum(h > 100 for h in health_ms)},
        "rss_mb": {"max_first_half": round(max(first_half), 1) if first_half else None,
                   "max_second_half": round(max(second_half), 1) if second_half else None,
                   "end": round(memory[-1][1], 1) if memory else None,
                   "second_half_trend_mb_per_min": trend_per_minute(
                       [(t, m) for t, m in memory if t >= half])},
        "daemon_alive": alive,
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--sceamd", required=True)
    parser.add_argument("--trials", type=int, default=20)
    parser.add_argument("--seconds", type=float, default=60.0)
    parser.add_argument("--only", choices=["kill", "load"])
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    sceamd_harness.SCEAMD = args.sceamd
    rng = random.Random(args.seed)
    workdir = tempfile.mkdtemp(prefix="sceam_faults_")
    figures = {}
    ok = True
    try:
        if args.only in (None, "kill"):
            figures["kill"] = kill_trials(args.sceamd, args.trials, rng, workdir)
            ok &= not figures["kill"]["failures"]
        if args.only in (None, "load"):
            figures["load"] = load = load_trial(args.sceamd, args.seconds, rng, workdir)
            ok &= (load["scan_errors"] == 0 and load["healthz"]["failed"] == 0
                   and load["healthz"]["over_100ms"] == 0 and load["daemon_alive"]
                   and load["event_streams_opened"] == 16 and load["event_stream_beyond_cap"] == 503)
    finally:
        shutil.rmtree(workdir, ignore_errors=True)
    figures["ok"] = bool(ok)
    print(json.dumps(figures, indent=2))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
