"""Decisions over REST: a whole exploration (scans -> plan -> goal results -> done), goal
ids stable across replans, the unvisited set and iSCEAM's mesh layers, the strategy's
memory surviving a restart, and every way a plan or a goal result is refused (with the
session left as it was)."""

import json
import os
import unittest

from sceamd_harness import (DaemonTestCase, Room, TeleportingRobot, cached_stream, loop_path,
                            scan_stream, SOURCE_DIR)

PILLAR_ROOM = Room(10.0, 6.0, boxes=[(4.5, 2.5, 5.5, 3.5)])
PLANS_DIR = os.path.join(SOURCE_DIR, "examples", "plans")
_ARCS = {}


def arc_stream(count):
    """Scans at the first `count` of 60 poses around the room's loop: the robot has seen the
    room but not visited its far half, so goals remain."""
    if count not in _ARCS:
        _ARCS[count] = scan_stream(PILLAR_ROOM, count, path=loop_path(PILLAR_ROOM, 60))
    return [dict(scan) for scan in _ARCS[count]]


class PlanTest(DaemonTestCase):
    def scanned_session(self, count=6, config=None):
        sid = self.client.create_session(config=config)
        response = self.client.post(f"/v1/sessions/{sid}/scans", {"scans": arc_stream(count)})
        self.assertEqual(response.status, 200, response)
        return sid

    def plan(self, sid, body=None):
        response = self.client.post(f"/v1/sessions/{sid}/plan", body)
        self.assertEqual(response.status, 200, response)
        return response.json()

    def test_a_whole_exploration_ends_done(self):
        sid = self.client.create_session(name="teleporting robot")
        plans = TeleportingRobot(self.client, sid, PILLAR_ROOM).explore((1.5, 1.5, 0.0))
        last = plans[-1]
        self.assertTrue(last["done"], [p["status"] for p in plans])
        self.assertEqual(last["status"], "explored")
        self.assertGreater(len(plans), 1, "at least one goal was visited")
        self.assertEqual([p["plan_id"] for p in plans], list(range(1, len(plans) + 1)))
        for plan in plans[:-1]:
            goal = plan["goals"][0]
            self.assertEqual(plan["first_goal"], goal["id"])
            self.assertIn("visibility", plan["meshes"])
            # A goal lies in the room's free space, clear of the pillar.
            x, y = goal["position"]
            self.assertTrue(0 < x < 10 and 0 < y < 6, goal)
            self.assertFalse(4.5 <= x <= 5.5 and 2.5 <= y <= 3.5, goal)

    def test_goal_ids_survive_a_replan(self):
        sid = self.scanned_session(6)
        first = self.plan(sid)
        self.assertTrue(first["goals"], first)
        again = self.plan(sid)
        self.assertEqual([g["id"] for g in again["goals"]], [g["id"] for g in first["goals"]])
        # More scans change the maps: goals that barely move keep their ids, new ones get
        # ids never used before.
        more = arc_stream(9)[6:]
        self.assertEqual(self.client.post(f"/v1/sessions/{sid}/scans", {"scans": more}).status, 200)
        replan = self.plan(sid)
        self.assertGreater(replan["revision"], first["revision"])
        before = {g["id"]: g["position"] for g in again["goals"]}
        kept = 0
        for goal in replan["goals"]:
            if goal["id"] in before:
                old = before[goal["id"]]
                moved = ((old[0] - goal["position"][0]) ** 2 +
                         (old[1] - goal["position"][1]) ** 2) ** 0.5
                self.assertLessEqual(moved, 0.5, "an id stays with a goal within its match radius")
                kept += 1
            else:
                self.assertGreater(goal["id"], max(before), "a new goal gets a new id")
        self.assertGreater(kept, 0, (before, replan["goals"]))

    def test_pose_and_strategy_overrides(self):
        sid = self.scanned_session()
        plan = self.plan(sid, {"strategy": "nearest_frontier", "pose": {"x": 2.0, "y": 2.0, "theta": 0.0}})
        self.assertEqual(plan["strategy"], "nearest_frontier")
        self.assertEqual(plan["pose"], {"x": 2.0, "y": 2.0, "theta": 0.0})
        self.assertEqual(plan["meshes"], [])
        isceam = self.plan(sid, {"strategy": "isceam"})
        self.assertEqual(isceam["strategy"], "isceam")
        session = self.client.get(f"/v1/sessions/{sid}").json()
        self.assertEqual(isceam["pose"], session["pose"])

    def test_a_floor_plan_alone_is_planned_on_its_raster(self):
        sid = self.client.create_session()
        with open(os.path.join(PLANS_DIR, "two_rooms.json"), "rb") as f:
            self.assertEqual(self.client.put(f"/v1/sessions/{sid}/floorplan", f.read(),
                                             content_type="application/json").status, 200)
        problem = self.assertProblem(self.client.post(f"/v1/sessions/{sid}/plan"), 409, "pose")
        self.assertIn("no-pose", problem["type"])
        viewpoints = self.client.get(f"/v1/sessions/{sid}/viewpoints").json()["viewpoints"]
        start = viewpoints[0]
        plan = self.plan(sid, {"pose": {"x": start["x"], "y": start["y"], "theta": 0.0}})
        self.assertTrue(plan["goals"], plan)

    def test_a_door_narrower_than_the_margin_is_squeezed_through(self):
        # Two 4 m rooms and a 0.55 m door: about 0.45 m free on the session's raster, shut
        # at the robot's 0.25 m radius, open at the 0.2 m squeeze.
        door = {"outer": [[0, 0], [4, 0], [4, 1.725], [4.2, 1.725], [4.2, 0], [8.2, 0], [8.2, 4],
                          [4.2, 4], [4.2, 2.275], [4, 2.275], [4, 4], [0, 4]]}
        plans = {}
        for squeeze in (0.2, None):
            config = None if squeeze is None else {
                "exploration": {"goals": {"paths": {"squeeze_radius_m": squeeze}}}}
            sid = self.client.create_session(config)
            self.assertEqual(self.client.put(f"/v1/sessions/{sid}/floorplan", json.dumps(door),
                                             content_type="application/json").status, 200)
            viewpoints = self.client.get(f"/v1/sessions/{sid}/viewpoints").json()["viewpoints"]
            # Room A's viewpoint reached and the robot standing there, room B's is left.
            here = next(v for v in viewpoints if v["x"] < 4)
            self.assertEqual(self.client.post(f"/v1/sessions/{sid}/goals/1/result",
                                              {"outcome": "reached",
                                               "position": [here["x"], here["y"]]}).status, 200)
            plans[squeeze] = self.plan(sid, {"pose": {"x": here["x"], "y": here["y"], "theta": 0}})
        squeezed, kept_out = plans[0.2], plans[None]  # the default: no squeeze
        self.assertEqual(squeezed["status"], "goals_ahead", squeezed)
        self.assertEqual(squeezed["clearance_m"], 0.2)
        self.assertIn("with 0.2 m clearance", squeezed["reason"])
        self.assertGreater(squeezed["goals"][0]["position"][0], 4.2)
        self.assertGreater(squeezed["path"][-1][0], 4.2)
        self.assertEqual(kept_out["status"], "no_reachable_goal", kept_out)
        self.assertTrue(kept_out["done"])
        self.assertIsNone(kept_out["clearance_m"])
        self.assertIn("unreachable", [d["reason"] for d in kept_out["dropped"]])

    def test_unvisited_set_and_mesh_layers(self):
        sid = self.scanned_session()
        fresh = self.client.get(f"/v1/sessions/{sid}/viewpoints?strategy=sceam").json()
        self.assertIsNone(fresh["plan_id"])
        self.assertEqual(self.client.get(f"/v1/sessions/{sid}/viewpoints?strategy=sceam").json(),
                         fresh, "reading the unvisited set leaves the memory alone")
        plan = self.plan(sid)
        unvisited = self.client.get(f"/v1/sessions/{sid}/viewpoints?strategy=").json()
        self.assertEqual(unvisited["plan_id"], plan["plan_id"])
        self.assertEqual([[v["x"], v["y"]] for v in unvisited["viewpoints"]], plan["remaining"])
        self.assertEqual(fresh["viewpoints"], unvisited["viewpoints"])
        self.assertProblem(self.client.get(f"/v1/sessions/{sid}/viewpoints?strategy=greedy"),
                           400, "strategy")
        for layer in ("visibility", "informative", "combined"):
            response = self.client.get(f"/v1/sessions/{sid}/mesh?layer={layer}")
            if response.status == 409:
                self.assertEqual(layer, "informative")
                continue
            self.assertEqual(response.status, 200, response)
            mesh = response.json()
            self.assertEqual(mesh["layer"], layer)
            self.assertEqual(len(mesh["mean"]), mesh["grid"]["width"] * mesh["grid"]["height"])
        self.assertProblem(self.client.get(f"/v1/sessions/{sid}/mesh?layer=nope"), 400, "layer")

    def test_goal_results_feed_the_blacklist(self):
        sid = self.scanned_session()
        plan = self.plan(sid)
        goal = plan["goals"][0]
        result = self.client.post(f"/v1/sessions/{sid}/goals/{goal['id']}/result",
                                  {"outcome": "failed", "reason": "stuck at a door"})
        self.assertEqual(result.status, 200, result)
        self.assertEqual(result.json()["failed_goals"], 1)
        self.assertTrue(result.json()["known"])
        replan = self.plan(sid)
        for other in replan["goals"]:
            distance = ((other["position"][0] - goal["position"][0]) ** 2 +
                        (other["position"][1] - goal["position"][1]) ** 2) ** 0.5
            self.assertGreater(distance, 0.5, "no goal near a failed one")
        # A goal the last plan did not issue is taken by its position.
        by_position = self.client.post(f"/v1/sessions/{sid}/goals/999/result",
                                       {"outcome": "reached", "position": [2.0, 2.0]})
        self.assertEqual(by_position.status, 200, by_position)
        self.assertFalse(by_position.json()["known"])
        self.assertEqual(by_position.json()["reached_goals"], 1)

    def test_bad_requests_change_nothing(self):
        sid = self.scanned_session()
        before = self.plan(sid)
        state = self.client.get(f"/v1/sessions/{sid}/export").body.decode().splitlines()
        cases = [
            (f"/v1/sessions/{sid}/plan", {"strategy": "greedy"}, 422, "strategy"),
            (f"/v1/sessions/{sid}/plan", {"pose": {"x": 1, "y": "a", "theta": 0}}, 400, "pose.y"),
            (f"/v1/sessions/{sid}/plan", {"pose": {"x": 1e9, "y": 0, "theta": 0}}, 422, "pose"),
            (f"/v1/sessions/{sid}/plan", {"colour": "red"}, 400, "colour"),
            (f"/v1/sessions/{sid}/plan", "[1,", 400, "body"),
            (f"/v1/sessions/{sid}/goals/abc/result", {"outcome": "reached"}, 400, "goal_id"),
            (f"/v1/sessions/{sid}/goals/1/result", {"outcome": "lost"}, 422, "outcome"),
            (f"/v1/sessions/{sid}/goals/1/result", {"outcome": "failed"}, 422, "reason"),
            (f"/v1/sessions/{sid}/goals/1/result", {}, 400, "outcome"),
            (f"/v1/sessions/{sid}/goals/1/result", {"outcome": "reached", "position": [1]}, 400,
             "position"),
            (f"/v1/sessions/{sid}/goals/1/result", {"outcome": "reached", "extra": 1}, 400,
             "extra"),
        ]
        for path, body, status, field in cases:
            with self.subTest(path=path, body=body):
                content_type = "application/json" if isinstance(body, str) else None
                self.assertProblem(self.client.post(path, body, content_type=content_type),
                                   status, field)
        self.assertProblem(self.client.post(f"/v1/sessions/{sid}/goals/424242/result",
                                            {"outcome": "reached"}), 404)
        self.assertProblem(self.client.post(f"/v1/sessions/{sid}/plan", "strategy=sceam",
                                            content_type="text/plain"), 415)
        self.assertProblem(self.client.post("/v1/sessions/nosuch/plan"), 404)
        empty = self.client.create_session()
        self.assertProblem(self.client.post(f"/v1/sessions/{empty}/plan"), 409)
        after = self.client.get(f"/v1/sessions/{sid}/export").body.decode().splitlines()
        self.assertEqual(after, state, "refused requests journal nothing")
        self.assertEqual(self.plan(sid)["plan_id"], before["plan_id"] + 1)


