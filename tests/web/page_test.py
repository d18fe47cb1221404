"""The browser test: the page in web_static/ against a live sceamd, in headless Chromium
driven by playwright-core (page_test.cjs). This script starts the daemon with the page as
its web root, gives a session its first scans, and hands the rest to the browser side,
which posts them while it watches the page.

playwright-core comes from npm into a cache directory (SCEAM_WEB_CACHE, default
~/.cache/sceam-web-test) the first time; Chromium is Debian's (scripts/install-deps.sh).
Usage: page_test.py ARTIFACT_DIR
"""

import json
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE_DIR = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(SOURCE_DIR, "tests", "api"))

from sceamd_harness import Daemon, cached_stream  # noqa: E402

CHROMIUM = os.environ.get("SCEAM_CHROMIUM", "/usr/bin/chromium")
CACHE = os.environ.get("SCEAM_WEB_CACHE",
                       os.path.join(os.path.expanduser("~"), ".cache", "sceam-web-test"))


def playwright_core():
    """The cache's playwright-core, installed there with npm when missing."""
    module = os.path.join(CACHE, "node_modules", "playwright-core")
    if not os.path.isdir(module):
        os.makedirs(CACHE, exist_ok=True)
        subprocess.run(["npm", "install", "--no-audit", "--no-fund", "--prefix", CACHE,
                        "playwright-core@1"], check=True)
    return module


def main(artifact_dir):
    os.makedirs(artifact_dir, exist_ok=True)
    module = playwright_core()
    workdir = tempfile.mkdtemp(prefix="sceam_web_")
    daemon = Daemon(os.path.join(workdir, "data"),
                    ["--web-root", os.path.join(SOURCE_DIR, "web_static")])
    daemon.start()
    try:
        client = daemon.client()
        sid = client.create_session(name="browser test")
        scans = cached_stream(60)
        first = client.post(f"/v1/sessions/{sid}/scans", {"scans": scans[:20]})
        assert first.status == 200, first
        batches_file = os.path.join(workdir, "batches.json")
        with open(batches_file, "w") as f:
            json.dump([scans[20:40], scans[40:60]], f)
        environment = dict(os.environ, SCEAM_PORT=str(daemon.port), SCEAM_SESSION=sid,
                           SCEAM_BATCHES=batches_file, SCEAM_ARTIFACTS=artifact_dir,
                           SCEAM_PLAYWRIGHT=module, SCEAM_CHROMIUM=CHROMIUM)
        result = subprocess.run(["node", os.path.join(HERE, "page_test.cjs")], env=environment)
        alive = daemon.alive()
    finally:
        daemon.stop()
        shutil.rmtree(workdir, ignore_errors=True)
    if not alive:
        print("sceamd died during the browser test")
        return 1
    return result.returncode


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.getcwd(), "web-test")))
