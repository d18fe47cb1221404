"""GET .../export and POST /v1/sessions/import: a session exported and imported reaches the
same revision, the same maps and the same next plan; bad imports are refused naming the
line and leave no session behind."""

import json
import unittest

from sceamd_harness import DaemonTestCase, Room, TeleportingRobot

PILLAR_ROOM = Room(10.0, 6.0, boxes=[(4.5, 2.5, 5.5, 3.5)])
NDJSON = "application/x-ndjson"


class ExportImportTest(DaemonTestCase):
    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        # A session part way through an exploration: scans, plans, goal results.
        cls.sid = cls.client.create_session(name="exported", config={
            "viewpoints": {"sampling": {"seed": 7}}, "exploration": {"strategy": "sceam"}})
        robot = TeleportingRobot(cls.client, cls.sid, PILLAR_ROOM)
        cls.plans = robot.explore((1.5, 1.5, 0.0), max_decisions=2)
        cls.failed = next(p for p in reversed(cls.plans) if p["goals"])["goals"][-1]
        response = cls.client.post(f"/v1/sessions/{cls.sid}/goals/{cls.failed['id']}/result",
                                   {"outcome": "failed", "reason": "a chair in the way",
                                    "position": cls.failed["position"]})
        assert response.status == 200, response
        cls.export = cls.client.get(f"/v1/sessions/{cls.sid}/export")

    def import_lines(self, text, **kwargs):
        return self.client.post("/v1/sessions/import", text, content_type=NDJSON, **kwargs)

    def session_count(self):
        return len(self.client.get("/v1/sessions").json()["sessions"])

    def test_the_export_lists_every_change_in_order(self):
        self.assertEqual(self.export.status, 200)
        self.assertIn("attachment", self.export.header("Content-Disposition"))
        lines = [json.loads(line) for line in self.export.body.decode().splitlines()]
        self.assertEqual(lines[0]["type"], "session")
        self.assertEqual(lines[0]["config"]["viewpoints"]["sampling"]["seed"], 7)
        self.assertEqual(lines[-1]["type"], "end")
        kinds = [line["type"] for line in lines[1:-1]]
        self.assertEqual(kinds[0], "scan")
        self.assertEqual(kinds.count("plan"), len(self.plans))
        self.assertEqual(kinds[-1], "goal_result")
        self.assertEqual(lines[-2]["state"]["failed_goals"], [self.failed["position"]])
        session = self.client.get(f"/v1/sessions/{self.sid}").json()
        self.assertEqual(lines[-1]["revision"], session["revision"])
        self.assertEqual(kinds.count("scan"), session["scan_count"])

    def test_import_gives_the_same_revision_maps_and_next_plan(self):
        response = self.import_lines(self.export.body)
        self.assertEqual(response.status, 201, response)
        copy = response.json()["id"]
        self.assertEqual(response.header("Location"), f"/v1/sessions/{copy}")
        original = self.client.get(f"/v1/sessions/{self.sid}").json()
        imported = response.json()
        for key in ("revision", "scan_count", "free_area_m2", "trajectory_length_m", "pose",
                    "map_source", "config"):
            self.assertEqual(imported[key], original[key], key)
        self.assertEqual(imported["name"], "exported")
        for path in ("occupancy?format=json", "polygon", "trajectory", "viewpoints",
                     "mesh?format=bin", "viewpoints?strategy=sceam"):
            a = self.client.get(f"/v1/sessions/{self.sid}/{path}")
            b = self.client.get(f"/v1/sessions/{copy}/{path}")
            self.assertEqual(a.status, 200, (path, a))
            if path.startswith("viewpoints"):
                ja, jb = a.json(), b.json()
                ja.pop("compute_ms", None), jb.pop("compute_ms", None)
                self.assertEqual(ja, jb, path)
            else:
                self.assertEqual(a.body, b.body, path)
        plan_a = self.client.post(f"/v1/sessions/{self.sid}/plan").json()
        plan_b = self.client.post(f"/v1/sessions/{copy}/plan").json()
        for plan in (plan_a, plan_b):
            plan.pop("compute_ms")
        self.assertEqual(plan_a, plan_b)
        # And the copy exports the same lines (but its own id).
        lines_a = self.client.get(f"/v1/sessions/{self.sid}/export").body.decode().splitlines()
        lines_b = self.client.get(f"/v1/sessions/{copy}/export").body.decode().splitlines()
        self.assertEqual(lines_a[1:], lines_b[1:])

    def test_bad_imports_are_refused_and_leave_no_session(self):
        lines = self.export.body.decode().splitlines()
        count = self.session_count()
        scan_index = next(i for i, line in enumerate(lines) if '"type":"scan"' in line)
        broken_scan = json.loads(lines[scan_index])
        broken_scan["ranges"] = "far"
        bad_end = json.loads(lines[-1])
        bad_end["revision"] += 1
        header = json.loads(lines[0])
        # Checked as a PUT of the floor plan would be: a hole outside its outer ring.
        stray_hole = json.dumps({"type": "floor_plan", "format": "polygon", "geometry": {
            "outer": [[0, 0], [4, 0], [4, 4], [0, 4]],
            "holes": [[[10, 10], [11, 10], [11, 11], [10, 11]]]}})
        cases = [
            ("\n".join(lines[:1] + [stray_hole]), 422, "lines[1].geometry.holes[0]"),
            ("\n".join(lines[:scan_index] + ["{not json"] + lines[scan_index + 1:]), 400,
             f"lines[{scan_index}]"),
            ("\n".join(lines[:scan_index] + [json.dumps(broken_scan)] + lines[scan_index + 1:]),
             400, f"lines[{scan_index}].ranges"),
            ("\n".join(lines[:-1] + [json.dumps(bad_end)]), 422, f"lines[{len(lines) - 1}].revision"),
            ("\n".join(lines[:1] + ['{"type":"teleport"}']), 422, "lines[1].type"),
            ("\n".join(lines[1:]), 422, "lines[0]"),
            (json.dumps(dict(header, version=9)), 422, "lines[0].version"),
            (json.dumps(dict(header, config={"mapping": {"grid": {"resolution_m": -1}}})), 422,
             "lines[0].config.mapping.grid.resolution_m"),
            ("", 400, "body"),
        ]
        for body, status, field in cases:
            with self.subTest(field=field):
                self.assertProblem(self.import_lines(body), status, field)
        self.assertProblem(self.client.post("/v1/sessions/import", self.export.body,
                                            content_type="application/json"), 415)
        self.assertEqual(self.session_count(), count, "no half-imported session is left")


if __name__ == "__main__":
    unittest.main()
