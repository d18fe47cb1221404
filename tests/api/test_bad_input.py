"""Bad input against the live daemon, one test per case: malformed JSON, wrong types,
numbers JSON cannot hold or the daemon must not take, empty and enormous arrays,
mismatched lengths, self-intersecting and degenerate plans, unknown ids, wrong content
types; then oversized bodies, slow clients and a delete racing a scan stream. Every case
must give a 4xx problem+json naming the field, leave the sessions as they were, and find
the daemon alive afterwards."""

import base64
import json
import socket
import threading
import unittest

from sceamd_harness import DaemonTestCase, cached_stream, multipart

SCANS = cached_stream(6)
GOOD = SCANS[5]
BEAMS = len(GOOD["ranges"])
SQUARE = [[0, 0], [4, 0], [4, 4], [0, 4]]


def scan(**changes):
    """The good scan (seq 1000, above any the session holds) with fields changed; a value
    of `DROP` removes the key."""
    body = dict(GOOD, seq=1000)
    for key, value in changes.items():
        if value is DROP:
            body.pop(key, None)
        else:
            body[key] = value
    return body


DROP = object()


def pgm(width=20, height=20):
    """A room: occupied border, free inside (map_server's trinary reading)."""
    pixels = bytearray()
    for row in range(height):
        for col in range(width):
            wall = row in (0, height - 1) or col in (0, width - 1)
            pixels.append(0 if wall else 254)
    return b"P5\n%d %d\n255\n" % (width, height) + bytes(pixels)


def raster(**changes):
    body = {"image_base64": base64.b64encode(pgm()).decode(), "resolution": 0.05,
            "origin": [0.0, 0.0, 0.0]}
    body.update(changes)
    return body


def b64(data):
    return base64.b64encode(data).decode()


# (name, method, path, body, content type or None for JSON bodies, status, field).
# "{sid}" is a session holding five scans (seqs 0-3 and 10), "{plan_sid}" one holding a floor plan.
CASES = []


def case(name, method, path, body, status, field, content_type=None):
    CASES.append((name, method, path, body, content_type, status, field))


# -- POST /v1/sessions: malformed JSON -------------------------------------------------
for name, text in [
        ("open_brace", "{"), ("close_brace", "}"), ("open_bracket", "["),
        ("missing_value", '{"name": }'), ("trailing_comma", '{"name": "a",}'),
        ("single_quotes", "{'name': 'a'}"), ("trailing_garbage", '{"name": "a"} x'),
        ("bare_nan", "NaN"), ("bare_infinity", "Infinity"),
        ("nan_value", '{"name": NaN}'),
        ("infinity_in_config", '{"config": {"viewpoints": {"gp": {"length_scale_m": Infinity}}}}'),
        ("minus_infinity_in_config", '{"config": {"mapping": {"grid": {"resolution_m": -Infinity}}}}'),
        ("overflowing_number", '{"name": 1e400}'),
        ("overflowing_config_number", '{"config": {"viewpoints": {"gp": {"length_scale_m": 1e400}}}}'),
        ("lone_surrogate", '{"name": "\\ud800"}'), ("control_character", '{"name": "a\x01b"}'),
        ("comment", '/* hi */ {"name": "a"}'), ("unquoted_key", '{name: "a"}'),
        ("deep_nesting", "[" * 5000 + "]" * 5000), ("only_whitespace", "   "),
]:
    case(f"create_{name}", "POST", "/v1/sessions", text, 400, "body", "application/json")
case("create_invalid_utf8", "POST", "/v1/sessions", b'{"name": "\xff\xfe"}', 400, "body",
     "application/json")
case("create_not_an_object", "POST", "/v1/sessions", "[1, 2]", 400, "body", "application/json")

