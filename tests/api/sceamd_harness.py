"""Helpers of the API tests: a real sceamd on 127.0.0.1, an HTTP client that checks every
response against api/openapi.yaml, synthetic laser scans of a rectangular room, and the
shared test data.

Environment (set by CMake's add_test): SCEAMD = the binary, SCEAM_OPENAPI = the contract,
SCEAM_SHARED_DIR = ../shared beside the checkout.
"""

import http.client
import json
import math
import os
import re
import shutil
import signal
import subprocess
import tempfile
import threading
import time
import unittest
import urllib.parse

import jsonschema
import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE_DIR = os.path.dirname(os.path.dirname(HERE))
SCEAMD = os.environ.get("SCEAMD", os.path.join(SOURCE_DIR, "build", "bin", "sceamd"))
OPENAPI = os.environ.get("SCEAM_OPENAPI", os.path.join(SOURCE_DIR, "api", "openapi.yaml"))
SHARED_DIR = os.environ.get("SCEAM_SHARED_DIR", os.path.join(SOURCE_DIR, "..", "shared"))


def shared_path(*parts):
    """A file of the shared test data (../shared)."""
    return os.path.join(SHARED_DIR, *parts)


def read_bytes(path):
    with open(path, "rb") as f:
        return f.read()


# --------------------------------------------------------------------------------------
# The contract


class Contract:
    """api/openapi.yaml: finds the operation of a request and validates its response."""

    def __init__(self, path=OPENAPI):
        with open(path, encoding="utf-8") as f:
            self.text = f.read()
        self.spec = yaml.safe_load(self.text)
        self.routes = []
        for template, item in self.spec["paths"].items():
            regex = "^" + re.sub(r"\{[^}]+\}", "[^/]+", template) + "$"
            self.routes.append((re.compile(regex), template, item))
        self.checked = 0
        self.lock = threading.Lock()

    def resolve(self, node):
        while isinstance(node, dict) and "$ref" in node:
            node = self.node(node["$ref"])
        return node

    def node(self, ref):
        node = self.spec
        for part in ref.lstrip("#/").split("/"):
            node = node[part]
        return node

    def schema_validator(self, schema):
        # "#/components/..." references resolve against the document root, so the
        # components travel with the schema.
        rooted = dict(schema)
        rooted["components"] = self.spec["components"]
        return jsonschema.Draft202012Validator(rooted)

    def validate_schema(self, schema_ref, instance):
        self.schema_validator({"$ref": schema_ref}).validate(instance)

    def check(self, method, path, response):
        """Raises AssertionError unless the response is one the contract allows."""
        route = next(((t, item) for regex, t, item in self.routes if regex.match(path)), None)
        status = str(response.status)
        if route is None:
            # Unknown paths: only a problem document is allowed.
            assert status in ("404", "405"), f"{method} {path}: {status} for a path not in the contract"
            self._check_problem(method, path, response)
            return
        template, item = route
        operation = item.get(method.lower())
        if operation is None:
            assert status == "405", f"{method} {template}: {status}, expected 405"
            self._check_problem(method, path, response)
            return
        responses = operation["responses"]
        assert status in responses, (
            f"{method} {template} answered {status}, not in the contract's "
            f"{sorted(responses)}: {response.body[:300]!r}")
        spec = self.resolve(responses[status])
        content = spec.get("content")
        if not content:
            assert response.body == b"", f"{method} {template} {status}: unexpected body"
            self._count()
            return
        media_type = response.media_type
        assert media_type in content, (
            f"{method} {template} {status}: content type {media_type!r} not in {sorted(content)}")
        schema = content[media_type].get("schema")
        # JSON lines (application/x-ndjson) are many documents, not one.
        if schema is not None and media_type.endswith("json") and not media_type.endswith("ndjson"):
            try:
                self.schema_validator(schema).validate(response.json())
            except jsonschema.ValidationError as error:
                raise AssertionError(f"{method} {template} {status} breaks the contract: "
                                     f"{error.message} at {list(error.absolute_path)}") from None
        self._count()

    def _check_problem(self, method, path, response):
        assert response.media_type == "application/problem+json", (
            f"{method} {path}: {response.media_type}")
        self.validate_schema("#/components/schemas/Problem", response.json())
        self._count()

    def _count(self):
        with self.lock:
            self.checked += 1


CONTRACT = Contract()


# --------------------------------------------------------------------------------------
# HTTP


