#!/usr/bin/env python3
"""Runs a command on a private X server (xvfb-run -a) for the window tests.

Exit code 77 (ctest SKIP_RETURN_CODE) when xvfb-run is not installed. Sets SALAMANDER_REQUIRE_DISPLAY so
that the window tests fail, rather than skip, when the display they were given does not work.
"""
import os
import shutil
import subprocess
import sys

SKIP = 77


def main() -> int:
    if len(sys.argv) < 2:
        print("usage: run_under_xvfb.py COMMAND [ARGS...]", file=sys.stderr)
        return 2
    xvfb_run = shutil.which("xvfb-run")
    if xvfb_run is None:
        print("SKIPPED: xvfb-run is not installed (Debian: xvfb); the window tests need an X server")
        return SKIP
    environment = dict(os.environ, SALAMANDER_REQUIRE_DISPLAY="1")
    # 24-bit screen: the swapchain formats Salamander prefers (B8G8R8A8) need a 24/32-bit visual.
    command = [xvfb_run, "-a", "-s", "-screen 0 1280x720x24", *sys.argv[1:]]
    return subprocess.call(command, env=environment)


if __name__ == "__main__":
    sys.exit(main())