# -- POST /v1/sessions: wrong types and unknown keys -----------------------------------
for name, body, field in [
        ("name_number", {"name": 7}, "name"), ("name_array", {"name": []}, "name"),
        ("name_object", {"name": {}}, "name"), ("name_bool", {"name": True}, "name"),
        ("config_string", {"config": "fast"}, "config"), ("config_array", {"config": []}, "config"),
        ("gp_string", {"config": {"viewpoints": {"gp": {"length_scale_m": "2"}}}},
         "config.viewpoints.gp.length_scale_m"),
        ("gp_bool", {"config": {"viewpoints": {"gp": {"length_scale_m": True}}}},
         "config.viewpoints.gp.length_scale_m"),
        ("gp_array", {"config": {"viewpoints": {"gp": {"length_scale_m": [2]}}}},
         "config.viewpoints.gp.length_scale_m"),
        ("mesh_size_fraction", {"config": {"viewpoints": {"mesh": {"size": 10.5}}}},
         "config.viewpoints.mesh.size"),
        ("mesh_size_string", {"config": {"viewpoints": {"mesh": {"size": "10"}}}},
         "config.viewpoints.mesh.size"),
        ("mesh_size_huge_float", {"config": {"viewpoints": {"mesh": {"size": 1e20}}}},
         "config.viewpoints.mesh.size"),
        ("seed_negative", {"config": {"viewpoints": {"sampling": {"seed": -1}}}},
         "config.viewpoints.sampling.seed"),
        ("seed_beyond_uint64", {"config": {"viewpoints": {"sampling": {"seed": 2 ** 64}}}},
         "config.viewpoints.sampling.seed"),
        ("scan_matching_int", {"config": {"mapping": {"use_scan_matching": 1}}},
         "config.mapping.use_scan_matching"),
        ("scan_matching_string", {"config": {"mapping": {"use_scan_matching": "true"}}},
         "config.mapping.use_scan_matching"),
        ("max_cells_float", {"config": {"mapping": {"grid": {"max_cells": 1e30}}}},
         "config.mapping.grid.max_cells"),
        ("region_string", {"config": {"mapping": {"grid": {"region": "all"}}}},
         "config.mapping.grid.region"),
        ("strategy_number", {"config": {"exploration": {"strategy": 5}}},
         "config.exploration.strategy"),
        ("viewpoints_null_child", {"config": {"viewpoints": {"gp": None}}}, "config.viewpoints.gp"),
        ("unknown_config_key", {"config": {"colour": 1}}, "config.colour"),
        ("unknown_nested_key", {"config": {"mapping": {"grid": {"colour": 1}}}},
         "config.mapping.grid.colour"),
        ("unknown_top_key", {"nmae": "typo"}, "nmae"),
]:
    case(f"create_{name}", "POST", "/v1/sessions", body, 400, field)

# -- POST /v1/sessions: values out of range --------------------------------------------
for name, config, field in [
        ("length_scale_zero", {"viewpoints": {"gp": {"length_scale_m": 0}}}, "viewpoints.gp.length_scale_m"),
        ("length_scale_negative", {"viewpoints": {"gp": {"length_scale_m": -1}}},
         "viewpoints.gp.length_scale_m"),
        ("length_scale_huge", {"viewpoints": {"gp": {"length_scale_m": 1e308}}},
         "viewpoints.gp.length_scale_m"),
        ("resolution_tiny", {"mapping": {"grid": {"resolution_m": 1e-300}}}, "mapping.grid.resolution_m"),
        ("resolution_zero", {"mapping": {"grid": {"resolution_m": 0}}}, "mapping.grid.resolution_m"),
        ("resolution_huge", {"mapping": {"grid": {"resolution_m": 1e300}}}, "mapping.grid.resolution_m"),
        ("mesh_size_huge", {"viewpoints": {"mesh": {"size": 100000}}}, "viewpoints.mesh.size"),
        ("mesh_size_zero", {"viewpoints": {"mesh": {"size": 0}}}, "viewpoints.mesh.size"),
        ("kernel_unknown", {"viewpoints": {"gp": {"kernel": "cubic"}}}, "viewpoints.gp.kernel"),
        ("strategy_unknown", {"exploration": {"strategy": "greedy"}}, "exploration.strategy"),
        ("samples_inverted", {"viewpoints": {"sampling": {"min_samples": 900, "max_samples": 100}}},
         "viewpoints.sampling.min_samples"),
        ("thresholds_inverted", {"mapping": {"grid": {"free_threshold": 0.9}}},
         "mapping.grid.free_threshold"),
        ("region_inverted", {"mapping": {"grid": {"region": {"min": [1, 1], "max": [0, 5]}}}},
         "mapping.grid.region.max"),
        ("no_return_clear_negative", {"mapping": {"grid": {"no_return_clear_m": -1}}},
         "mapping.grid.no_return_clear_m"),
        ("reopened_radius_negative", {"exploration": {"frontier": {"reopened_radius_m": -1}}},
         "exploration.frontier.reopened_radius_m"),
        ("squeeze_radius_negative", {"exploration": {"goals": {"paths": {"squeeze_radius_m": -1}}}},
         "exploration.goals.paths.squeeze_radius_m"),
        ("max_cells_above_daemon", {"mapping": {"grid": {"max_cells": 99999999}}},
         "mapping.grid.max_cells"),
        ("sensor_offset_far", {"mapping": {"sensor_offset": {"x": 50}}}, "mapping.sensor_offset.x"),
]:
    case(f"create_{name}", "POST", "/v1/sessions", {"config": config}, 422, f"config.{field}")
case("create_name_too_long", "POST", "/v1/sessions", {"name": "x" * 201}, 422, "name")
for name, content_type in [("text", "text/plain"), ("form", "application/x-www-form-urlencoded"),
                           ("xml", "application/xml")]:
    case(f"create_content_type_{name}", "POST", "/v1/sessions", '{"name": "a"}', 415,
         "Content-Type", content_type)

