"""Checks the deployment files without a Docker engine: every path, port, user, command
and flag that Dockerfile, docker-compose.yml and scripts/demo.sh name exists, and the
binaries accept the flags the files give them.

Usage: check_deployment.py SOURCE_DIR BIN_DIR
"""

import os
import re
import shlex
import subprocess
import sys
import unittest

import yaml

SOURCE = os.path.abspath(sys.argv[1]) if len(sys.argv) > 1 else os.getcwd()
BIN = os.path.abspath(sys.argv[2]) if len(sys.argv) > 2 else os.path.join(SOURCE, "build", "bin")
# Where the image keeps what the runtime stage copies from the build stage's /src.
IMAGE_SHARE = "/usr/local/share/sceam"


def read(*parts):
    with open(os.path.join(SOURCE, *parts), encoding="utf-8") as f:
        return f.read()


def dockerfile_instructions():
    """(instruction, arguments) with continuation lines joined and comments dropped."""
    text = re.sub(r"\\\n", " ", read("Dockerfile"))
    instructions = []
    for line in text.splitlines():
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        word, _, rest = line.partition(" ")
        instructions.append((word.upper(), rest.strip()))
    return instructions


def exec_form(arguments):
    """The JSON array of ENTRYPOINT/CMD, or the shell words."""
    if arguments.startswith("["):
        return yaml.safe_load(arguments)
    return shlex.split(arguments)


def cmake_executables():
    names = set()
    for root, _, files in os.walk(SOURCE):
        if "/build" in root or "/.git" in root:
            continue
        if "CMakeLists.txt" in files:
            with open(os.path.join(root, "CMakeLists.txt"), encoding="utf-8") as f:
                names.update(re.findall(r"add_executable\(\s*([A-Za-z0-9_-]+)", f.read()))
    return names


def help_text(binary, *args):
    result = subprocess.run([os.path.join(BIN, binary), *args, "--help"], capture_output=True,
                            text=True)
    return result.stdout + result.stderr


def flags_of(words):
    return [word.split("=")[0] for word in words if word.startswith("--")]


class DockerfileTest(unittest.TestCase):
    def setUp(self):
        self.instructions = dockerfile_instructions()

    def of(self, name):
        return [args for word, args in self.instructions if word == name]

    def test_stages_are_debian_12(self):
        stages = self.of("FROM")
        self.assertGreaterEqual(len(stages), 2, "multi-stage")
        for stage in stages:
            self.assertTrue(stage.startswith("debian:12"), stage)

    def test_both_stages_use_the_one_install_script(self):
        runs = " ".join(self.of("RUN"))
        self.assertIn("install-deps.sh --build", runs)
        self.assertIn("install-deps.sh --runtime", runs)
        script = read("scripts", "install-deps.sh")
        self.assertIn("--runtime) mode=runtime", script)
        runtime = script.split("runtime_packages=(")[1].split(")")[0]
        packages = re.sub(r"#[^\n]*", "", runtime).split()
        self.assertTrue(packages)
        for package in packages:
            self.assertFalse(package.endswith("-dev"), f"runtime installs {package}")
            self.assertNotIn(package, ("build-essential", "gcc", "g++", "clang", "cmake"))

    def test_copied_sources_exist(self):
        executables = cmake_executables()
        for args in self.of("COPY"):
            words = args.split()
            from_stage = [w for w in words if w.startswith("--from=")]
            paths = [w for w in words if not w.startswith("--")]
            sources, destination = paths[:-1], paths[-1]
            self.assertTrue(destination.startswith("/") or destination in (".", "./") or
                            "/" in destination, args)
            for source in sources:
                if from_stage:
                    relative = os.path.relpath(source, "/src")
                    if relative.startswith("build/bin/"):
                        self.assertIn(os.path.basename(relative), executables, source)
                        self.assertTrue(os.path.exists(os.path.join(BIN, os.path.basename(relative))),
                                        f"{source}: not built in {BIN}")
                    elif relative.startswith("build/lib/"):
                        library = os.path.join(BIN, "..", "lib", os.path.basename(relative))
                        self.assertTrue(os.path.exists(library), f"{source}: not built")
                        self.assertEqual(destination, "/usr/local/lib/", "beside bin/, for $ORIGIN/../lib")
                    else:
                        self.assertTrue(os.path.exists(os.path.join(SOURCE, relative)), source)
                elif source != ".":
                    self.assertTrue(os.path.exists(os.path.join(SOURCE, source)), source)

    def test_binaries_find_the_icp_library_beside_them(self):
        # The image copies bin/ to /usr/local/bin and lib/ to /usr/local/lib.
        for args in self.of("COPY"):
            for source in args.split():
                if source.startswith("/src/build/bin/"):
                    binary = os.path.join(BIN, os.path.basename(source))
                    dynamic = subprocess.run(["readelf", "-d", binary], capture_output=True,
                                             text=True, check=True).stdout
                    self.assertIn("[$ORIGIN/../lib]", dynamic, binary)

    def test_runs_as_a_user_it_creates(self):
        users = self.of("USER")
        self.assertTrue(users, "a USER instruction")
        self.assertNotIn(users[-1], ("root", "0"))
        self.assertIn("useradd", " ".join(self.of("RUN")))
        self.assertIn(users[-1], " ".join(self.of("RUN")))

    def test_entrypoint_health_port_and_volume_agree(self):
        entrypoint = exec_form(self.of("ENTRYPOINT")[-1])
        self.assertEqual(entrypoint[0], "sceamd")
        arguments = dict(zip(entrypoint[1::2], entrypoint[2::2]))
        exposed = self.of("EXPOSE")[-1]
        self.assertEqual(arguments["--port"], exposed)
        self.assertEqual(arguments["--bind"], "0.0.0.0")
        self.assertEqual(arguments["--data-dir"], self.of("VOLUME")[-1])
        self.assertTrue(arguments["--web-root"].startswith(IMAGE_SHARE))
        self.assertTrue(os.path.isdir(os.path.join(SOURCE, os.path.relpath(arguments["--web-root"],
                                                                           IMAGE_SHARE))))
        health = self.of("HEALTHCHECK")[-1]
        self.assertIn(f"http://127.0.0.1:{exposed}/healthz", health)
        self.assertIn("curl", health)
        self.assertIn("curl", read("scripts", "install-deps.sh").split("build_packages=(")[0])
        spec = yaml.safe_load(read("api", "openapi.yaml"))
        self.assertIn("/healthz", spec["paths"])
        # sceamd parses the very flags (and exits: --print-config touches no data dir).
        flags = [w if not w.startswith("/") else "/tmp" for w in entrypoint[1:]]
        result = subprocess.run([os.path.join(BIN, "sceamd"), *flags, "--print-config"],
                                capture_output=True, text=True)
        self.assertEqual(result.returncode, 0, result.stderr)