class Response:
    def __init__(self, status, headers, body):
        self.status = status
        self.headers = headers  # lower-case names
        self.body = body
        content_type = headers.get("content-type", "")
        self.media_type = content_type.split(";")[0].strip().lower()

    def json(self):
        return json.loads(self.body)

    def header(self, name):
        return self.headers.get(name.lower())

    def __repr__(self):
        return f"<Response {self.status} {self.media_type} {self.body[:200]!r}>"


class Client:
    """One request per connection (the daemon's keep-alive is short); every response is
    checked against the contract unless check=False."""

    def __init__(self, port, token=None, timeout=60):
        self.port = port
        self.token = token
        self.timeout = timeout

    def request(self, method, path, body=None, headers=None, content_type=None, check=True,
                token=None):
        headers = dict(headers or {})
        if isinstance(body, (dict, list)):
            body = json.dumps(body).encode()
            content_type = content_type or "application/json"
        elif isinstance(body, str):
            body = body.encode()
        if content_type:
            headers["Content-Type"] = content_type
        token = token if token is not None else self.token
        if token:
            headers["Authorization"] = f"Bearer {token}"
        connection = http.client.HTTPConnection("127.0.0.1", self.port, timeout=self.timeout)
        try:
            connection.request(method, path, body=body, headers=headers)
            raw = connection.getresponse()
            response = Response(raw.status, {k.lower(): v for k, v in raw.getheaders()},
                                raw.read())
        finally:
            connection.close()
        if check:
            CONTRACT.check(method, urllib.parse.urlsplit(path).path, response)
        return response

    def get(self, path, **kwargs):
        return self.request("GET", path, **kwargs)

    def post(self, path, body=None, **kwargs):
        return self.request("POST", path, body, **kwargs)

    def put(self, path, body=None, **kwargs):
        return self.request("PUT", path, body, **kwargs)

    def delete(self, path, **kwargs):
        return self.request("DELETE", path, **kwargs)

    def create_session(self, config=None, name=None):
        body = {}
        if config is not None:
            body["config"] = config
        if name is not None:
            body["name"] = name
        response = self.post("/v1/sessions", body)
        assert response.status == 201, response
        return response.json()["id"]


def multipart(fields):
    """multipart/form-data body of {name: (filename or None, bytes)}."""
    boundary = "sceamtestboundary7d3f"
    chunks = []
    for name, (filename, data) in fields.items():
        disposition = f'form-data; name="{name}"'
        if filename:
            disposition += f'; filename="{filename}"'
        chunks.append(f"--{boundary}\r\nContent-Disposition: {disposition}\r\n"
                      f"Content-Type: application/octet-stream\r\n\r\n".encode())
        chunks.append(data)
        chunks.append(b"\r\n")
    chunks.append(f"--{boundary}--\r\n".encode())
    return b"".join(chunks), f"multipart/form-data; boundary={boundary}"


# --------------------------------------------------------------------------------------
# The daemon


class Daemon:
    """sceamd on 127.0.0.1 with an ephemeral port; the data dir outlives restarts."""

    def __init__(self, data_dir, args=(), env=None):
        self.data_dir = data_dir
        self.args = list(args)
        self.env = env
        self.process = None
        self.port = None
        self.stderr_path = data_dir.rstrip("/") + ".log"

    def start(self):
        environment = dict(os.environ)
        environment.pop("SCEAM_TOKEN", None)
        environment.update(self.env or {})
        self.stderr = open(self.stderr_path, "ab")
        quiet = [] if "--log-level" in self.args else ["--log-level", "warn"]
        self.process = subprocess.Popen(
            [SCEAMD, "--port", "0", "--data-dir", self.data_dir] + quiet + self.args,
            stdout=subprocess.PIPE, stderr=self.stderr, env=environment)
        line = self.process.stdout.readline().decode()
        match = re.search(r"listening on http://127\.0\.0\.1:(\d+)/", line)
        if not match:
            self.process.wait(timeout=10)
            self._close()
            raise RuntimeError(f"sceamd did not start: {line!r}, log: {self.log()[-2000:]}")
        self.port = int(match.group(1))
        return self

    def client(self, token=None):
        return Client(self.port, token=token)

    def kill(self):
        """kill -9: no chance to flush or close anything."""
        self.process.send_signal(signal.SIGKILL)
        self.process.wait(timeout=10)
        self._close()

    def stop(self):
        if self.process and self.process.poll() is None:
            self.process.send_signal(signal.SIGTERM)
            try:
                self.process.wait(timeout=20)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()
        self._close()

    def restart(self, hard=False):
        self.kill() if hard else self.stop()
        return self.start()

    def alive(self):
        return self.process.poll() is None

    def log(self):
        with open(self.stderr_path, "rb") as f:
            return f.read().decode(errors="replace")

    def _close(self):
        if self.process and self.process.stdout:
            self.process.stdout.close()
        if getattr(self, "stderr", None):
            self.stderr.close()
            self.stderr = None