# -- POST .../scans --------------------------------------------------------------------
SCANS_PATH = "/v1/sessions/{sid}/scans"
for name, text in [
        ("truncated", json.dumps(scan())[:-10]), ("nan_range_max", json.dumps(scan(range_max=float("nan")))),
        ("infinite_range", json.dumps(scan(ranges=[float("inf")] * BEAMS))),
        ("minus_infinite_pose", json.dumps(scan(pose={"x": float("-inf"), "y": 0, "theta": 0}))),
        ("overflowing_range", json.dumps(scan(range_max=12345.0)).replace("12345.0", "1e999")),
        ("overflowing_angle", json.dumps(scan()).replace('"angle_min": ', '"angle_min": -1e999, "x": ')),
        ("empty_object_text", ""), ("array_open", "["), ("scans_open", '{"scans": ['),
        ("a_string", '"scan"'), ("a_number", "5"), ("null", "null"),
]:
    case(f"scan_malformed_{name}", "POST", SCANS_PATH, text, 400, "body", "application/json")
for name, body, field in [
        ("angle_min_string", scan(angle_min="0"), "angle_min"),
        ("angle_min_bool", scan(angle_min=True), "angle_min"),
        ("angle_min_missing", scan(angle_min=DROP), "angle_min"),
        ("angle_min_null", scan(angle_min=None), "angle_min"),
        ("angle_increment_array", scan(angle_increment=[0.01]), "angle_increment"),
        ("range_min_object", scan(range_min={}), "range_min"),
        ("range_max_string", scan(range_max="far"), "range_max"),
        ("ranges_string", scan(ranges="1,2,3"), "ranges"),
        ("ranges_object", scan(ranges={"0": 1.0}), "ranges"),
        ("ranges_missing", scan(ranges=DROP), "ranges"),
        ("range_bool", scan(ranges=[True] + GOOD["ranges"][1:]), "ranges[0]"),
        ("range_string", scan(ranges=GOOD["ranges"][:7] + ["1.0"] + GOOD["ranges"][8:]), "ranges[7]"),
        ("range_nested", scan(ranges=GOOD["ranges"][:-1] + [[1.0]]), f"ranges[{BEAMS - 1}]"),
        ("intensities_string", scan(intensities="bright"), "intensities"),
        ("intensity_null", scan(intensities=[None] * BEAMS), "intensities[0]"),
        ("pose_array", scan(pose=[1, 2, 3]), "pose"),
        ("pose_string", scan(pose="here"), "pose"),
        ("pose_missing", scan(pose=DROP), "pose"),
        ("pose_x_string", scan(pose={"x": "1", "y": 0, "theta": 0}), "pose.x"),
        ("pose_theta_missing", scan(pose={"x": 1, "y": 2}), "pose.theta"),
        ("pose_theta_null", scan(pose={"x": 1, "y": 2, "theta": None}), "pose.theta"),
        ("pose_extra_key", scan(pose={"x": 1, "y": 2, "theta": 0, "z": 0}), "pose.z"),
        ("seq_negative", scan(seq=-3), "seq"),
        ("seq_fraction", scan(seq=1.5), "seq"),
        ("seq_string", scan(seq="1001"), "seq"),
        ("seq_beyond_uint64", scan(seq=2 ** 64), "seq"),
        ("stamp_string", scan(stamp="now"), "stamp"),
        ("unknown_key", scan(header={"frame_id": "laser"}), "header"),
        ("scans_number", {"scans": 5}, "scans"),
        ("scans_object", {"scans": {}}, "scans"),
        ("scans_null", {"scans": None}, "scans"),
        ("scans_element_number", {"scans": [5]}, "scans[0]"),
        ("scans_element_array", {"scans": [[]]}, "scans[0]"),
        ("scans_extra_key", {"scans": [scan()], "extra": 1}, "extra"),
        ("body_array", [scan()], "body"),
        ("batch_third_bad", {"scans": [scan(seq=1000), scan(seq=1001), scan(seq=1002, angle_min="x")]},
         "scans[2].angle_min"),
]:
    case(f"scan_type_{name}", "POST", SCANS_PATH, body, 400, field)
