"""Concurrent clients: independent sessions in parallel, retries racing on one session,
many readers of one revision's viewpoints, and idle keep-alive connections that must not
starve the daemon's workers."""

import concurrent.futures
import re
import socket
import unittest

from sceamd_harness import DaemonTestCase, cached_stream, read_bytes, shared_path


def read_response(connection):
    """One whole HTTP response from a raw socket (headers, then Content-Length bytes)."""
    data = b""
    while b"\r\n\r\n" not in data:
        data += connection.recv(4096)
    head, _, body = data.partition(b"\r\n\r\n")
    length = int(re.search(rb"Content-Length: (\d+)", head).group(1))
    while len(body) < length:
        body += connection.recv(4096)
    return head


def stage_count(metrics_text, stage):
    match = re.search(r'sceam_pipeline_stage_seconds_count\{stage="%s"\} (\d+)' % re.escape(stage),
                      metrics_text)
    return int(match.group(1)) if match else 0


class ConcurrencyTest(DaemonTestCase):
    daemon_args = ("--threads", "16", "--keep-alive-s", "2")

    def test_clients_on_different_sessions_run_in_parallel_and_agree(self):
        scans = cached_stream(30)
        sessions = [self.client.create_session(name=f"robot {i}") for i in range(8)]

        def drive(sid):
            acks = []
            for scan in scans:
                response = self.client.post(f"/v1/sessions/{sid}/scans", scan)
                assert response.status == 200, response
                acks.append(response.json()["scans"][0])
            return acks

        with concurrent.futures.ThreadPoolExecutor(max_workers=8) as pool:
            results = list(pool.map(drive, sessions))
        # The same scans give the same poses in every session: sessions share no state.
        for acks in results[1:]:
            self.assertEqual([a["pose"] for a in acks], [a["pose"] for a in results[0]])
        for sid in sessions:
            self.assertEqual(self.client.get(f"/v1/sessions/{sid}").json()["scan_count"], 30)
            self.client.delete(f"/v1/sessions/{sid}")

    def test_racing_retries_on_one_session_apply_each_scan_once(self):
        sid = self.client.create_session()
        scans = cached_stream(20)

        def send_all(_):
            statuses = []
            for scan in scans:
                statuses.append(self.client.post(f"/v1/sessions/{sid}/scans", scan).status)
            return statuses

        with concurrent.futures.ThreadPoolExecutor(max_workers=4) as pool:
            outcomes = list(pool.map(send_all, range(4)))
        # Each client sends in order, so every seq below the last applied one was applied
        # by someone: all are acknowledged, and each is applied once.
        self.assertEqual({s for statuses in outcomes for s in statuses}, {200})
        trajectory = self.client.get(f"/v1/sessions/{sid}/trajectory").json()
        self.assertEqual([p["seq"] for p in trajectory["poses"]], list(range(20)))
        self.client.delete(f"/v1/sessions/{sid}")

    def test_many_readers_of_a_new_revision_compute_it_once(self):
        sid = self.client.create_session()
        self.client.put(f"/v1/sessions/{sid}/floorplan",
                        read_bytes(shared_path("anchors", "plans", "house_seed3.json")),
                        content_type="application/json")
        before = stage_count(self.client.get("/metrics").body.decode(), "viewpoints")
        with concurrent.futures.ThreadPoolExecutor(max_workers=8) as pool:
            bodies = list(pool.map(lambda _: self.client.get(f"/v1/sessions/{sid}/viewpoints").body,
                                   range(8)))
        self.assertEqual(len(set(bodies)), 1)
        after = stage_count(self.client.get("/metrics").body.decode(), "viewpoints")
        self.assertEqual(after - before, 1)
        self.client.delete(f"/v1/sessions/{sid}")

    def test_idle_keep_alive_connections_do_not_starve_health_checks(self):
        # More idle keep-alive connections than workers: each holds one until the short
        # keep-alive timeout closes it, after which /healthz must be answered.
        idle = []
        for _ in range(24):
            connection = socket.create_connection(("127.0.0.1", self.daemon.port), timeout=10)
            connection.sendall(b"GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n")
            idle.append(connection)
        try:
            for connection in idle:
                self.assertIn(b"200 OK", read_response(connection))
            probe = socket.create_connection(("127.0.0.1", self.daemon.port), timeout=10)
            probe.sendall(b"GET /healthz HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n")
            self.assertIn(b"200 OK", read_response(probe))
            probe.close()
            # The daemon closed the idle ones on its own.
            for connection in idle:
                self.assertEqual(connection.recv(4096), b"")
        finally:
            for connection in idle:
                connection.close()


if __name__ == "__main__":
    unittest.main()