class DaemonTestCase(unittest.TestCase):
    """A fresh daemon per test class (or per test with `per_test = True`); `daemon_args`
    are extra flags."""

    daemon_args = ()
    daemon_env = None

    @classmethod
    def setUpClass(cls):
        cls.workdir = tempfile.mkdtemp(prefix="sceam_api_")
        cls.daemon = Daemon(os.path.join(cls.workdir, "data"), cls.daemon_args, cls.daemon_env)
        cls.daemon.start()
        cls.client = cls.daemon.client()

    @classmethod
    def tearDownClass(cls):
        alive = cls.daemon.alive()
        cls.daemon.stop()
        shutil.rmtree(cls.workdir, ignore_errors=True)
        assert alive, "sceamd died during the tests"

    def assertProblem(self, response, status, field=None):
        """A problem+json of `status` that names `field` (when given)."""
        self.assertEqual(response.status, status, response)
        self.assertEqual(response.media_type, "application/problem+json", response)
        problem = response.json()
        self.assertEqual(problem["status"], status)
        if field is not None:
            self.assertEqual(problem.get("field"), field, problem)
        return problem


# --------------------------------------------------------------------------------------
# Synthetic scans


class Room:
    """An axis-aligned rectangular room [0, width] x [0, height] with optional box
    obstacles [(x0, y0, x1, y1)], ray cast exactly."""

    def __init__(self, width=10.0, height=6.0, boxes=()):
        self.width = width
        self.height = height
        self.boxes = list(boxes)

    def _segments(self):
        def box_segments(x0, y0, x1, y1):
            return [((x0, y0), (x1, y0)), ((x1, y0), (x1, y1)), ((x1, y1), (x0, y1)),
                    ((x0, y1), (x0, y0))]
        segments = box_segments(0.0, 0.0, self.width, self.height)
        for box in self.boxes:
            segments += box_segments(*box)
        return segments

    def cast(self, x, y, theta, beams=720, fov=2 * math.pi, range_max=30.0):
        increment = fov / beams if fov >= 2 * math.pi - 1e-9 else fov / (beams - 1)
        angle_min = -fov / 2
        segments = self._segments()
        ranges = []
        for i in range(beams):
            angle = theta + angle_min + i * increment
            dx, dy = math.cos(angle), math.sin(angle)
            best = None
            for (ax, ay), (bx, by) in segments:
                ex, ey = bx - ax, by - ay
                denominator = dx * ey - dy * ex
                if abs(denominator) < 1e-12:
                    continue
                t = ((ax - x) * ey - (ay - y) * ex) / denominator
                u = ((ax - x) * dy - (ay - y) * dx) / denominator
                if t > 1e-9 and -1e-9 <= u <= 1 + 1e-9 and (best is None or t < best):
                    best = t
            ranges.append(round(best, 4) if best is not None and best <= range_max else None)
        return {"angle_min": angle_min, "angle_increment": increment, "range_min": 0.05,
                "range_max": range_max, "ranges": ranges}


def loop_path(room, count, margin=1.5):
    """Poses (x, y, theta) along a rounded loop inside the room, facing forward."""
    cx, cy = room.width / 2, room.height / 2
    rx, ry = room.width / 2 - margin, room.height / 2 - margin
    poses = []
    for k in range(count):
        a = 2 * math.pi * k / count
        x, y = cx + rx * math.cos(a), cy + ry * math.sin(a)
        poses.append((x, y, math.atan2(ry * math.cos(a), -rx * math.sin(a))))
    return poses