for name, body, field in [
        ("angle_increment_zero", scan(angle_increment=0.0), "angle_increment"),
        ("angle_increment_negative", scan(angle_increment=-0.01), "angle_increment"),
        ("angle_increment_huge", scan(angle_increment=1e308), "angle_increment"),
        ("angle_increment_full_turn_span", scan(angle_increment=0.1, angle_max=DROP), "angle_increment"),
        ("angle_min_huge", scan(angle_min=1e308), "angle_min"),
        ("angle_min_many_turns", scan(angle_min=-100.0), "angle_min"),
        ("angle_max_mismatch", scan(angle_max=GOOD["angle_min"] + 0.5), "ranges"),
        ("angle_max_huge", scan(angle_max=1e308), "ranges"),
        ("range_max_above_limit", scan(range_max=150.0), "range_max"),
        ("range_max_huge", scan(range_max=1e308), "range_max"),
        ("range_max_below_min", scan(range_min=10.0, range_max=5.0), "range_max"),
        ("range_min_negative", scan(range_min=-1.0), "range_min"),
        ("ranges_empty", scan(ranges=[]), "ranges"),
        ("ranges_too_many", scan(ranges=[1.0] * 10001, angle_increment=0.0001), "ranges"),
        ("ranges_enormous", scan(ranges=[1.0] * 200000, angle_increment=1e-6), "ranges"),
        ("intensities_short", scan(intensities=[1.0] * 3), "intensities"),
        ("intensities_long", scan(intensities=[1.0] * (BEAMS + 1)), "intensities"),
        ("intensities_empty_but_ranges_not", scan(intensities=[1.0]), "intensities"),
        ("pose_far", scan(pose={"x": 20000.0, "y": 0.0, "theta": 0.0}), "pose"),
        ("pose_huge", scan(pose={"x": 1e308, "y": 1e308, "theta": 0.0}), "pose"),
        ("pose_theta_huge", scan(pose={"x": 1.0, "y": 1.0, "theta": 1e308}), "pose.theta"),
        ("scans_empty", {"scans": []}, "scans"),
        ("scans_too_many", {"scans": [scan(seq=2000 + k) for k in range(1001)]}, "scans"),
        ("batch_third_out_of_range", {"scans": [scan(seq=1000), scan(seq=1001), scan(seq=1002, range_min=-1.0)]},
         "scans[2].range_min"),
]:
    case(f"scan_value_{name}", "POST", SCANS_PATH, body, 422, field)
case("scan_seq_backwards", "POST", SCANS_PATH, scan(seq=5), 409, "seq")
case("scan_seq_repeated_in_batch", "POST", SCANS_PATH, {"scans": [scan(seq=1000), scan(seq=1000)]}, 409,
     "scans[1].seq")
case("scan_seq_backwards_in_batch", "POST", SCANS_PATH, {"scans": [scan(seq=1001), scan(seq=1000)]}, 409,
     "scans[1].seq")
for name, content_type in [("none", ""), ("text", "text/plain"), ("xml", "application/xml"),
                           ("form", "application/x-www-form-urlencoded"),
                           ("octets", "application/octet-stream"), ("ndjson", "application/x-ndjson")]:
    case(f"scan_content_type_{name}", "POST", SCANS_PATH, json.dumps(scan()), 415, "Content-Type",
         content_type)

