"""Runs the browser tests with pytest and exits 77 (CTest's SKIP_RETURN_CODE) when every test was
skipped (Chromium or chromedriver cannot run here), so that CTest shows SKIP rather than a pass. In CI
($CI set and not "false"/"0", as CI services and .ci/run's machines set it) skipping fails instead: a CI
run must not pass without the page having been tested in a browser."""

import os
import sys

import pytest


class Outcomes:
    def __init__(self):
        self.passed = self.failed = self.skipped = 0

    def pytest_runtest_logreport(self, report):
        if report.skipped:
            self.skipped += 1
        elif report.failed:
            self.failed += 1
        elif report.when == "call":
            self.passed += 1


if __name__ == "__main__":
    outcomes = Outcomes()
    rc = pytest.main(["-q", "-rs", "-p", "no:cacheprovider", *sys.argv[1:]], plugins=[outcomes])
    if rc == 0 and outcomes.passed == 0 and outcomes.skipped > 0:
        if os.environ.get("CI", "").lower() not in ("", "0", "false"):
            print("run_browser_tests: every browser test was skipped (see above), and $CI is set: failing",
                  file=sys.stderr)
            sys.exit(1)
        sys.exit(77)
    sys.exit(int(rc))
