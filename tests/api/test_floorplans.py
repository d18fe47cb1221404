"""A session's life from a floor plan: every accepted format, then viewpoints and the
visibility mesh in JSON, binary and PLY; and every way a floor plan is refused."""

import base64
import glob
import json
import os
import struct
import unittest

from sceamd_harness import DaemonTestCase, multipart, read_bytes, shared_path


def inside_bounds(point, bounds, slack=0.0):
    return (bounds["min"][0] - slack <= point[0] <= bounds["max"][0] + slack and
            bounds["min"][1] - slack <= point[1] <= bounds["max"][1] + slack)


class FloorPlanTest(DaemonTestCase):
    def put_plan(self, sid, body, content_type="application/json"):
        return self.client.put(f"/v1/sessions/{sid}/floorplan", body, content_type=content_type)

    def check_viewpoints(self, sid, plan):
        response = self.client.get(f"/v1/sessions/{sid}/viewpoints")
        self.assertEqual(response.status, 200, response)
        viewpoints = response.json()
        self.assertEqual(viewpoints["revision"], plan["revision"])
        self.assertEqual(viewpoints["source"], "floor_plan")
        self.assertGreater(len(viewpoints["viewpoints"]), 0)
        for viewpoint in viewpoints["viewpoints"]:
            self.assertTrue(inside_bounds((viewpoint["x"], viewpoint["y"]), plan["bounds"]))
        return viewpoints

    def test_anchor_plans_give_viewpoints_in_every_house(self):
        for path in sorted(glob.glob(shared_path("anchors", "plans", "*.json"))):
            with self.subTest(plan=os.path.basename(path)):
                sid = self.client.create_session()
                response = self.put_plan(sid, read_bytes(path))
                self.assertEqual(response.status, 200, response)
                plan = response.json()
                self.assertEqual(plan["format"], "polygon")
                self.assertGreater(plan["area_m2"], 1.0)
                viewpoints = self.check_viewpoints(sid, plan)
                # A plan as drawn gets the viewpoints' own buffer (0.25 m; a scan map,
                # buffered already, does not).
                mesh, drawn = viewpoints["mesh"]["bounds"], plan["bounds"]
                for got, want in zip(mesh["min"] + mesh["max"],
                                     [b + 0.25 for b in drawn["min"]] +
                                     [b - 0.25 for b in drawn["max"]]):
                    self.assertAlmostEqual(got, want, delta=0.05)
                session = self.client.get(f"/v1/sessions/{sid}").json()
                self.assertEqual(session["status"], "floor_plan")
                self.assertAlmostEqual(session["free_area_m2"], plan["area_m2"])
                self.client.delete(f"/v1/sessions/{sid}")

    def test_mesh_formats_agree(self):
        sid = self.client.create_session({"viewpoints": {"mesh": {"compute_variance": True}}})
        plan = self.put_plan(sid, read_bytes(shared_path("anchors", "plans", "lshape.json"))).json()
        mesh = self.client.get(f"/v1/sessions/{sid}/mesh?layer=visibility&format=json").json()
        width, height = mesh["grid"]["width"], mesh["grid"]["height"]
        cells = width * height
        self.assertEqual(mesh["revision"], plan["revision"])
        self.assertEqual(len(mesh["mean"]), cells)
        self.assertEqual(len(mesh["variance"]), cells)
        self.assertIn(1, mesh["inside"])

        binary = self.client.get(f"/v1/sessions/{sid}/mesh?format=bin")
        self.assertEqual(binary.header("X-Mesh-Arrays"), "mean,variance,inside")
        self.assertEqual(int(binary.header("X-Mesh-Width")), width)
        self.assertEqual(int(binary.header("X-Mesh-Height")), height)
        self.assertAlmostEqual(float(binary.header("X-Mesh-Min-X")), mesh["grid"]["min"][0])
        self.assertEqual(len(binary.body), 3 * cells * 4)
        values = struct.unpack(f"<{3 * cells}f", binary.body)
        for i in range(0, cells, max(1, cells // 50)):
            self.assertAlmostEqual(values[i], mesh["mean"][i], places=5)
            self.assertAlmostEqual(values[cells + i], mesh["variance"][i], places=5)
            self.assertEqual(values[2 * cells + i], float(mesh["inside"][i]))

        ply = self.client.get(f"/v1/sessions/{sid}/mesh?format=ply")
        header, _, payload = ply.body.partition(b"end_header\n")
        lines = header.decode().splitlines()
        self.assertEqual(lines[:2], ["ply", "format binary_little_endian 1.0"])
        vertices = int(next(l for l in lines if l.startswith("element vertex")).split()[-1])
        faces = int(next(l for l in lines if l.startswith("element face")).split()[-1])
        self.assertEqual(vertices, cells)
        self.assertGreater(faces, 0)
        vertex_size = 4 * 4 + 1  # x, y, z, variance, inside
        self.assertEqual(len(payload), vertices * vertex_size + faces * (1 + 3 * 4))
        x, y, z = struct.unpack_from("<3f", payload, 0)
        self.assertAlmostEqual(z, mesh["mean"][0], places=5)
        self.client.delete(f"/v1/sessions/{sid}")

    def test_viewpoints_and_mesh_are_cached_and_conditional(self):
        sid = self.client.create_session()
        self.put_plan(sid, read_bytes(shared_path("anchors", "plans", "house_seed1.json")))
        first = self.client.get(f"/v1/sessions/{sid}/viewpoints")
        second = self.client.get(f"/v1/sessions/{sid}/viewpoints")
        self.assertEqual(first.body, second.body)  # compute_ms too: computed once
        tag = first.header("ETag")
        self.assertEqual(self.client.get(f"/v1/sessions/{sid}/viewpoints",
                                         headers={"If-None-Match": tag}).status, 304)
        mesh = self.client.get(f"/v1/sessions/{sid}/mesh?format=bin")
        self.assertEqual(self.client.get(f"/v1/sessions/{sid}/mesh?format=bin",
                                         headers={"If-None-Match": mesh.header("ETag")}).status, 304)
        # A new plan is a new revision: the old tag no longer matches.
        self.put_plan(sid, read_bytes(shared_path("anchors", "plans", "lshape.json")))
        third = self.client.get(f"/v1/sessions/{sid}/viewpoints", headers={"If-None-Match": tag})
        self.assertEqual(third.status, 200)
        self.assertEqual(third.json()["revision"], first.json()["revision"] + 1)
        self.client.delete(f"/v1/sessions/{sid}")

    def test_houseexpo_and_geojson_plans(self):
        sid = self.client.create_session()
        houseexpo = glob.glob(shared_path("data", "houseexpo", "*.json"))[0]
        response = self.put_plan(sid, read_bytes(houseexpo))
        self.assertEqual(response.status, 200, response)
        self.check_viewpoints(sid, response.json())
        square = {"type": "Feature", "properties": {},
                  "geometry": {"type": "Polygon",
                               "coordinates": [[[0, 0], [8, 0], [8, 5], [0, 5], [0, 0]],
                                               [[3, 2], [3, 3], [4, 3], [4, 2], [3, 2]]]}}
        response = self.put_plan(sid, json.dumps(square), content_type="application/geo+json")
        self.assertEqual(response.status, 200, response)
        self.assertAlmostEqual(response.json()["area_m2"], 39.0)
        polygon = self.client.get(f"/v1/sessions/{sid}/polygon").json()
        self.assertEqual(polygon["properties"]["source"], "floor_plan")
        rings = polygon["geometry"]["coordinates"][0]
        self.assertEqual(len(rings), 2)  # the hole survives
        self.assertEqual(rings[0][0], rings[0][-1])  # closed, as GeoJSON wants
        self.check_viewpoints(sid, response.json())
        self.client.delete(f"/v1/sessions/{sid}")

    def test_raster_maps_as_multipart(self):
        for directory in ("UMA_236_237", "turtlebot3_world", "nav2_depot"):
            with self.subTest(map=directory):
                folder = shared_path("data", "maps", directory)
                yaml_path = glob.glob(os.path.join(folder, "*.yaml"))[0]
                image_path = glob.glob(os.path.join(folder, "*.pgm"))[0]
                body, content_type = multipart({
                    "image": (os.path.basename(image_path), read_bytes(image_path)),
                    "yaml": (os.path.basename(yaml_path), read_bytes(yaml_path))})
                sid = self.client.create_session()
                response = self.put_plan(sid, body, content_type=content_type)
                self.assertEqual(response.status, 200, response)
                plan = response.json()
                self.assertEqual(plan["format"], "raster")
                self.assertGreater(plan["area_m2"], 1.0)
                self.check_viewpoints(sid, plan)
                self.client.delete(f"/v1/sessions/{sid}")

    def test_raster_map_as_json(self):
        folder = shared_path("data", "maps", "UMA_236_237")
        image = read_bytes(os.path.join(folder, "UMA_236_237.pgm"))
        body = {"image": "UMA_236_237.pgm",
                "image_base64": "data:image/x-portable-graymap;base64," +
                                base64.b64encode(image).decode(),
                "resolution": 0.05, "origin": [-4.0, -4.0, 0.0], "negate": 0,
                "occupied_thresh": 0.65, "free_thresh": 0.196, "mode": "trinary"}
        sid = self.client.create_session()
        as_json = self.put_plan(sid, body)
        self.assertEqual(as_json.status, 200, as_json)
        multi, content_type = multipart({
            "image": ("m.pgm", image),
            "yaml": ("m.yaml", read_bytes(os.path.join(folder, "UMA_236_237.yaml")))})
        as_multipart = self.put_plan(sid, multi, content_type=content_type).json()
        self.assertEqual(as_json.json()["area_m2"], as_multipart["area_m2"])
        self.assertEqual(as_multipart["revision"], as_json.json()["revision"] + 1)
        # A PNG map (giraff homes have no YAML: metadata as JSON).
        png = read_bytes(shared_path("data", "maps", "giraff_homes", "EX2.png"))
        response = self.put_plan(sid, {"image_base64": base64.b64encode(png).decode(),
                                       "resolution": 0.05, "origin": [0, 0]})
        self.assertEqual(response.status, 200, response)
        self.client.delete(f"/v1/sessions/{sid}")

    def test_refused_plans_leave_the_session_unchanged(self):
        sid = self.client.create_session()
        good = self.put_plan(sid, read_bytes(shared_path("anchors", "plans", "lshape.json"))).json()
        bow_tie = {"outer": [[0, 0], [4, 4], [4, 0], [0, 4]], "holes": []}
        yaml_text = b"image: m.pgm\norigin: [0, 0, 0]\n"
        pgm = read_bytes(shared_path("data", "maps", "UMA_236_237", "UMA_236_237.pgm"))
        cases = [
            (bow_tie, "application/json", 422, None),
            ({"outer": [[0, 0], [1, 0]], "holes": []}, "application/json", 422, None),
            ({"outer": "nope"}, "application/json", 422, None),
            ("{broken", "application/json", 400, "body"),
            ("<plan/>", "application/xml", 415, "Content-Type"),
            ({"image_base64": "***", "resolution": 0.05, "origin": [0, 0]}, "application/json",
             400, "image_base64"),
            ({"image_base64": "AAAA", "resolution": 0.05}, "application/json", 400, "origin"),
            ({"image_base64": "AAAA", "resolution": 0.05, "origin": [0, 0], "colour": 1},
             "application/json", 400, "colour"),
            ({"image_base64": base64.b64encode(b"not an image").decode(), "resolution": 0.05,
              "origin": [0, 0]}, "application/json", 422, "image"),
            ({"image_base64": base64.b64encode(pgm).decode(), "resolution": 0.05,
              "origin": [0, 0], "free_thresh": 2}, "application/json", 422, "free_thresh"),
            (multipart({"image": ("m.pgm", pgm)}), None, 400, "yaml"),
            (multipart({"image": ("m.pgm", pgm), "yaml": ("m.yaml", yaml_text)}), None, 422,
             "yaml.resolution"),
        ]
        for body, content_type, status, field in cases:
            with self.subTest(status=status, field=field, body=str(body)[:60]):
                if isinstance(body, tuple):
                    body, content_type = body
                response = self.put_plan(sid, body, content_type=content_type)
                problem = self.assertProblem(response, status, field)
                self.assertTrue(problem["detail"])
        session = self.client.get(f"/v1/sessions/{sid}").json()
        self.assertEqual(session["revision"], good["revision"])
        self.client.delete(f"/v1/sessions/{sid}")

    def test_maps_before_any_data(self):
        sid = self.client.create_session()
        self.assertProblem(self.client.get(f"/v1/sessions/{sid}/viewpoints"), 409)
        self.assertProblem(self.client.get(f"/v1/sessions/{sid}/mesh"), 409)
        self.assertProblem(self.client.get(f"/v1/sessions/{sid}/occupancy"), 409)
        polygon = self.client.get(f"/v1/sessions/{sid}/polygon").json()
        self.assertEqual(polygon["geometry"]["coordinates"], [])
        trajectory = self.client.get(f"/v1/sessions/{sid}/trajectory").json()
        self.assertEqual(trajectory["poses"], [])
        self.client.delete(f"/v1/sessions/{sid}")


if __name__ == "__main__":
    unittest.main()