def scan_stream(room, count, first_seq=0, beams=360, path=None):
    """`count` scans along a loop in the room, each with its (exact) odometry pose."""
    path = path or loop_path(room, count)
    scans = []
    for k, (x, y, theta) in enumerate(path[:count]):
        scan = room.cast(x, y, theta, beams=beams)
        scan.update(seq=first_seq + k, stamp=0.1 * k,
                    pose={"x": round(x, 6), "y": round(y, 6), "theta": round(theta, 6)})
        scans.append(scan)
    return scans


_SCAN_CACHE = {}


def cached_stream(count, beams=360, room_key="default"):
    """The same synthetic stream for every test that asks (ray casting in Python is slow)."""
    key = (count, beams, room_key)
    if key not in _SCAN_CACHE:
        room = Room(10.0, 6.0, boxes=[(4.5, 2.5, 5.5, 3.5)]) if room_key == "pillar" else Room()
        _SCAN_CACHE[key] = scan_stream(room, count, beams=beams)
    return [dict(scan) for scan in _SCAN_CACHE[key]]


# --------------------------------------------------------------------------------------
# Server-sent events


class EventStream:
    """GET .../events read event by event: next() returns (type, data, id) or None at the
    end of the stream. Comment lines (keep-alives) are skipped."""

    def __init__(self, port, session_id, headers=None, timeout=120):
        self.connection = http.client.HTTPConnection("127.0.0.1", port, timeout=timeout)
        self.connection.request("GET", f"/v1/sessions/{session_id}/events", headers=headers or {})
        self.response = self.connection.getresponse()
        self.status = self.response.status
        self.headers = {k.lower(): v for k, v in self.response.getheaders()}

    def next(self):
        fields = {}
        while True:
            line = self.response.readline()
            if not line:
                return None
            line = line.decode().rstrip("\r\n")
            if line == "":
                if "event" in fields or "data" in fields:
                    data = json.loads(fields["data"]) if "data" in fields else None
                    return fields.get("event", "message"), data, fields.get("id")
                continue
            if line.startswith(":"):
                continue
            name, _, value = line.partition(":")
            fields[name] = value[1:] if value.startswith(" ") else value

    def until(self, event_type):
        """The events up to and including the first of `event_type`."""
        seen = []
        while True:
            event = self.next()
            assert event is not None, f"the stream ended before a {event_type!r} event: {seen}"
            seen.append(event)
            if event[0] == event_type:
                return seen

    def close(self):
        self.connection.close()


# --------------------------------------------------------------------------------------
# A robot in the harness's rectangular room that goes straight to each goal


class TeleportingRobot:
    """Explores a Room through the daemon: scans where it stands, plans, walks the plan's
    path scanning every `step_m`, reports the goal reached, plans again, until done. The
    odometry is exact. Returns the plans."""

    def __init__(self, client, session_id, room, beams=180, step_m=0.5):
        self.client = client
        self.sid = session_id
        self.room = room
        self.beams = beams
        self.step_m = step_m
        self.seq = 0
        self.pose = None

    def scan_at(self, x, y, theta):
        scan = self.room.cast(x, y, theta, beams=self.beams)
        scan.update(seq=self.seq, stamp=0.1 * self.seq,
                    pose={"x": x, "y": y, "theta": theta})
        self.seq += 1
        response = self.client.post(f"/v1/sessions/{self.sid}/scans", scan)
        assert response.status == 200, response
        self.pose = response.json()["scans"][0]["pose"]

    def walk(self, path):
        x, y = self.pose["x"], self.pose["y"]
        for px, py in path:
            distance = math.hypot(px - x, py - y)
            steps = max(1, int(math.ceil(distance / self.step_m)))
            theta = math.atan2(py - y, px - x) if distance > 1e-9 else self.pose["theta"]
            for k in range(1, steps + 1):
                self.scan_at(x + (px - x) * k / steps, y + (py - y) * k / steps, theta)
            x, y = px, py

    def explore(self, start, max_decisions=40, strategy=None):
        self.scan_at(*start)
        plans = []
        for _ in range(max_decisions):
            body = {"strategy": strategy} if strategy else None
            response = self.client.post(f"/v1/sessions/{self.sid}/plan", body)
            assert response.status == 200, response
            plan = response.json()
            plans.append(plan)
            if plan["done"] or not plan["goals"]:
                return plans
            goal = plan["goals"][0]
            self.walk(plan["path"][1:] + [goal["position"]])
            result = self.client.post(f"/v1/sessions/{self.sid}/goals/{goal['id']}/result",
                                      {"outcome": "reached"})
            assert result.status == 200, result
        return plans