# -- PUT .../floorplan -----------------------------------------------------------------
PLAN_PATH = "/v1/sessions/{plan_sid}/floorplan"
for name, body, field in [
        ("bow_tie", {"outer": [[0, 0], [4, 4], [4, 0], [0, 4]], "holes": []}, "outer"),
        ("two_points", {"outer": [[0, 0], [1, 0]], "holes": []}, "outer"),
        ("collinear", {"outer": [[0, 0], [1, 0], [2, 0]], "holes": []}, "outer"),
        ("one_point_repeated", {"outer": [[0, 0]] * 4, "holes": []}, "outer"),
        ("spike", {"outer": [[0, 0], [4, 0], [4, 4], [2, 4], [2, 8], [2, 4], [0, 4]], "holes": []}, "outer"),
        ("figure_eight", {"outer": [[0, 0], [2, 2], [4, 0], [4, 4], [2, 2], [0, 4]], "holes": []}, "outer"),
        ("hole_bow_tie", {"outer": SQUARE, "holes": [[[1, 1], [2, 2], [2, 1], [1, 2]]]}, "holes[0]"),
        ("hole_outside", {"outer": SQUARE, "holes": [[[10, 10], [11, 10], [11, 11]]]}, "holes[0]"),
        ("hole_crossing_outer", {"outer": SQUARE, "holes": [[[3, 1], [6, 1], [6, 2], [3, 2]]]}, "holes[0]"),
        ("hole_covers_all", {"outer": SQUARE, "holes": [SQUARE]}, "outer"),
        ("hole_degenerate", {"outer": SQUARE, "holes": [[[1, 1], [2, 1]]]}, "holes[0]"),
        ("coordinates_huge", {"outer": [[0, 0], [1e308, 0], [1e308, 1e308], [0, 1e308]], "holes": []},
         "outer"),
        ("coordinates_far", {"outer": [[0, 0], [1e6, 0], [1e6, 1e6], [0, 1e6]], "holes": []}, "outer"),
        ("hole_far", {"outer": SQUARE, "holes": [[[1, 1], [2e4, 1], [2e4, 1.0001]]]}, "holes[0]"),
        ("point_strings", {"outer": [["a", "b"], [1, 0], [1, 1]], "holes": []}, "outer[0]"),
        ("point_one_number", {"outer": [[0], [4], [4]], "holes": []}, "outer[0]"),
        ("point_null", {"outer": [None, [4, 0], [4, 4]], "holes": []}, "outer[0]"),
        ("outer_string", {"outer": "nope"}, "outer"),
        ("holes_string", {"outer": SQUARE, "holes": "x"}, "holes"),
        ("outer_enormous", {"outer": [[k * 0.001, (k % 2) * 0.001] for k in range(200000)], "holes": []},
         "outer"),
        ("geojson_line", {"type": "LineString", "coordinates": [[0, 0], [1, 1]]}, "type"),
        ("geojson_flat_coordinates", {"type": "Polygon", "coordinates": [0, 0]}, "coordinates[0]"),
        ("geojson_feature_without_geometry", {"type": "Feature", "properties": {}}, "geometry"),
        ("geojson_bow_tie", {"type": "Polygon", "coordinates": [[[0, 0], [4, 4], [4, 0], [0, 4], [0, 0]]]},
         "outer"),
        ("geojson_second_polygon_bad", {"type": "MultiPolygon", "coordinates": [
            [[[0, 0], [4, 0], [4, 4], [0, 4], [0, 0]]],
            [[[10, 10], [14, 14], [14, 10], [10, 14], [10, 10]]]]}, "polygons[1].outer"),
        ("houseexpo_verts_string", {"id": "x", "verts": "no"}, "verts"),
        ("empty_object", {}, "body"),
        ("array", [1, 2], "body"),
        ("raster_resolution_zero", raster(resolution=0), "resolution"),
        ("raster_resolution_negative", raster(resolution=-1), "resolution"),
        ("raster_resolution_huge", raster(resolution=1e308), "resolution"),
        ("raster_resolution_too_coarse", raster(resolution=1000.0), "resolution"),
        ("raster_origin_short", raster(origin=[0]), "origin"),
        ("raster_origin_far", raster(origin=[1e9, 0]), "origin"),
        ("raster_negate_two", raster(negate=2), "negate"),
        ("raster_free_thresh_above_one", raster(free_thresh=2), "free_thresh"),
        ("raster_occupied_thresh_negative", raster(occupied_thresh=-0.1), "occupied_thresh"),
        ("raster_mode_unknown", raster(mode="x"), "mode"),
        ("raster_not_an_image", raster(image_base64=b64(b"not an image")), "image"),
        ("raster_pgm_huge_header", raster(image_base64=b64(b"P5\n100000 100000\n255\n" + b"\0" * 100)),
         "image"),
        ("raster_pgm_truncated", raster(image_base64=b64(b"P5\n10 10\n255\n" + b"\0" * 10)), "image"),
        ("raster_pgm_maxval_zero", raster(image_base64=b64(b"P5\n2 2\n0\n" + b"\0" * 4)), "image"),
        ("raster_pgm_zero_width", raster(image_base64=b64(b"P5\n0 10\n255\n")), "image"),
        ("raster_png_truncated", raster(image_base64=b64(b"\x89PNG\r\n\x1a\n\0\0\0\rIHDR")), "image"),
        ("raster_all_occupied", raster(image_base64=b64(b"P5\n4 4\n255\n" + b"\0" * 16)), "image"),
]:
    case(f"plan_{name}", "PUT", PLAN_PATH, body, 422, field)
for name, body, field in [
        ("raster_base64_invalid", raster(image_base64="***"), "image_base64"),
        ("raster_base64_number", raster(image_base64=5), "image_base64"),
        ("raster_origin_missing", {"image_base64": "AAAA", "resolution": 0.05}, "origin"),
        ("raster_origin_strings", raster(origin=["a", 0]), "origin[0]"),
        ("raster_resolution_string", raster(resolution="fine"), "resolution"),
        ("raster_negate_string", raster(negate="yes"), "negate"),
        ("raster_mode_number", raster(mode=5), "mode"),
        ("raster_unknown_key", raster(colour=1), "colour"),
]:
    case(f"plan_{name}", "PUT", PLAN_PATH, body, 400, field)
for name, text in [("truncated", '{"outer": [[0, 0], [4, 0]'), ("nan", '{"outer": [[0, 0], [NaN, 0], [4, 4]]}'),
                   ("overflow", '{"outer": [[0, 0], [1e999, 0], [4, 4]]}')]:
    case(f"plan_malformed_{name}", "PUT", PLAN_PATH, text, 400, "body", "application/json")