class StrategyMemoryDurabilityTest(DaemonTestCase):
    def test_the_memory_survives_kill_9(self):
        sid = self.client.create_session()
        self.assertEqual(self.client.post(f"/v1/sessions/{sid}/scans",
                                          {"scans": arc_stream(6)}).status, 200)
        plan = self.client.post(f"/v1/sessions/{sid}/plan").json()
        goal = plan["goals"][0]
        self.assertEqual(self.client.post(f"/v1/sessions/{sid}/goals/{goal['id']}/result",
                                          {"outcome": "failed", "reason": "blocked"}).status, 200)
        unvisited = self.client.get(f"/v1/sessions/{sid}/viewpoints?strategy=sceam").json()
        export = self.client.get(f"/v1/sessions/{sid}/export").body
        type(self).daemon.restart(hard=True)
        self.client = type(self).client = type(self).daemon.client()
        self.assertEqual(self.client.get(f"/v1/sessions/{sid}/export").body, export)
        again = self.client.get(f"/v1/sessions/{sid}/viewpoints?strategy=sceam").json()
        self.assertEqual(again["viewpoints"], unvisited["viewpoints"])
        self.assertEqual(again["search_radius_m"], unvisited["search_radius_m"])
        replan = self.client.post(f"/v1/sessions/{sid}/plan").json()
        self.assertEqual(replan["plan_id"], plan["plan_id"] + 1)
        self.assertFalse(any(g["position"] == goal["position"] for g in replan["goals"]),
                         "the failed goal is still blacklisted")
        metrics = self.client.get("/metrics").body.decode()
        self.assertIn("sceam_replay_mismatches_total 0", metrics)


if __name__ == "__main__":
    unittest.main()
