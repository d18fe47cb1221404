"""Sessions: create with a config, read, list, delete, and every way a config is refused;
the daemon's own routes and command line."""

import json
import subprocess
import unittest

import yaml

from sceamd_harness import CONTRACT, SCEAMD, DaemonTestCase


def key_tree(value):
    """The nested key structure of a JSON object (leaves None)."""
    if isinstance(value, dict):
        return {k: key_tree(v) for k, v in value.items()}
    return None


def schema_key_tree(schema):
    """The same structure from a contract schema's `properties` (refs resolved)."""
    schema = CONTRACT.resolve(schema)
    if "properties" not in schema:
        return None
    return {k: schema_key_tree(v) for k, v in schema["properties"].items() if k != "preset"}


class SessionApiTest(DaemonTestCase):
    daemon_args = ("--max-sessions", "6")

    def test_empty_body_creates_a_session_with_the_complete_default_config(self):
        response = self.client.post("/v1/sessions")
        self.assertEqual(response.status, 201)
        session = response.json()
        self.assertEqual(response.header("Location"), f"/v1/sessions/{session['id']}")
        self.assertEqual(session["status"], "empty")
        self.assertEqual(session["revision"], 0)
        self.assertIsNone(session["pose"])
        defaults = json.loads(subprocess.run([SCEAMD, "--print-config"], check=True,
                                             capture_output=True).stdout)["session_defaults"]
        self.assertEqual(session["config"], defaults)
        self.client.delete(f"/v1/sessions/{session['id']}")

    def test_every_config_key_is_in_the_contract_and_back(self):
        session = self.client.post("/v1/sessions").json()
        expected = schema_key_tree({"$ref": "#/components/schemas/SessionConfig"})
        self.assertEqual(key_tree(session["config"]), expected)
        self.client.delete(f"/v1/sessions/{session['id']}")

    def test_config_round_trips(self):
        config = {"viewpoints": {"gp": {"length_scale_m": 1.5, "kernel": "rbf"},
                                 "mesh": {"compute_variance": True}},
                  "mapping": {"sensor_offset": {"x": 0.2, "y": 0.0, "theta": 0.1},
                              "grid": {"resolution_m": 0.1, "no_return_clear_m": 5.0,
                                       "region": {"min": [-5, -5], "max": [5, 5]}},
                              "polygon": {"max_range_m": 8.0}},
                  "exploration": {"frontier": {"reopened_radius_m": 0.0},
                                  "goals": {"paths": {"squeeze_radius_m": 0.2}}}}
        sid = self.client.create_session(config, name="round trip")
        echoed = self.client.get(f"/v1/sessions/{sid}").json()
        self.assertEqual(echoed["name"], "round trip")
        self.assertEqual(echoed["config"]["viewpoints"]["gp"]["length_scale_m"], 1.5)
        self.assertEqual(echoed["config"]["viewpoints"]["gp"]["kernel"], "rbf")
        self.assertEqual(echoed["config"]["mapping"]["grid"]["region"],
                         {"min": [-5, -5], "max": [5, 5]})
        self.assertEqual(echoed["config"]["mapping"]["grid"]["no_return_clear_m"], 5.0)
        self.assertEqual(echoed["config"]["exploration"]["frontier"]["reopened_radius_m"], 0.0)
        self.assertEqual(echoed["config"]["exploration"]["goals"]["paths"]["squeeze_radius_m"], 0.2)
        defaults = self.client.post("/v1/sessions").json()
        self.assertEqual(defaults["config"]["mapping"]["grid"]["no_return_clear_m"], 0.0)  # off
        self.assertEqual(
            defaults["config"]["exploration"]["completion"]["frontier"]["reopened_radius_m"], 1.0)
        self.assertIsNone(defaults["config"]["mapping"]["polygon"]["max_range_m"])  # no limit
        self.assertEqual(defaults["config"]["exploration"]["goals"]["paths"]["squeeze_radius_m"], 0.0)
        self.client.delete(f"/v1/sessions/{defaults['id']}")
        # The complete config is itself a valid request, and means the same.
        again = self.client.create_session(echoed["config"])
        self.assertEqual(self.client.get(f"/v1/sessions/{again}").json()["config"],
                         echoed["config"])
        for session in (sid, again):
            self.client.delete(f"/v1/sessions/{session}")

    def test_method_preset_then_overrides(self):
        sid = self.client.create_session(
            {"viewpoints": {"preset": "method", "mesh": {"size": 50}}})
        viewpoints = self.client.get(f"/v1/sessions/{sid}").json()["config"]["viewpoints"]
        self.assertEqual(viewpoints["peaks"]["rule"], "local_maximum")
        self.assertEqual(viewpoints["sampling"]["samples_per_m2"], 0.0)
        self.assertEqual(viewpoints["mesh"]["size"], 50)
        self.client.delete(f"/v1/sessions/{sid}")

    def test_unknown_config_keys_are_a_400_naming_the_key(self):
        cases = [({"config": {"colour": 1}}, "config.colour"),
                 ({"config": {"viewpoints": {"gp": {"lengthscale": 2}}}},
                  "config.viewpoints.gp.lengthscale"),
                 ({"config": {"mapping": {"matcher": {"icp": {"iterations": 3}}}}},
                  "config.mapping.matcher.icp.iterations"),
                 ({"nmae": "typo"}, "nmae")]
        for body, field in cases:
            with self.subTest(field=field):
                self.assertProblem(self.client.post("/v1/sessions", body), 400, field)

    def test_config_values_of_the_wrong_type_are_a_400(self):
        cases = [({"config": {"viewpoints": {"gp": {"length_scale_m": "2"}}}},
                  "config.viewpoints.gp.length_scale_m"),
                 ({"config": {"viewpoints": {"mesh": {"size": 10.5}}}},
                  "config.viewpoints.mesh.size"),
                 ({"config": {"mapping": {"use_scan_matching": 1}}},
                  "config.mapping.use_scan_matching"),
                 ({"config": {"viewpoints": {"sampling": {"seed": -1}}}},
                  "config.viewpoints.sampling.seed"),
                 ({"config": {"viewpoints": []}}, "config.viewpoints"),
                 ({"config": {"viewpoints": {"gp": None}}}, "config.viewpoints.gp"),
                 ({"name": 7}, "name")]
        for body, field in cases:
            with self.subTest(field=field):
                self.assertProblem(self.client.post("/v1/sessions", body), 400, field)

    def test_config_values_out_of_range_are_a_422(self):
        cases = [({"viewpoints": {"gp": {"length_scale_m": 0}}}, "config.viewpoints.gp.length_scale_m"),
                 ({"viewpoints": {"mesh": {"size": 100000}}}, "config.viewpoints.mesh.size"),
                 ({"viewpoints": {"gp": {"kernel": "cubic"}}}, "config.viewpoints.gp.kernel"),
                 ({"viewpoints": {"preset": "fast"}}, "config.viewpoints.preset"),
                 ({"viewpoints": {"sampling": {"min_samples": 900, "max_samples": 100}}},
                  "config.viewpoints.sampling.min_samples"),
                 ({"mapping": {"grid": {"free_threshold": 0.9}}}, "config.mapping.grid.free_threshold"),
                 ({"mapping": {"grid": {"region": {"min": [1, 1], "max": [0, 5]}}}},
                  "config.mapping.grid.region.max"),
                 ({"mapping": {"grid": {"max_cells": 99999999}}}, "config.mapping.grid.max_cells"),
                 ({"mapping": {"sensor_offset": {"x": 50}}}, "config.mapping.sensor_offset.x")]
        for config, field in cases:
            with self.subTest(field=field):
                self.assertProblem(self.client.post("/v1/sessions", {"config": config}), 422, field)
        self.assertProblem(self.client.post("/v1/sessions", {"name": "x" * 201}), 422, "name")

    def test_malformed_bodies(self):
        self.assertProblem(self.client.post("/v1/sessions", "{not json",
                                            content_type="application/json"), 400, "body")
        self.assertProblem(self.client.post("/v1/sessions", "[1, 2]",
                                            content_type="application/json"), 400)
        self.assertProblem(self.client.post("/v1/sessions", "name=a",
                                            content_type="application/x-www-form-urlencoded"),
                           415, "Content-Type")
        deep = "[" * 5000 + "]" * 5000
        self.assertProblem(self.client.post("/v1/sessions", deep,
                                            content_type="application/json"), 400, "body")

    def test_get_list_and_delete(self):
        sid = self.client.create_session(name="listed")
        listed = self.client.get("/v1/sessions").json()["sessions"]
        self.assertIn(sid, [s["id"] for s in listed])
        self.assertEqual(self.client.get(f"/v1/sessions/{sid}").json()["name"], "listed")
        self.assertEqual(self.client.delete(f"/v1/sessions/{sid}").status, 204)
        self.assertProblem(self.client.get(f"/v1/sessions/{sid}"), 404)
        self.assertProblem(self.client.delete(f"/v1/sessions/{sid}"), 404)
        self.assertNotIn(sid, [s["id"] for s in self.client.get("/v1/sessions").json()["sessions"]])

    def test_unknown_sessions_are_a_404_on_every_route(self):
        for method, suffix in [("GET", ""), ("DELETE", ""), ("POST", "/scans"),
                               ("PUT", "/floorplan"), ("GET", "/polygon"), ("GET", "/occupancy"),
                               ("GET", "/trajectory"), ("GET", "/viewpoints"), ("GET", "/mesh")]:
            with self.subTest(route=method + " " + suffix):
                body = {"angle_min": 0} if method in ("POST", "PUT") else None
                response = self.client.request(method, f"/v1/sessions/nosuchsession{suffix}", body)
                self.assertProblem(response, 404)

    def test_session_limit_is_a_409(self):
        existing = len(self.client.get("/v1/sessions").json()["sessions"])
        created = [self.client.create_session() for _ in range(6 - existing)]
        self.assertProblem(self.client.post("/v1/sessions"), 409)
        self.client.delete(f"/v1/sessions/{created[0]}")
        created[0] = self.client.create_session()
        for sid in created:
            self.client.delete(f"/v1/sessions/{sid}")