YAML = b"image: m.pgm\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n"
for name, parts, status, field in [
        ("no_yaml", {"image": ("m.pgm", pgm())}, 400, "yaml"),
        ("no_image", {"yaml": ("m.yaml", YAML)}, 400, "image"),
        ("unknown_part", {"image": ("m.pgm", pgm()), "yaml": ("m.yaml", YAML), "extra": (None, b"1")}, 400,
         "extra"),
        ("yaml_without_resolution", {"image": ("m.pgm", pgm()), "yaml": ("m.yaml", b"image: m.pgm\norigin: [0, 0, 0]\n")},
         422, "yaml.resolution"),
        ("yaml_negative_resolution", {"image": ("m.pgm", pgm()),
                                      "yaml": ("m.yaml", YAML.replace(b"0.05", b"-0.05"))}, 422, "yaml.resolution"),
        ("yaml_coarse_resolution", {"image": ("m.pgm", pgm()),
                                    "yaml": ("m.yaml", YAML.replace(b"0.05", b"1000.0"))}, 422, "yaml.resolution"),
        ("image_not_an_image", {"image": ("m.pgm", b"GIF89a"), "yaml": ("m.yaml", YAML)}, 422, "image"),
]:
    body, content_type = multipart(parts)
    case(f"plan_multipart_{name}", "PUT", PLAN_PATH, body, status, field, content_type)
for name, content_type in [("none", ""), ("text", "text/plain"), ("xml", "application/xml")]:
    case(f"plan_content_type_{name}", "PUT", PLAN_PATH, json.dumps({"outer": SQUARE}), 415, "Content-Type",
         content_type)

# -- POST .../plan and .../goals/{goal_id}/result --------------------------------------
PLAN = "/v1/sessions/{sid}/plan"
GOAL = "/v1/sessions/{sid}/goals/1/result"
for name, path, body, status, field in [
        ("strategy_unknown", PLAN, {"strategy": "greedy"}, 422, "strategy"),
        ("strategy_number", PLAN, {"strategy": 5}, 400, "strategy"),
        ("pose_string", PLAN, {"pose": "here"}, 400, "pose"),
        ("pose_y_string", PLAN, {"pose": {"x": 1, "y": "a", "theta": 0}}, 400, "pose.y"),
        ("pose_theta_missing", PLAN, {"pose": {"x": 1, "y": 2}}, 400, "pose.theta"),
        ("pose_far", PLAN, {"pose": {"x": 1e9, "y": 0, "theta": 0}}, 422, "pose"),
        ("pose_theta_huge", PLAN, {"pose": {"x": 1, "y": 1, "theta": -1e300}}, 422, "pose.theta"),
        ("unknown_key", PLAN, {"colour": "red"}, 400, "colour"),
        ("body_array", PLAN, [], 400, "body"),
        ("goal_outcome_unknown", GOAL, {"outcome": "lost"}, 422, "outcome"),
        ("goal_outcome_number", GOAL, {"outcome": 5}, 400, "outcome"),
        ("goal_outcome_missing", GOAL, {}, 400, "outcome"),
        ("goal_failed_without_reason", GOAL, {"outcome": "failed"}, 422, "reason"),
        ("goal_position_short", GOAL, {"outcome": "reached", "position": [1]}, 400, "position"),
        ("goal_position_string", GOAL, {"outcome": "reached", "position": "here"}, 400, "position"),
        ("goal_unknown_key", GOAL, {"outcome": "reached", "extra": 1}, 400, "extra"),
        ("goal_id_letters", "/v1/sessions/{sid}/goals/abc/result", {"outcome": "reached"}, 400, "goal_id"),
        ("goal_id_huge", "/v1/sessions/{sid}/goals/%d/result" % 2 ** 70, {"outcome": "reached"}, 400,
         "goal_id"),
        ("goal_id_unknown", "/v1/sessions/{sid}/goals/424242/result", {"outcome": "reached"}, 404,
         "goal_id"),
]:
    case(f"decision_{name}", "POST", path, body, status, field)
for name, path, content_type in [("plan_text", PLAN, "text/plain"), ("goal_form", GOAL, "application/x-www-form-urlencoded")]:
    case(f"decision_content_type_{name}", "POST", path, "strategy=sceam", 415, "Content-Type", content_type)
case("decision_plan_malformed", "POST", PLAN, "[1,", 400, "body", "application/json")

