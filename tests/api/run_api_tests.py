"""Runs API test modules and prints one summary line (tests, failures, responses checked
against api/openapi.yaml). Usage: run_api_tests.py MODULE [MODULE...]"""

import sys
import unittest

import sceamd_harness


def main(modules):
    suite = unittest.defaultTestLoader.loadTestsFromNames(modules)
    result = unittest.TextTestRunner(verbosity=2, stream=sys.stdout).run(suite)
    failed = len(result.failures) + len(result.errors)
    print(f"api tests {' '.join(modules)}: {result.testsRun} run, {result.testsRun - failed} passed, "
          f"{failed} failed, {len(result.skipped)} skipped; "
          f"{sceamd_harness.CONTRACT.checked} responses checked against the contract")
    return 0 if result.wasSuccessful() else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