class DaemonRoutesTest(DaemonTestCase):
    def test_health(self):
        self.assertEqual(self.client.get("/healthz").json()["status"], "ok")

    def test_openapi_is_served_as_the_contract(self):
        response = self.client.get("/v1/openapi.yaml")
        self.assertEqual(response.body.decode(), CONTRACT.text)
        self.assertEqual(yaml.safe_load(response.body)["openapi"], "3.1.0")

    def test_web_page(self):
        response = self.client.get("/")
        self.assertEqual(response.status, 200)
        self.assertIn(b"<html", response.body)

    def test_unknown_routes_and_methods_are_problems(self):
        self.assertProblem(self.client.get("/v2/nothing"), 404)
        self.assertProblem(self.client.post("/v2/nothing", {"a": 1}), 404)
        response = self.client.request("PATCH", "/v1/sessions", {"a": 1})
        self.assertProblem(response, 405)
        self.assertIn("POST", response.header("Allow"))
        self.assertProblem(self.client.put("/v1/sessions", {"a": 1}), 405)
        self.assertProblem(self.client.get("/v1/sessions/bad*id"), 404)

    def test_query_parameters_are_checked(self):
        sid = self.client.create_session()
        self.assertProblem(self.client.get(f"/v1/sessions/{sid}/occupancy?format=tiff"), 400, "format")
        self.assertProblem(self.client.get(f"/v1/sessions/{sid}/mesh?layer=frontier"), 400, "layer")
        self.assertProblem(self.client.get(f"/v1/sessions/{sid}/mesh?format=csv"), 400, "format")

    def test_metrics(self):
        self.client.get("/healthz")
        text = self.client.get("/metrics").body.decode()
        self.assertIn('sceam_http_requests_total{method="GET",route="/healthz",status="200"}', text)
        self.assertIn('sceam_http_request_duration_seconds_bucket{method="GET",route="/healthz",le="0.005"}', text)
        self.assertIn("sceam_sessions ", text)
        self.assertIn("sceam_scans_ingested_total ", text)
        for line in text.splitlines():
            if line and not line.startswith("#"):
                name_and_labels, value = line.rsplit(" ", 1)
                float(value)


