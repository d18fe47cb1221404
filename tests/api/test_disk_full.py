"""A full disk: with every write failing (a file-size limit of one byte on the running
daemon, which SQLite meets as a failed write), changes and deletes are refused with a 503
and nothing is applied; when space returns the daemon carries on, and a restart has exactly
what was acknowledged."""

import resource
import unittest

from sceamd_harness import DaemonTestCase, cached_stream

SQUARE = {"outer": [[0, 0], [4, 0], [4, 4], [0, 4]], "holes": []}


class DiskFullTest(DaemonTestCase):
    def set_file_size_limit(self, soft):
        _, hard = resource.prlimit(self.daemon.process.pid, resource.RLIMIT_FSIZE)
        resource.prlimit(self.daemon.process.pid, resource.RLIMIT_FSIZE, (soft, hard))

    def test_a_full_disk_is_a_503_and_recovers(self):
        scans = cached_stream(12)
        sid = self.client.create_session(name="scans")
        plan_sid = self.client.create_session(name="plan")
        self.assertEqual(self.client.post(f"/v1/sessions/{sid}/scans", {"scans": scans[:5]}).status, 200)
        before = {s: self.client.get(f"/v1/sessions/{s}").json() for s in (sid, plan_sid)}

        self.set_file_size_limit(1)
        try:
            for attempt in range(3):  # the same refusal each time, not a wedged journal
                with self.subTest(attempt=attempt):
                    self.assertProblem(self.client.post(f"/v1/sessions/{sid}/scans", scans[5]), 503)
                    self.assertProblem(self.client.post(f"/v1/sessions/{sid}/scans",
                                                        {"scans": scans[5:8]}), 503)
                    self.assertProblem(self.client.put(f"/v1/sessions/{plan_sid}/floorplan", SQUARE), 503)
                    self.assertProblem(self.client.post("/v1/sessions", {"name": "new"}), 503)
                    self.assertProblem(self.client.delete(f"/v1/sessions/{plan_sid}"), 503)
            self.assertEqual(self.client.get("/healthz").status, 200)
            self.assertEqual({s: self.client.get(f"/v1/sessions/{s}").json() for s in (sid, plan_sid)},
                             before)
            self.assertEqual(len(self.client.get("/v1/sessions").json()["sessions"]), 2)
        finally:
            self.set_file_size_limit(resource.RLIM_INFINITY)

        self.assertEqual(self.client.post(f"/v1/sessions/{sid}/scans", {"scans": scans[5:8]}).status, 200)
        self.assertEqual(self.client.put(f"/v1/sessions/{plan_sid}/floorplan", SQUARE).status, 200)
        third = self.client.create_session(name="after")
        doomed = self.client.create_session(name="deleted when space returned")
        self.assertEqual(self.client.delete(f"/v1/sessions/{doomed}").status, 204)
        expected = {s: self.client.get(f"/v1/sessions/{s}").json() for s in (sid, plan_sid, third)}
        self.assertEqual(expected[sid]["scan_count"], 8)

        self.daemon.restart(hard=True)
        client = self.daemon.client()
        restored = {s: client.get(f"/v1/sessions/{s}").json() for s in (sid, plan_sid, third)}
        self.assertEqual(client.get(f"/v1/sessions/{doomed}").status, 404)
        self.assertEqual(len(client.get("/v1/sessions").json()["sessions"]), 3)
        for s in restored:
            self.assertEqual(restored[s]["revision"], expected[s]["revision"])
            self.assertEqual(restored[s]["scan_count"], expected[s]["scan_count"])
        self.assertEqual([p["seq"] for p in client.get(f"/v1/sessions/{sid}/trajectory").json()["poses"]],
                         list(range(8)))


if __name__ == "__main__":
    unittest.main()
