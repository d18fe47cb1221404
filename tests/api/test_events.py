"""GET .../events: the order of events on the stream (revision, plan, goal, done), resuming
with Last-Event-ID, the end of a stream when its session is deleted, and the cap on open
streams, which never starves /healthz or scans."""

import time
import unittest

from sceamd_harness import DaemonTestCase, EventStream, Room, TeleportingRobot, cached_stream

PILLAR_ROOM = Room(10.0, 6.0, boxes=[(4.5, 2.5, 5.5, 3.5)])


class EventOrderTest(DaemonTestCase):
    def open(self, sid, headers=None):
        stream = EventStream(self.daemon.port, sid, headers=headers)
        self.addCleanup(stream.close)
        self.assertEqual(stream.status, 200)
        self.assertEqual(stream.headers["content-type"].split(";")[0], "text/event-stream")
        return stream

    def test_events_come_in_the_order_things_happen(self):
        sid = self.client.create_session()
        stream = self.open(sid)
        kind, hello, event_id = stream.next()
        self.assertEqual(kind, "hello")
        self.assertEqual(hello["session"], sid)
        self.assertIsNone(event_id)
        plans = TeleportingRobot(self.client, sid, PILLAR_ROOM).explore((1.5, 1.5, 0.0))
        self.assertTrue(plans[-1]["done"])
        events = stream.until("done")
        kinds = [e[0] for e in events]
        ids = [int(e[2]) for e in events]
        self.assertEqual(ids, list(range(1, len(ids) + 1)), "ids count up without gaps")
        # Before every plan the scans that it saw; after it, its goal's result.
        self.assertEqual(kinds[0], "revision")
        plan_events = [e for e in events if e[0] == "plan"]
        self.assertEqual([e[1]["plan_id"] for e in plan_events], [p["plan_id"] for p in plans])
        for plan, event in zip(plans, plan_events):
            self.assertEqual(event[1]["goals"], [g["id"] for g in plan["goals"]])
            self.assertEqual(event[1]["revision"], plan["revision"])
        revision = 0
        for kind, data, _ in events:
            if kind == "revision":
                self.assertGreater(data["revision"], revision)
                revision = data["revision"]
            elif kind == "plan":
                self.assertEqual(data["revision"], revision, "a plan follows the revision it used")
        goal_positions = [i for i, k in enumerate(kinds) if k == "goal"]
        plan_positions = [i for i, k in enumerate(kinds) if k == "plan"]
        self.assertEqual(len(goal_positions), len(plans) - 1)
        for g, p in zip(goal_positions, plan_positions):
            self.assertGreater(g, p, "a goal's result follows the plan that issued it")
        self.assertEqual(kinds[-2:], ["plan", "done"])
        self.assertEqual(events[-1][1]["status"], "explored")

        # Resuming after an event id replays what followed it.
        resumed = self.open(sid, headers={"Last-Event-ID": str(ids[-3])})
        self.assertEqual(resumed.next()[0], "hello")
        self.assertEqual([int(resumed.next()[2]) for _ in range(2)], ids[-2:])

    def test_a_deleted_session_closes_its_streams(self):
        sid = self.client.create_session()
        stream = self.open(sid)
        self.assertEqual(stream.next()[0], "hello")
        self.assertEqual(self.client.post(f"/v1/sessions/{sid}/scans",
                                          {"scans": cached_stream(3)}).status, 200)
        self.assertEqual(self.client.delete(f"/v1/sessions/{sid}").status, 204)
        events = [stream.next(), stream.next()]
        self.assertEqual([e[0] for e in events], ["revision", "closed"])
        self.assertIsNone(stream.next(), "the stream ends")

    def test_bad_stream_requests(self):
        sid = self.client.create_session()
        self.assertProblem(self.client.get(f"/v1/sessions/{sid}/events?after=x"), 400, "after")
        self.assertProblem(self.client.get("/v1/sessions/nosuch/events"), 404)


class StreamCapTest(DaemonTestCase):
    # Few workers on purpose: the daemon grows its pool above the stream cap.
    daemon_args = ("--max-streams", "3", "--threads", "2", "--stream-heartbeat-s", "1")

    def test_streams_beyond_the_cap_are_refused_and_nothing_starves(self):
        sid = self.client.create_session()
        streams = [EventStream(self.daemon.port, sid) for _ in range(3)]
        for stream in streams:
            self.addCleanup(stream.close)
            self.assertEqual(stream.status, 200)
            self.assertEqual(stream.next()[0], "hello")
        refused = self.client.get(f"/v1/sessions/{sid}/events")
        self.assertProblem(refused, 503)
        self.assertTrue(refused.header("Retry-After").isdigit())
        # With every stream slot taken, the other requests still have workers.
        for _ in range(10):
            self.assertEqual(self.client.get("/healthz").status, 200)
        scans = cached_stream(20)
        for scan in scans:
            self.assertEqual(self.client.post(f"/v1/sessions/{sid}/scans", scan).status, 200)
        for stream in streams:
            self.assertEqual(stream.next()[0], "revision")
        # A client that leaves frees its slot at the next keep-alive.
        streams[0].close()
        for _ in range(100):
            stream = EventStream(self.daemon.port, sid)
            self.addCleanup(stream.close)
            if stream.status == 200:
                break
            stream.close()
            time.sleep(0.2)
        self.assertEqual(stream.status, 200)
        self.assertEqual(stream.next()[0], "hello")


if __name__ == "__main__":
    unittest.main()