class CommandLineTest(unittest.TestCase):
    def test_help_explains_every_flag(self):
        text = subprocess.run([SCEAMD, "--help"], check=True, capture_output=True).stdout.decode()
        for flag in ("--bind", "--port", "--data-dir", "--token", "--threads", "--max-body-mb",
                     "--max-sessions", "--print-config", "--log-format", "SCEAM_TOKEN"):
            self.assertIn(flag, text)

    def test_print_config(self):
        printed = json.loads(subprocess.run([SCEAMD, "--print-config", "--port", "9999"],
                                            check=True, capture_output=True).stdout)
        self.assertEqual(printed["daemon"]["port"], 9999)
        self.assertEqual(printed["daemon"]["bind"], "127.0.0.1")
        CONTRACT.validate_schema("#/components/schemas/SessionConfig", printed["session_defaults"])

    def test_token_is_redacted(self):
        printed = subprocess.run([SCEAMD, "--print-config", "--token", "s3cret"], check=True,
                                 capture_output=True).stdout.decode()
        self.assertNotIn("s3cret", printed)

    def test_bad_flags_fail(self):
        self.assertNotEqual(subprocess.run([SCEAMD, "--threads", "0"], capture_output=True).returncode, 0)
        self.assertNotEqual(subprocess.run([SCEAMD, "--log-format", "xml"], capture_output=True).returncode, 0)


if __name__ == "__main__":
    unittest.main()
