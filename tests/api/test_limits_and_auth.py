"""Bearer tokens, body size limits (chunked bodies included), and log formats."""

import http.client
import json
import os
import shutil
import socket
import tempfile
import unittest

from sceamd_harness import CONTRACT, Daemon, DaemonTestCase, cached_stream

TOKEN = "t0k3n-for-tests"


class TokenTest(DaemonTestCase):
    daemon_args = ("--token", TOKEN)

    def test_mutations_need_the_token(self):
        anonymous = self.client
        for method, path, body in [("POST", "/v1/sessions", {}), ("DELETE", "/v1/sessions/x", None)]:
            with self.subTest(method=method):
                response = anonymous.request(method, path, body)
                self.assertProblem(response, 401, "Authorization")
                self.assertTrue(response.header("WWW-Authenticate").startswith("Bearer"))
        self.assertProblem(anonymous.post("/v1/sessions", {}, token="wrong"), 401)
        self.assertProblem(anonymous.post("/v1/sessions", {}, token=TOKEN + "x"), 401)
        self.assertProblem(anonymous.post("/v1/sessions", {}, token=TOKEN[:-1]), 401)
        self.assertProblem(anonymous.post("/v1/sessions", {},
                                          headers={"Authorization": "Basic " + TOKEN}), 401)
        owner = self.daemon.client(token=TOKEN)
        sid = owner.create_session()
        self.assertProblem(anonymous.post(f"/v1/sessions/{sid}/scans", cached_stream(1)[0]), 401)
        self.assertEqual(owner.post(f"/v1/sessions/{sid}/scans", cached_stream(1)[0]).status, 200)
        # Reads stay open by default.
        self.assertEqual(anonymous.get(f"/v1/sessions/{sid}").status, 200)
        self.assertEqual(anonymous.get("/v1/sessions").status, 200)
        # A refused request changes nothing.
        self.assertEqual(anonymous.get(f"/v1/sessions/{sid}").json()["scan_count"], 1)
        self.assertEqual(owner.delete(f"/v1/sessions/{sid}").status, 204)

    def test_a_401_body_does_not_break_the_connection(self):
        connection = http.client.HTTPConnection("127.0.0.1", self.daemon.port, timeout=10)
        body = json.dumps({"scans": cached_stream(5)})
        for _ in range(2):  # same keep-alive connection, twice
            connection.request("POST", "/v1/sessions/x/scans", body, {"Content-Type": "application/json"})
            response = connection.getresponse()
            response.read()
            self.assertEqual(response.status, 401)
        connection.close()


class ProtectedReadsTest(DaemonTestCase):
    daemon_env = {"SCEAM_TOKEN": TOKEN}
    daemon_args = ("--protect-reads",)

    def test_reads_need_the_token_too(self):
        self.assertProblem(self.client.get("/v1/sessions"), 401)
        self.assertEqual(self.client.get("/v1/sessions", token=TOKEN).status, 200)
        self.assertProblem(self.client.post("/v1/sessions", {}), 401)  # the token came from the environment


class BodyLimitTest(DaemonTestCase):
    daemon_args = ("--max-body-mb", "1")

    def big_body(self):
        return json.dumps({"name": "x" * (2 * 1024 * 1024)})

    def test_a_large_body_is_a_413(self):
        self.assertProblem(self.client.post("/v1/sessions", self.big_body(),
                                            content_type="application/json"), 413)
        self.assertEqual(self.client.get("/healthz").status, 200)

    def test_a_large_chunked_body_is_a_413(self):
        # httplib 0.11's own limit ignores chunked bodies; the daemon's reader does not.
        sid = self.client.create_session()
        for path in ("/v1/sessions", f"/v1/sessions/{sid}/scans", f"/v1/sessions/{sid}/floorplan",
                     "/v2/unknown"):
            with self.subTest(path=path):
                connection = socket.create_connection(("127.0.0.1", self.daemon.port), timeout=20)
                method = "PUT" if path.endswith("floorplan") else "POST"
                connection.sendall(f"{method} {path} HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                                   "Transfer-Encoding: chunked\r\n\r\n".encode())
                chunk = b"x" * 65536
                answer = b""
                try:
                    for _ in range(64):  # 4 MiB offered
                        connection.sendall(b"%x\r\n%s\r\n" % (len(chunk), chunk))
                    connection.sendall(b"0\r\n\r\n")
                except (BrokenPipeError, ConnectionResetError):
                    pass  # the daemon stopped reading: fine, as long as it answered
                try:
                    while b"\r\n\r\n" not in answer:
                        data = connection.recv(65536)
                        if not data:
                            break
                        answer += data
                except ConnectionResetError:
                    pass
                connection.close()
                status = answer.split(b" ", 2)[1] if answer else b""
                self.assertIn(status, (b"413", b"404"), answer[:200])
                if path != "/v2/unknown":
                    self.assertEqual(status, b"413", answer[:200])
        self.assertEqual(self.client.get("/healthz").status, 200)

    def test_a_small_chunked_body_is_read(self):
        connection = http.client.HTTPConnection("127.0.0.1", self.daemon.port, timeout=10)
        connection.request("POST", "/v1/sessions", body=iter([b'{"name":', b' "chunked"}']),
                           headers={"Content-Type": "application/json"}, encode_chunked=True)
        response = connection.getresponse()
        self.assertEqual(response.status, 201)
        self.assertEqual(json.loads(response.read())["name"], "chunked")
        connection.close()


class JsonLogTest(unittest.TestCase):
    def test_json_log_lines(self):
        workdir = tempfile.mkdtemp(prefix="sceam_log_")
        daemon = Daemon(os.path.join(workdir, "data"), ["--log-format", "json", "--log-level", "info"])
        try:
            daemon.start()
            daemon.client().get("/healthz")
            daemon.client().get("/v1/sessions/missing")
        finally:
            daemon.stop()
        lines = [json.loads(line) for line in daemon.log().splitlines() if line.strip()]
        shutil.rmtree(workdir, ignore_errors=True)
        messages = [line["msg"] for line in lines]
        self.assertIn("listening", messages)
        requests = [line for line in lines if line["msg"] == "request"]
        self.assertEqual({r["status"] for r in requests}, {200, 404})
        for line in lines:
            self.assertIn("time", line)
            self.assertIn("level", line)


if __name__ == "__main__":
    unittest.main()
