# SPDX-License-Identifier: GPL-3.0-or-later
"""Shared fixtures: the `hodt` program (HODT_CLI, set by ctest) and the project's data."""
import json
import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ.get("HODT_SOURCE_DIR",
                                     pathlib.Path(__file__).resolve().parents[2]))
CLI = os.environ.get("HODT_CLI")


@pytest.fixture(scope="session")
def source_dir():
    return SOURCE


@pytest.fixture(scope="session")
def cli():
    """run(args...) -> (exit code, parsed JSON or None, stderr) of the hodt program."""
    if not CLI:
        pytest.skip("HODT_CLI is not set (ctest sets it)")

    def run(*args):
        p = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True)
        out = json.loads(p.stdout) if p.returncode == 0 and p.stdout.strip() else None
        return p.returncode, out, p.stderr
    return run
