"""sceam-sim run --server: the simulated robot explores a small plan through a live sceamd,
and every metric (all but the wall clock) equals the in-process run's for the same seed:
the same maps, the same goals, the same path."""

import json
import os
import shutil
import subprocess
import tempfile
import unittest

from sceamd_harness import DaemonTestCase, SOURCE_DIR

SIM = os.environ.get("SCEAM_SIM", os.path.join(SOURCE_DIR, "build", "bin", "sceam-sim"))
PLAN = os.path.join(SOURCE_DIR, "examples", "plans", "two_rooms.json")
# A coarse sensor keeps the two runs short; the comparison does not depend on it.
COARSE = ["--beams", "180", "--rate", "4", "--max-time", "600"]


def without_wall_clock(metrics):
    metrics = dict(metrics)
    metrics.pop("wall_clock", None)
    return metrics


class SimulatorOverRestTest(DaemonTestCase):
    def run_sim(self, out, *extra):
        result = subprocess.run([SIM, "run", "--plan", PLAN, "--strategy", "sceam", "--seed", "3",
                                 "--out", out, *COARSE, *extra], capture_output=True, text=True)
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(os.path.join(out, "metrics.json"), encoding="utf-8") as f:
            return json.load(f)

    def test_same_seed_same_metrics_in_process_and_over_rest(self):
        workdir = tempfile.mkdtemp(prefix="sceam_sim_rest_")
        self.addCleanup(shutil.rmtree, workdir, True)
        local = self.run_sim(os.path.join(workdir, "local"))
        remote = self.run_sim(os.path.join(workdir, "remote"), "--server",
                              f"http://127.0.0.1:{self.daemon.port}")
        self.assertTrue(local["metrics"]["completed"], local["metrics"])
        self.assertEqual(without_wall_clock(remote), without_wall_clock(local))
        for name in ("trajectory.csv", "map.pgm", "polygons.geojson"):
            with open(os.path.join(workdir, "local", name), "rb") as a, \
                    open(os.path.join(workdir, "remote", name), "rb") as b:
                self.assertEqual(a.read(), b.read(), name)

        # The daemon holds the run: its scans, plans and goal results, ending done.
        sessions = self.client.get("/v1/sessions").json()["sessions"]
        self.assertEqual(len(sessions), 1)
        sid = sessions[0]["id"]
        lines = [json.loads(line) for line in
                 self.client.get(f"/v1/sessions/{sid}/export").body.decode().splitlines()]
        kinds = [line["type"] for line in lines]
        self.assertEqual(kinds.count("plan"), local["metrics"]["decisions"])
        self.assertEqual(kinds.count("goal_result"),
                         local["metrics"]["goals_reached"] + local["metrics"]["goals_failed"])
        self.assertEqual(sessions[0]["scan_count"], kinds.count("scan"))

    def test_an_unreachable_server_is_one_line_and_status_2(self):
        workdir = tempfile.mkdtemp(prefix="sceam_sim_rest_")
        self.addCleanup(shutil.rmtree, workdir, True)
        result = subprocess.run([SIM, "run", "--plan", PLAN, "--server", "http://127.0.0.1:1",
                                 *COARSE], capture_output=True, text=True)
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)


if __name__ == "__main__":
    unittest.main()
