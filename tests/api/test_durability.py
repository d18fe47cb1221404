"""Durability: kill -9 in the middle of a scan stream, then a restart that has every
acknowledged scan, with the same poses; graceful restarts that serve identical maps."""

import http.client
import json
import os
import shutil
import sqlite3
import tempfile
import threading
import unittest

from sceamd_harness import Daemon, cached_stream, read_bytes, shared_path


class DurabilityTest(unittest.TestCase):
    def setUp(self):
        self.workdir = tempfile.mkdtemp(prefix="sceam_durability_")
        self.daemon = Daemon(os.path.join(self.workdir, "data")).start()

    def tearDown(self):
        self.daemon.stop()
        shutil.rmtree(self.workdir, ignore_errors=True)

    def test_kill_9_mid_stream_keeps_every_acknowledged_scan(self):
        client = self.daemon.client()
        sid = client.create_session(name="stream")
        scans = cached_stream(200)
        acknowledged = {}
        stop = threading.Event()
        enough = threading.Event()

        def stream():
            # Unchecked raw HTTP: the daemon dies under this loop.
            for scan in scans:
                if stop.is_set():
                    return
                connection = http.client.HTTPConnection("127.0.0.1", self.daemon.port, timeout=10)
                try:
                    connection.request("POST", f"/v1/sessions/{sid}/scans", json.dumps(scan),
                                       {"Content-Type": "application/json"})
                    response = connection.getresponse()
                    body = response.read()
                except (OSError, http.client.HTTPException):
                    return
                finally:
                    connection.close()
                if response.status == 200:
                    ack = json.loads(body)["scans"][0]
                    acknowledged[ack["seq"]] = ack
                if len(acknowledged) >= 60:
                    enough.set()

        thread = threading.Thread(target=stream)
        thread.start()
        self.assertTrue(enough.wait(timeout=120), "the stream did not get going")
        self.daemon.kill()  # while the stream is still sending
        stop.set()
        thread.join(timeout=30)
        acked = dict(acknowledged)
        self.assertGreaterEqual(len(acked), 60)
        self.assertLess(len(acked), len(scans), "the kill came after the stream had ended")

        self.daemon.start()
        client = self.daemon.client()
        session = client.get(f"/v1/sessions/{sid}").json()
        trajectory = client.get(f"/v1/sessions/{sid}/trajectory").json()
        stored = {pose["seq"]: pose for pose in trajectory["poses"]}
        missing = sorted(set(acked) - set(stored))
        self.assertEqual(missing, [], "acknowledged scans lost")
        # At most the one in flight may have been committed without its answer.
        self.assertLessEqual(len(stored) - len(acked), 1)
        for seq, ack in acked.items():
            pose = stored[seq]
            self.assertEqual((pose["x"], pose["y"], pose["theta"]),
                             (ack["pose"]["x"], ack["pose"]["y"], ack["pose"]["theta"]))
        self.assertEqual(session["scan_count"], len(stored))
        self.assertIn("sceam_replay_mismatches_total 0", client.get("/metrics").body.decode())
        # The stream resumes where it stopped; a retry of the in-flight scan is harmless.
        resume = max(stored)
        response = client.post(f"/v1/sessions/{sid}/scans", {"scans": scans[resume:resume + 10]})
        self.assertEqual(response.status, 200, response)
        self.assertTrue(response.json()["scans"][0]["duplicate"])
        self.assertEqual(client.get(f"/v1/sessions/{sid}").json()["scan_count"], resume + 10)

    def test_a_restart_serves_the_same_sessions_and_maps(self):
        client = self.daemon.client()
        mapped = client.create_session({"viewpoints": {"mesh": {"size": 40, "cell_size_m": 0}}},
                                       name="mapped")
        client.post(f"/v1/sessions/{mapped}/scans", {"scans": cached_stream(40, room_key="pillar")})
        planned = client.create_session(name="planned")
        client.put(f"/v1/sessions/{planned}/floorplan",
                   read_bytes(shared_path("anchors", "plans", "house_seed2.json")),
                   content_type="application/json")
        deleted = client.create_session(name="deleted")
        client.delete(f"/v1/sessions/{deleted}")
        routes = ["", "/polygon", "/occupancy", "/occupancy?format=pgm", "/trajectory",
                  "/viewpoints", "/mesh?format=bin"]

        def snapshot(client):
            answer = {}
            for sid in (mapped, planned):
                for route in routes:
                    response = client.get(f"/v1/sessions/{sid}{route}")
                    body = response.body
                    if route == "/viewpoints" and response.status == 200:
                        body = json.loads(body)
                        body.pop("compute_ms")
                    answer[sid + route] = (response.status, body)
            return answer

        before = snapshot(client)
        for hard in (False, True):
            with self.subTest(kill_9=hard):
                self.daemon.restart(hard=hard)
                client = self.daemon.client()
                self.assertEqual(snapshot(client), before)
                ids = {s["id"] for s in client.get("/v1/sessions").json()["sessions"]}
                self.assertEqual(ids, {mapped, planned})

    def test_the_journal_serves_poses_the_daemon_no_longer_keeps_in_memory(self):
        client = self.daemon.client()
        sid = client.create_session(name="long")
        scans = cached_stream(200)
        acks = []
        for start in range(0, 200, 25):
            acks += client.post(f"/v1/sessions/{sid}/scans",
                                {"scans": scans[start:start + 25]}).json()["scans"]
        trajectory = client.get(f"/v1/sessions/{sid}/trajectory").json()
        self.assertEqual([p["seq"] for p in trajectory["poses"]], list(range(200)))
        self.assertEqual([p["x"] for p in trajectory["poses"]], [a["pose"]["x"] for a in acks])

        def retried(seq):
            answer = client.post(f"/v1/sessions/{sid}/scans", {"scans": [scans[seq]]}).json()
            self.assertEqual(answer["duplicates"], 1)
            return answer["scans"][0]

        for seq in (0, 5, 199):
            self.assertEqual(retried(seq), dict(acks[seq], duplicate=True))
        # A database from before the poses table (schema 2): its sessions fill theirs in.
        self.daemon.stop()
        database = sqlite3.connect(os.path.join(self.daemon.data_dir, "sceam.db"))
        with database:
            database.execute("DELETE FROM poses")
            database.execute("UPDATE schema_version SET version = 2")
        database.close()
        self.daemon.start()
        client = self.daemon.client()
        self.assertEqual(client.get(f"/v1/sessions/{sid}/trajectory").json(), trajectory)
        self.assertEqual(retried(5), dict(acks[5], duplicate=True))
        database = sqlite3.connect(os.path.join(self.daemon.data_dir, "sceam.db"))
        self.assertEqual(database.execute("SELECT version FROM schema_version").fetchall(), [(3,)])
        database.close()

    def test_a_second_daemon_on_the_same_data_dir_refuses_to_start(self):
        second = Daemon(self.daemon.data_dir)
        with self.assertRaises(RuntimeError):
            second.start()
        self.assertIn("another sceamd", second.log())
        self.assertTrue(self.daemon.alive())


if __name__ == "__main__":
    unittest.main()
