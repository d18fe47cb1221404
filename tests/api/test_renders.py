"""PNG renders of a session (GET .../render/mesh.png and .../render/map.png): decoded with
PIL and checked pixel by pixel against what the session's own JSON says is there; cached
per revision with ETag and 304; bad query fields named in problem+json."""

import io
import math
import unittest

from PIL import Image

from sceamd_harness import DaemonTestCase, cached_stream

BACKGROUND = (247, 248, 252)
VIEWPOINT = (214, 25, 60)
TRAJECTORY = (242, 140, 12)
TRAJECTORY_NODE = (250, 205, 150)
ROOM = {"outer": [[0, 0], [10, 0], [10, 6], [0, 6]], "holes": []}


def decode(response):
    image = Image.open(io.BytesIO(response.body))
    image.load()
    return image.convert("RGB")


def near(a, b, tolerance):
    return max(abs(x - y) for x, y in zip(a, b)) <= tolerance


class RenderTest(DaemonTestCase):
    def floor_plan_session(self):
        sid = self.client.create_session(name="render room")
        response = self.client.put(f"/v1/sessions/{sid}/floorplan", ROOM)
        self.assertEqual(response.status, 200, response)
        return sid

    def scanned_session(self, count):
        sid = self.client.create_session(name="scanned room")
        response = self.client.post(f"/v1/sessions/{sid}/scans", {"scans": cached_stream(count)})
        self.assertEqual(response.status, 200, response)
        return sid

    def test_top_down_mesh_shows_the_mesh_and_a_marker_at_each_viewpoint(self):
        sid = self.floor_plan_session()
        response = self.client.get(
            f"/v1/sessions/{sid}/render/mesh.png?width=400&height=300&azimuth=-90&elevation=90")
        self.assertEqual(response.status, 200, response)
        self.assertEqual(response.media_type, "image/png")
        image = decode(response)
        self.assertEqual(image.size, (400, 300))
        for corner in [(0, 0), (399, 0), (0, 299), (399, 299)]:
            self.assertEqual(image.getpixel(corner), BACKGROUND)

        # The mesh's grid says where each map point lands: its box, widened by the view's
        # 6 % margin and to the picture's aspect, fills the picture.
        grid = self.client.get(f"/v1/sessions/{sid}/mesh?format=json").json()["grid"]
        (x0, y0), (x1, y1) = grid["min"], grid["max"]
        half_x, half_y = (x1 - x0) / 2 * 1.12, (y1 - y0) / 2 * 1.12
        if half_x / half_y < 400 / 300:
            half_x = half_y * 400 / 300
        else:
            half_y = half_x * 300 / 400
        def pixel(x, y):
            return (int((x - (x0 + x1) / 2) / half_x * 200 + 200),
                    int(150 - (y - (y0 + y1) / 2) / half_y * 150))

        viewpoints = self.client.get(f"/v1/sessions/{sid}/viewpoints").json()["viewpoints"]
        self.assertGreater(len(viewpoints), 0)
        for viewpoint in viewpoints:
            self.assertEqual(image.getpixel(pixel(viewpoint["x"], viewpoint["y"])), VIEWPOINT)
        # Interior points clear of the markers are mesh colours: neither background nor
        # grey, and viridis has more blue than red below its yellow end.
        for x, y in [(2.0, 1.5), (8.0, 1.5), (5.0, 1.0), (1.5, 3.0)]:
            colour = image.getpixel(pixel(x, y))
            self.assertNotEqual(colour, BACKGROUND, (x, y))
            self.assertFalse(near(colour, (colour[0],) * 3, 3), (x, y, colour))

    def test_same_request_same_picture_and_etag_then_304(self):
        sid = self.floor_plan_session()
        path = f"/v1/sessions/{sid}/render/mesh.png?width=256&height=192"
        first = self.client.get(path)
        second = self.client.get(path)
        self.assertEqual(first.status, 200, first)
        self.assertEqual(first.header("etag"), second.header("etag"))
        self.assertEqual(first.body, second.body)
        again = self.client.get(path, headers={"If-None-Match": first.header("etag")})
        self.assertEqual(again.status, 304)
        self.assertEqual(again.body, b"")
        other = self.client.get(path + "&azimuth=30")
        self.assertEqual(other.status, 200)
        self.assertNotEqual(other.header("etag"), first.header("etag"))
        self.assertNotEqual(decode(other).tobytes(), decode(first).tobytes())

    def test_every_layer_renders_after_scans(self):
        sid = self.scanned_session(40)
        for layer in ["visibility", "combined", "informative"]:
            with self.subTest(layer=layer):
                response = self.client.get(
                    f"/v1/sessions/{sid}/render/mesh.png?layer={layer}&width=200&height=150")
                if layer == "informative" and response.status == 409:
                    self.assertProblem(response, 409)  # a grid without uncertain cells
                    continue
                self.assertEqual(response.status, 200, response)
                image = decode(response)
                self.assertNotEqual(image.getpixel((100, 75)), BACKGROUND)

    def test_map_shows_the_driven_path_and_changes_with_new_scans(self):
        sid = self.scanned_session(30)
        response = self.client.get(f"/v1/sessions/{sid}/render/map.png?width=600&height=400")
        self.assertEqual(response.status, 200, response)
        image = decode(response)
        self.assertEqual(image.size, (600, 400))

        grid = self.client.get(f"/v1/sessions/{sid}/occupancy?format=json").json()["info"]
        ox, oy = grid["origin"]["position"]["x"], grid["origin"]["position"]["y"]
        width_m, height_m = grid["width"] * grid["resolution"], grid["height"] * grid["resolution"]
        scale = min((600 - 48) / width_m, (400 - 48) / height_m)
        def pixel(x, y):
            return (math.floor(300 + (x - ox - width_m / 2) * scale),
                    math.floor(200 - (y - oy - height_m / 2) * scale))

        poses = self.client.get(f"/v1/sessions/{sid}/trajectory").json()["poses"]
        on_path = sum(image.getpixel(pixel(p["x"], p["y"])) in (TRAJECTORY, TRAJECTORY_NODE)
                      for p in poses)
        # Goal discs, markers and the robot are drawn over a few of them.
        self.assertGreater(on_path, 0.7 * len(poses), f"{on_path} of {len(poses)}")
        colours = set(image.getdata())
        self.assertIn(BACKGROUND, colours)
        self.assertIn(VIEWPOINT, colours)
        self.assertIn((255, 255, 255), colours)  # free cells

        more = self.client.post(f"/v1/sessions/{sid}/scans",
                                {"scans": cached_stream(60)[30:]})
        self.assertEqual(more.status, 200, more)
        after = self.client.get(f"/v1/sessions/{sid}/render/map.png?width=600&height=400",
                                headers={"If-None-Match": response.header("etag")})
        self.assertEqual(after.status, 200)
        self.assertNotEqual(after.header("etag"), response.header("etag"))
        self.assertNotEqual(decode(after).tobytes(), image.tobytes())
        self.assertEqual(int(after.header("x-revision")),
                         self.client.get(f"/v1/sessions/{sid}").json()["revision"])

    def test_an_empty_session_has_a_map_but_no_mesh(self):
        sid = self.client.create_session()
        response = self.client.get(f"/v1/sessions/{sid}/render/map.png?width=64&height=64")
        self.assertEqual(response.status, 200, response)
        self.assertEqual(decode(response).getpixel((32, 16)), BACKGROUND)
        self.assertProblem(self.client.get(f"/v1/sessions/{sid}/render/mesh.png"), 409)

    def test_bad_query_fields_are_named(self):
        sid = self.floor_plan_session()
        mesh = f"/v1/sessions/{sid}/render/mesh.png"
        self.assertProblem(self.client.get(mesh + "?width=15"), 422, "width")
        self.assertProblem(self.client.get(mesh + "?height=4097"), 422, "height")
        self.assertProblem(self.client.get(mesh + "?width=wide"), 400, "width")
        self.assertProblem(self.client.get(mesh + "?elevation=91"), 422, "elevation")
        self.assertProblem(self.client.get(mesh + "?azimuth=north"), 400, "azimuth")
        self.assertProblem(self.client.get(mesh + "?layer=heat"), 400, "layer")
        self.assertProblem(self.client.get(f"/v1/sessions/{sid}/render/map.png?height=0"), 422,
                           "height")
        self.assertProblem(self.client.get("/v1/sessions/nosuch/render/map.png"), 404)

    def test_the_largest_size_renders(self):
        sid = self.floor_plan_session()
        response = self.client.get(f"/v1/sessions/{sid}/render/map.png?width=4096&height=4096")
        self.assertEqual(response.status, 200, response)
        self.assertEqual(decode(response).size, (4096, 4096))


if __name__ == "__main__":
    unittest.main()