class ComposeTest(unittest.TestCase):
    def setUp(self):
        self.compose = yaml.safe_load(read("docker-compose.yml"))
        self.services = self.compose["services"]
        self.docker = dict((word, args) for word, args in dockerfile_instructions())

    def test_sceamd_port_and_volume(self):
        sceamd = self.services["sceamd"]
        self.assertEqual(sceamd["build"], ".")
        ports = [str(p) for p in sceamd["ports"]]
        self.assertTrue(any(p.endswith(":" + self.docker["EXPOSE"]) for p in ports), ports)
        volume = sceamd["volumes"][0].split(":")
        self.assertIn(volume[0], self.compose["volumes"])
        self.assertEqual(volume[1], self.docker["VOLUME"])

    def test_demo_runs_the_simulator_against_sceamd(self):
        demo = self.services["demo"]
        self.assertEqual(demo["image"], self.services["sceamd"]["image"])
        self.assertEqual(demo["depends_on"]["sceamd"]["condition"], "service_healthy")
        self.assertIn("HEALTHCHECK", self.docker)
        command = demo["entrypoint"] + demo["command"]
        self.assertEqual(command[:2], ["sceam-sim", "run"])
        arguments = dict(zip(command[2::2], command[3::2]))
        self.assertEqual(arguments["--server"], f"http://sceamd:{self.docker['EXPOSE']}")
        plan = arguments["--plan"]
        self.assertTrue(plan.startswith(IMAGE_SHARE + "/examples/"), plan)
        self.assertTrue(os.path.isfile(os.path.join(SOURCE, os.path.relpath(plan, IMAGE_SHARE))),
                        plan)
        usage = help_text("sceam-sim", "run")
        for flag in flags_of(command):
            self.assertIn(flag, usage)


class DemoScriptTest(unittest.TestCase):
    def test_demo_runs_the_simulator_on_a_bundled_house(self):
        script = read("scripts", "demo.sh")
        self.assertIn("scripts/install-deps.sh", script)
        self.assertTrue(os.path.isfile(os.path.join(SOURCE, "scripts", "install-deps.sh")))
        match = re.search(r"sceam-sim run (.*)", script)
        self.assertTrue(match, "sceam-sim run in demo.sh")
        words = shlex.split(match.group(1).replace('"$url"', "http://127.0.0.1:8080"))
        arguments = dict(zip(words[::2], words[1::2]))
        self.assertEqual(arguments["--server"], "http://127.0.0.1:8080")
        self.assertTrue(os.path.isfile(os.path.join(SOURCE, arguments["--plan"])),
                        arguments["--plan"])
        usage = help_text("sceam-sim", "run")
        for flag in flags_of(words):
            self.assertIn(flag, usage)
        self.assertIn("http://127.0.0.1:8080/", script)
        self.assertIn("8080", help_text("sceamd"))


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
