"""A session's life from a scan stream: corrected poses, occupancy grid (JSON, PGM, PNG,
zip), polygon GeoJSON, trajectory, viewpoints; idempotent retries; and every way a scan is
refused (with the session left as it was)."""

import io
import math
import struct
import unittest
import zipfile

from sceamd_harness import DaemonTestCase, Room, cached_stream, scan_stream

ROOM_AREA = 10.0 * 6.0 - 1.0  # the pillar room of cached_stream(..., room_key="pillar")


class ScanStreamTest(DaemonTestCase):
    def post_scans(self, sid, body, **kwargs):
        return self.client.post(f"/v1/sessions/{sid}/scans", body, **kwargs)

    def session(self, sid):
        return self.client.get(f"/v1/sessions/{sid}").json()

    def test_a_stream_builds_every_map(self):
        sid = self.client.create_session(name="pillar room")
        scans = cached_stream(60, room_key="pillar")
        for start in range(0, 60, 10):  # one scan per request, then batches
            if start < 20:
                for scan in scans[start:start + 10]:
                    self.assertEqual(self.post_scans(sid, scan).status, 200)
            else:
                response = self.post_scans(sid, {"scans": scans[start:start + 10]})
                self.assertEqual(response.status, 200, response)
                result = response.json()
                self.assertEqual(result["applied"], 10)
                self.assertEqual([a["seq"] for a in result["scans"]], list(range(start, start + 10)))
                for ack, scan in zip(result["scans"], scans[start:start + 10]):
                    # Exact odometry: the corrected pose stays on it.
                    self.assertLess(math.hypot(ack["pose"]["x"] - scan["pose"]["x"],
                                               ack["pose"]["y"] - scan["pose"]["y"]), 0.1)
        session = self.session(sid)
        self.assertEqual(session["status"], "mapping")
        self.assertEqual(session["map_source"], "scans")
        self.assertEqual(session["scan_count"], 60)
        self.assertEqual(session["last_seq"], 59)
        self.assertGreater(session["trajectory_length_m"], 10.0)
        self.assertLess(abs(session["free_area_m2"] - ROOM_AREA) / ROOM_AREA, 0.15)

        grid = self.client.get(f"/v1/sessions/{sid}/occupancy?format=json").json()
        info = grid["info"]
        self.assertEqual(len(grid["data"]), info["width"] * info["height"])
        self.assertEqual(info["resolution"], 0.05)
        def cell(x, y):
            col = int((x - info["origin"]["position"]["x"]) / info["resolution"])
            row = int((y - info["origin"]["position"]["y"]) / info["resolution"])
            return grid["data"][row * info["width"] + col]
        self.assertLess(cell(2.0, 3.0), 20)        # open floor: free
        self.assertGreater(cell(4.5, 3.0), 65)     # the pillar's face: occupied
        self.assertEqual(cell(5.0, 3.0), -1)       # inside the pillar: never seen

        pgm = self.client.get(f"/v1/sessions/{sid}/occupancy?format=pgm")
        self.assertTrue(pgm.body.startswith(b"P5"))
        self.assertEqual(float(pgm.header("X-Map-Resolution")), 0.05)
        self.assertEqual(int(pgm.header("X-Map-Width")), info["width"])
        png = self.client.get(f"/v1/sessions/{sid}/occupancy?format=png")
        self.assertTrue(png.body.startswith(b"\x89PNG\r\n\x1a\n"))
        self.assertEqual(struct.unpack(">II", png.body[16:24]), (info["width"], info["height"]))
        archive = zipfile.ZipFile(io.BytesIO(self.client.get(
            f"/v1/sessions/{sid}/occupancy?format=zip").body))
        self.assertEqual(archive.namelist(), ["map.pgm", "map.yaml"])
        self.assertEqual(archive.read("map.pgm"), pgm.body)
        self.assertIn(b"image: map.pgm", archive.read("map.yaml"))

        polygon = self.client.get(f"/v1/sessions/{sid}/polygon").json()
        self.assertEqual(polygon["properties"]["source"], "scans")
        buffered_area = (10.0 - 0.5) * (6.0 - 0.5) - 1.5 * 1.5
        self.assertLess(abs(polygon["properties"]["area_m2"] - buffered_area) / buffered_area, 0.15)
        self.assertEqual(len(polygon["geometry"]["coordinates"][0]), 2, "the pillar is a hole")

        trajectory = self.client.get(f"/v1/sessions/{sid}/trajectory").json()
        self.assertEqual([p["seq"] for p in trajectory["poses"]], list(range(60)))
        self.assertGreater(len(trajectory["nodes"]), 50)

        viewpoints = self.client.get(f"/v1/sessions/{sid}/viewpoints").json()
        self.assertEqual(viewpoints["source"], "scans")
        self.assertEqual(viewpoints["revision"], session["revision"])
        self.assertGreater(len(viewpoints["viewpoints"]), 0)
        # The scan polygons come buffered already: the visibility mesh spans the polygon
        # map, not a second, 0.25 m narrower, buffer of it.
        xs = [x for part in polygon["geometry"]["coordinates"] for x, _ in part[0]]
        ys = [y for part in polygon["geometry"]["coordinates"] for _, y in part[0]]
        bounds = viewpoints["mesh"]["bounds"]
        for got, polygon_bound in zip(bounds["min"] + bounds["max"],
                                      [min(xs), min(ys), max(xs), max(ys)]):
            self.assertAlmostEqual(got, polygon_bound, delta=0.05)
        self.client.delete(f"/v1/sessions/{sid}")

    def test_a_retried_seq_is_applied_once(self):
        sid = self.client.create_session()
        scans = cached_stream(12)
        first = self.post_scans(sid, {"scans": scans[:6]}).json()
        before = self.session(sid)
        retry = self.post_scans(sid, scans[3]).json()
        self.assertEqual(retry["applied"], 0)
        self.assertEqual(retry["duplicates"], 1)
        self.assertTrue(retry["scans"][0]["duplicate"])
        self.assertEqual(retry["scans"][0]["pose"], first["scans"][3]["pose"])
        self.assertEqual(retry["scans"][0]["revision"], first["scans"][3]["revision"])
        self.assertEqual(self.session(sid)["revision"], before["revision"])
        # A batch retried after a lost response: the known part is acknowledged again,
        # the rest applied.
        overlap = self.post_scans(sid, {"scans": scans[4:9]}).json()
        self.assertEqual([a["duplicate"] for a in overlap["scans"]], [True, True, False, False, False])
        self.assertEqual(overlap["applied"], 3)
        session = self.session(sid)
        self.assertEqual(session["scan_count"], 9)
        self.assertEqual([p["seq"] for p in self.client.get(
            f"/v1/sessions/{sid}/trajectory").json()["poses"]], list(range(9)))
        self.client.delete(f"/v1/sessions/{sid}")

    def test_seq_that_goes_backwards_is_a_409(self):
        sid = self.client.create_session()
        scans = cached_stream(12)
        self.post_scans(sid, scans[0])
        self.post_scans(sid, scans[5])  # seqs may skip
        self.assertProblem(self.post_scans(sid, scans[3]), 409, "seq")
        self.assertProblem(self.post_scans(sid, {"scans": [scans[7], scans[6]]}), 409, "scans[1].seq")
        self.assertProblem(self.post_scans(sid, {"scans": [scans[8], scans[8]]}), 409, "scans[1].seq")
        self.assertEqual(self.session(sid)["scan_count"], 2)
        self.client.delete(f"/v1/sessions/{sid}")

    def test_scans_without_seq_are_numbered(self):
        sid = self.client.create_session()
        scans = cached_stream(3)
        for scan in scans:
            del scan["seq"]
        acks = self.post_scans(sid, {"scans": scans}).json()["scans"]
        self.assertEqual([a["seq"] for a in acks], [0, 1, 2])
        self.client.delete(f"/v1/sessions/{sid}")

    def test_invalid_scans_are_refused_whole(self):
        sid = self.client.create_session()
        good = cached_stream(8)
        self.post_scans(sid, {"scans": good[:2]})
        before = self.session(sid)

        def variant(**changes):
            scan = dict(good[2])
            for key, value in changes.items():
                if value is None:
                    scan.pop(key, None)
                else:
                    scan[key] = value
            return scan

        n = len(good[2]["ranges"])
        cases = [
            (variant(angle_increment=0.0), 422, "angle_increment"),
            (variant(angle_increment=-0.01), 422, "angle_increment"),
            (variant(angle_max=good[2]["angle_min"] + 0.5), 422, "ranges"),
            (variant(ranges=[1.0] * 10001, angle_increment=0.0001), 422, "ranges"),
            (variant(ranges=[]), 422, "ranges"),
            (variant(range_max=150.0), 422, "range_max"),
            (variant(range_min=-1.0), 422, "range_min"),
            (variant(intensities=[1.0] * 3), 422, "intensities"),
            (variant(pose={"x": 20000.0, "y": 0.0, "theta": 0.0}), 422, "pose"),
            (variant(ranges=good[2]["ranges"][:5] + ["far"] + good[2]["ranges"][6:]), 400, "ranges[5]"),
            (variant(pose=None), 400, "pose"),
            (variant(pose={"x": 1, "y": 2}), 400, "pose.theta"),
            (variant(pose={"x": 1, "y": 2, "theta": 0, "z": 0}), 400, "pose.z"),
            (variant(angle_min="0"), 400, "angle_min"),
            (variant(seq=-3), 400, "seq"),
            (variant(header={"frame_id": "laser"}), 400, "header"),
        ]
        for scan, status, field in cases:
            with self.subTest(field=field, status=status):
                self.assertProblem(self.post_scans(sid, scan), status, field)
                # In a batch, the same scan third: named by its index, and the two good
                # scans before it are not applied either.
                batch = {"scans": [good[2], good[3], scan]}
                self.assertProblem(self.post_scans(sid, batch), status, f"scans[2].{field}")
        self.assertProblem(self.post_scans(sid, {"scans": []}), 422, "scans")
        self.assertProblem(self.post_scans(sid, {"scans": [good[2]] * 1001}), 422, "scans")
        self.assertProblem(self.post_scans(sid, {"scans": [good[2]], "extra": 1}), 400, "extra")
        self.assertProblem(self.post_scans(sid, [good[2]]), 400, "body")
        self.assertProblem(self.post_scans(sid, "{", content_type="application/json"), 400, "body")
        self.assertProblem(self.post_scans(sid, b"", content_type="application/json"), 400, "body")
        self.assertProblem(self.post_scans(sid, "seq=1", content_type="text/plain"), 415)
        after = self.session(sid)
        self.assertEqual(after["revision"], before["revision"])
        self.assertEqual(after["scan_count"], 2)
        self.assertEqual(n, len(good[2]["ranges"]))
        self.client.delete(f"/v1/sessions/{sid}")

    def test_no_returns_and_out_of_range_readings_are_not_errors(self):
        sid = self.client.create_session()
        scan = cached_stream(1)[0]
        scan["ranges"] = [None if i % 3 == 0 else (0.01 if i % 3 == 1 else r)
                          for i, r in enumerate(scan["ranges"])]
        response = self.post_scans(sid, scan)
        self.assertEqual(response.status, 200, response)
        self.client.delete(f"/v1/sessions/{sid}")

    def test_a_batch_that_fails_half_way_changes_nothing(self):
        # The grid's cell cap is checked as the scans are applied, so the third scan of
        # this batch fails after two were mapped: the session must be rolled back, and
        # then continue exactly as a twin that never saw the batch.
        config = {"mapping": {"grid": {"max_cells": 120000}}}
        sid = self.client.create_session(config)
        twin = self.client.create_session(config)
        scans = cached_stream(8)
        for session in (sid, twin):
            self.assertEqual(self.post_scans(session, {"scans": scans[:3]}).status, 200)
        far = dict(scans[5], pose={"x": 60.0, "y": 40.0, "theta": 0.0})
        response = self.post_scans(sid, {"scans": [scans[3], scans[4], far]})
        self.assertProblem(response, 422)
        self.assertEqual(self.session(sid)["scan_count"], 3)
        self.assertEqual(self.session(sid)["revision"], self.session(twin)["revision"])
        rest = {"scans": scans[3:8]}
        self.assertEqual(self.post_scans(sid, rest).json(), self.post_scans(twin, rest).json())
        self.assertEqual(self.client.get(f"/v1/sessions/{sid}/occupancy").body,
                         self.client.get(f"/v1/sessions/{twin}/occupancy").body)
        for session in (sid, twin):
            self.client.delete(f"/v1/sessions/{session}")

    def test_scan_matching_corrects_drifting_odometry(self):
        room = Room(10.0, 6.0, boxes=[(4.5, 2.5, 5.5, 3.5)])
        truth = scan_stream(room, 40, beams=360)
        drifted = []
        for k, scan in enumerate(truth):
            scan = dict(scan)
            pose = scan["pose"]
            # 2 cm and 0.2 degrees of drift per scan, accumulating.
            scan["pose"] = {"x": pose["x"] + 0.02 * k, "y": pose["y"], "theta": pose["theta"] + 0.0035 * k}
            drifted.append(scan)
        sid = self.client.create_session()
        acks = self.post_scans(sid, {"scans": drifted}).json()["scans"]
        corrected = math.hypot(acks[-1]["pose"]["x"] - truth[-1]["pose"]["x"],
                               acks[-1]["pose"]["y"] - truth[-1]["pose"]["y"])
        raw = math.hypot(drifted[-1]["pose"]["x"] - truth[-1]["pose"]["x"],
                         drifted[-1]["pose"]["y"] - truth[-1]["pose"]["y"])
        self.assertLess(corrected, raw / 3, (corrected, raw))
        self.assertIn("matched", {a["match"] for a in acks})
        self.client.delete(f"/v1/sessions/{sid}")

    def test_sensor_offset_and_disabled_matching(self):
        sid = self.client.create_session({"mapping": {"use_scan_matching": False,
                                                      "sensor_offset": {"x": 0.0, "y": 0.0, "theta": 0.0}}})
        acks = self.post_scans(sid, {"scans": cached_stream(3)}).json()["scans"]
        self.assertEqual({a["match"] for a in acks}, {"disabled"})
        self.client.delete(f"/v1/sessions/{sid}")


if __name__ == "__main__":
    unittest.main()
