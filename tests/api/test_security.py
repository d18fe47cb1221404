"""Static files cannot escape the web root, and a daemon reachable beyond loopback without
a token says so in its log."""

import os
import shutil
import socket
import subprocess
import tempfile
import unittest

from sceamd_harness import SCEAMD, Daemon

SECRET = b"sceam-secret-beside-the-web-root"


def raw_get(port, target):
    """GET with the request target sent byte for byte (no client normalises it)."""
    with socket.create_connection(("127.0.0.1", port), timeout=20) as connection:
        connection.sendall(b"GET " + target + b" HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n")
        answer = b""
        while True:
            data = connection.recv(65536)
            if not data:
                break
            answer += data
    head, _, body = answer.partition(b"\r\n\r\n")
    status = int(head.split(b" ", 2)[1]) if head.startswith(b"HTTP/") else 0
    return status, head, body


class StaticFilesTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.workdir = tempfile.mkdtemp(prefix="sceam_static_")
        web = os.path.join(cls.workdir, "web")
        os.makedirs(os.path.join(web, "js"))
        with open(os.path.join(web, "index.html"), "wb") as f:
            f.write(b"<!doctype html><title>index</title>")
        with open(os.path.join(web, "js", "app.js"), "wb") as f:
            f.write(b"console.log('app');")
        with open(os.path.join(cls.workdir, "secret.txt"), "wb") as f:
            f.write(SECRET)
        cls.daemon = Daemon(os.path.join(cls.workdir, "data"), ["--web-root", web]).start()

    @classmethod
    def tearDownClass(cls):
        alive = cls.daemon.alive()
        cls.daemon.stop()
        shutil.rmtree(cls.workdir, ignore_errors=True)
        assert alive, "sceamd died during the tests"

    def test_files_under_the_root_are_served(self):
        status, _, body = raw_get(self.daemon.port, b"/js/app.js")
        self.assertEqual(status, 200)
        self.assertEqual(body, b"console.log('app');")
        status, _, body = raw_get(self.daemon.port, b"/")
        self.assertEqual(status, 200)
        self.assertIn(b"<title>index</title>", body)

    def test_paths_that_climb_out_are_refused(self):
        targets = [
            b"/../secret.txt", b"/js/../../secret.txt", b"/./../secret.txt", b"/%2e%2e/secret.txt",
            b"/%2E%2E/secret.txt", b"/..%2fsecret.txt", b"/..%2Fsecret.txt", b"/%2e%2e%2fsecret.txt",
            b"/js/%2e%2e/%2e%2e/secret.txt", b"/js%2f..%2f..%2fsecret.txt", b"/%252e%252e/secret.txt",
            b"/..\\secret.txt", b"/..%5csecret.txt", b"/.../secret.txt", b"/%00/../secret.txt",
            b"/js/app.js/../../../secret.txt", b"//../secret.txt", b"/" + b"../" * 12 + b"etc/passwd",
            b"/%2e%2e/" * 12 + b"etc/passwd", b"/etc/passwd", b"http://x/../secret.txt",
            b"/.%2e/secret.txt", b"/%c0%ae%c0%ae/secret.txt", b"/js/..;/../secret.txt",
        ]
        for target in targets:
            with self.subTest(target=target):
                status, _, body = raw_get(self.daemon.port, target)
                self.assertNotIn(SECRET, body)
                self.assertNotIn(b"root:", body)
                self.assertGreaterEqual(status, 400, body[:200])
                self.assertLess(status, 500, body[:200])
        self.assertEqual(raw_get(self.daemon.port, b"/healthz")[0], 200)


class BindWarningTest(unittest.TestCase):
    def start(self, *args):
        workdir = tempfile.mkdtemp(prefix="sceam_bind_")
        self.addCleanup(shutil.rmtree, workdir, True)
        environment = dict(os.environ)
        environment.pop("SCEAM_TOKEN", None)
        process = subprocess.Popen(
            [SCEAMD, "--port", "0", "--data-dir", os.path.join(workdir, "data"), "--log-level", "warn",
             *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=environment)
        line = process.stdout.readline().decode()
        process.terminate()
        try:
            _, stderr = process.communicate(timeout=20)
        except subprocess.TimeoutExpired:
            process.kill()
            raise
        self.assertRegex(line, r"listening on http://[0-9.:]+:\d+/")
        return stderr.decode()

    def test_a_stop_signal_right_after_start_stops_the_daemon(self):
        # The listening line comes just before the accept loop starts: a SIGTERM then
        # used to be lost (httplib stops only a running server) and sceamd never exited.
        for _ in range(5):
            workdir = tempfile.mkdtemp(prefix="sceam_stop_")
            self.addCleanup(shutil.rmtree, workdir, True)
            process = subprocess.Popen(
                [SCEAMD, "--port", "0", "--data-dir", os.path.join(workdir, "data"),
                 "--log-level", "warn"], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
            process.stdout.readline()
            process.terminate()
            try:
                process.communicate(timeout=20)
            except subprocess.TimeoutExpired:
                process.kill()
                process.communicate()
                self.fail("sceamd did not stop on a SIGTERM sent as it started listening")
            self.assertEqual(process.returncode, 0)

    def test_a_warning_when_listening_beyond_loopback_without_a_token(self):
        self.assertIn("beyond loopback without a token", self.start("--bind", "0.0.0.0"))

    def test_no_warning_with_a_token_or_on_loopback(self):
        self.assertNotIn("beyond loopback", self.start("--bind", "0.0.0.0", "--token", "t"))
        self.assertNotIn("beyond loopback", self.start())
        self.assertNotIn("beyond loopback", self.start("--bind", "127.0.0.1"))

    def test_loopback_is_the_default(self):
        workdir = tempfile.mkdtemp(prefix="sceam_bind_")
        self.addCleanup(shutil.rmtree, workdir, True)
        output = subprocess.run([SCEAMD, "--print-config", "--data-dir", workdir], check=True,
                                capture_output=True).stdout.decode()
        self.assertRegex(output, r'"bind": "127\.0\.0\.1"')


if __name__ == "__main__":
    unittest.main()