# -- query parameters ------------------------------------------------------------------
SID = "/v1/sessions/{sid}"
for name, path, status, field in [
        ("occupancy_format", SID + "/occupancy?format=tiff", 400, "format"),
        ("mesh_layer", SID + "/mesh?layer=frontier", 400, "layer"),
        ("mesh_format", SID + "/mesh?format=csv", 400, "format"),
        ("viewpoints_strategy", SID + "/viewpoints?strategy=greedy", 400, "strategy"),
        ("events_after", SID + "/events?after=x", 400, "after"),
        ("render_width_small", SID + "/render/map.png?width=15", 422, "width"),
        ("render_width_word", SID + "/render/map.png?width=wide", 400, "width"),
        ("render_height_zero", SID + "/render/map.png?height=0", 422, "height"),
        ("render_mesh_height_huge", SID + "/render/mesh.png?height=4097", 422, "height"),
        ("render_mesh_elevation", SID + "/render/mesh.png?elevation=91", 422, "elevation"),
        ("render_mesh_azimuth", SID + "/render/mesh.png?azimuth=north", 400, "azimuth"),
        ("render_mesh_layer", SID + "/render/mesh.png?layer=heat", 400, "layer"),
]:
    case(f"query_{name}", "GET", path, None, status, field)

# -- unknown session ids ---------------------------------------------------------------
for method, suffix, body in [
        ("GET", "", None), ("DELETE", "", None), ("POST", "/scans", scan()),
        ("PUT", "/floorplan", {"outer": SQUARE}), ("POST", "/plan", None),
        ("POST", "/goals/1/result", {"outcome": "reached"}), ("GET", "/events", None),
        ("GET", "/export", None), ("GET", "/polygon", None), ("GET", "/occupancy", None),
        ("GET", "/trajectory", None), ("GET", "/viewpoints", None), ("GET", "/mesh", None),
        ("GET", "/render/mesh.png", None), ("GET", "/render/map.png", None)]:
    name = suffix.strip("/").replace("/", "_").replace(".", "_") or "session"
    case(f"unknown_id_{method.lower()}_{name}", method, "/v1/sessions/0123456789abcdef" + suffix, body, 404,
         "id")

# -- POST /v1/sessions/import ----------------------------------------------------------
IMPORT = "/v1/sessions/import"
NDJSON = "application/x-ndjson"
for name, text, status, field in [
        ("empty", "", 400, "body"), ("blank_lines", "\n\n", 400, "body"),
        ("malformed_line", "{not json", 400, "lines[0]"),
        ("overflowing_number", '{"type": "session", "version": 1e999}', 400, "lines[0]"),
        ("not_a_header", '{"type": "teleport"}', 422, "lines[0]"),
        ("header_array", "[1, 2]", 400, "lines[0]"),
]:
    case(f"import_{name}", "POST", IMPORT, text, status, field, NDJSON)
case("import_content_type_json", "POST", IMPORT, "{}", 415, "Content-Type", "application/json")


def state(client, sids):
    """What a refused request must not change: every session's detail and the list."""
    return {"list": sorted(s["id"] for s in client.get("/v1/sessions").json()["sessions"]),
            **{sid: client.get(f"/v1/sessions/{sid}").json() for sid in sids}}


class BadInputTest(DaemonTestCase):
    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        cls.sid = cls.client.create_session(name="scans")
        # seqs 0 to 3, then 10: 5 is behind the stream without being a retry.
        response = cls.client.post(f"/v1/sessions/{cls.sid}/scans",
                                   {"scans": SCANS[:4] + [dict(SCANS[4], seq=10)]})
        assert response.status == 200, response
        cls.plan_sid = cls.client.create_session(name="plan")
        response = cls.client.put(f"/v1/sessions/{cls.plan_sid}/floorplan", {"outer": SQUARE})
        assert response.status == 200, response
        cls.tried = 0

    def run_case(self, method, path, body, content_type, status, field):
        path = path.format(sid=self.sid, plan_sid=self.plan_sid)
        before = state(self.client, (self.sid, self.plan_sid))
        if isinstance(body, bytes) or isinstance(body, str):
            response = self.client.request(method, path, body, content_type=content_type)
        else:
            response = self.client.request(method, path, body)
        self.assertProblem(response, status, field)
        self.assertTrue(response.json()["detail"])
        self.assertEqual(state(self.client, (self.sid, self.plan_sid)), before)
        self.assertEqual(self.client.get("/healthz").status, 200)
        self.assertTrue(self.daemon.alive())


def _make_test(method, path, body, content_type, status, field):
    def test(self):
        self.run_case(method, path, body, content_type, status, field)
    return test


for _name, *_case in CASES:
    assert not hasattr(BadInputTest, f"test_{_name}"), _name
    setattr(BadInputTest, f"test_{_name}", _make_test(*_case))


class LimitsTest(DaemonTestCase):
    """Oversized bodies and the session cap, on a daemon with small limits."""

    daemon_args = ("--max-body-mb", "1", "--max-sessions", "2")

    def test_oversized_bodies_are_a_413(self):
        sid = self.client.create_session()
        big_scan = json.dumps(scan(ranges=[1.0] * 400000))  # ~2 MB, beyond the 1 MiB limit
        big_plan = json.dumps({"outer": [[k * 0.01, 0.0] for k in range(100000)]})
        big_image, multipart_type = multipart({"image": ("m.pgm", b"\0" * (2 << 20)),
                                               "yaml": ("m.yaml", YAML)})
        for method, path, body, content_type in [
                ("POST", "/v1/sessions", json.dumps({"name": "x" * (2 << 20)}), "application/json"),
                ("POST", f"/v1/sessions/{sid}/scans", big_scan, "application/json"),
                ("PUT", f"/v1/sessions/{sid}/floorplan", big_plan, "application/json"),
                ("PUT", f"/v1/sessions/{sid}/floorplan", big_image, multipart_type),
                ("POST", "/v1/sessions/import", "\n".join(['{"type": "x"}'] * 200000), NDJSON)]:
            with self.subTest(path=path, content_type=content_type):
                before = self.client.get(f"/v1/sessions/{sid}").json()
                self.assertProblem(self.client.request(method, path, body, content_type=content_type), 413)
                self.assertEqual(self.client.get(f"/v1/sessions/{sid}").json(), before)
        self.assertEqual(self.client.get("/healthz").status, 200)
        self.client.delete(f"/v1/sessions/{sid}")

    def test_sessions_beyond_the_cap_are_refused(self):
        sids = [self.client.create_session() for _ in range(2)]
        self.assertProblem(self.client.post("/v1/sessions", {}), 409)
        self.assertEqual(len(self.client.get("/v1/sessions").json()["sessions"]), 2)
        for sid in sids:
            self.client.delete(f"/v1/sessions/{sid}")


class HostileClientsTest(DaemonTestCase):
    """Clients that hold connections open or race each other; few workers so that a
    leaked one shows."""

    daemon_args = ("--threads", "4", "--max-streams", "0")

    def test_slow_clients_do_not_block_others(self):
        # Half-sent request lines and headers, and a body that never completes: each
        # holds a worker at most until the daemon's read timeout, and the pool (grown to
        # at least 8 workers) still answers.
        slow = []
        for partial in [b"GET /healthz HTTP/1.1\r\nHo",
                        b"POST /v1/sessions HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                        b"Content-Length: 1000\r\n\r\n{\"name\": ",
                        b"POST /v1/sessions HTTP/1.1\r\nHost: x\r\nTransfer-Encoding: chunked\r\n"
                        b"Content-Type: application/json\r\n\r\n5\r\n{\"nam",
                        b"G", b""]:
            connection = socket.create_connection(("127.0.0.1", self.daemon.port), timeout=30)
            if partial:
                connection.sendall(partial)
            slow.append(connection)
        sid = self.client.create_session()
        for _ in range(3):
            self.assertEqual(self.client.get("/healthz").status, 200)
        self.assertEqual(self.client.post(f"/v1/sessions/{sid}/scans", SCANS[0]).status, 200)
        for connection in slow:
            # The daemon gives up on each (a 4xx or a closed connection), never a 2xx.
            try:
                answer = connection.recv(4096)
            except (ConnectionResetError, socket.timeout):
                answer = b""
            connection.close()
            if answer:
                self.assertRegex(answer, rb"^HTTP/1\.1 4\d\d ")
        self.assertEqual(self.client.get(f"/v1/sessions/{sid}").json()["scan_count"], 1)
        self.client.delete(f"/v1/sessions/{sid}")

    def test_a_delete_racing_a_scan_stream(self):
        for trial in range(5):
            sid = self.client.create_session()
            self.assertEqual(self.client.post(f"/v1/sessions/{sid}/scans", SCANS[0]).status, 200)
            statuses = []
            go = threading.Event()

            def stream():
                go.wait()
                for k in range(1, 40):
                    response = self.client.post(f"/v1/sessions/{sid}/scans", dict(SCANS[k % 6], seq=k))
                    statuses.append(response.status)
                    if response.status == 404:
                        self.assertEqual(response.json().get("field"), "id")
                        return

            threads = [threading.Thread(target=stream) for _ in range(2)]
            for thread in threads:
                thread.start()
            go.set()
            self.assertEqual(self.client.delete(f"/v1/sessions/{sid}").status, 204)
            for thread in threads:
                thread.join()
            with self.subTest(trial=trial):
                self.assertTrue(set(statuses) <= {200, 404, 409}, statuses)
                self.assertProblem(self.client.get(f"/v1/sessions/{sid}"), 404, "id")
                self.assertNotIn(sid, [s["id"] for s in self.client.get("/v1/sessions").json()["sessions"]])
        self.assertEqual(self.client.get("/healthz").status, 200)


if __name__ == "__main__":
    unittest.main()
