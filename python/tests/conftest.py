"""Shared fixtures of the Python tests: the CLI of the same build, the shipped problems.

ctest sets GAITCYCLE_CLI (the built gaitcycle), GAITCYCLE_PROBLEMS (problems/) and
PYTHONPATH (build/python); run by hand from the repository's top:
    PYTHONPATH=build/python /usr/bin/python3 -m pytest python/tests
"""

import json
import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
CLI = os.environ.get("GAITCYCLE_CLI", str(ROOT / "build" / "gaitcycle"))
PROBLEMS = Path(os.environ.get("GAITCYCLE_PROBLEMS", str(ROOT / "problems")))


class CliRun:
    def __init__(self, process):
        self.returncode = process.returncode
        self.stdout = process.stdout
        self.stderr = process.stderr

    @property
    def json(self):
        return json.loads(self.stdout)

    @property
    def error(self):
        """The one line on stderr."""
        lines = self.stderr.strip().splitlines()
        assert len(lines) == 1, self.stderr
        return lines[0]


def run_cli(*args, check=True):
    """Runs the built CLI; with check, expects exit 0."""
    process = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True,
                             timeout=600)
    if check:
        assert process.returncode == 0, (args, process.stderr)
    return CliRun(process)


def without_timing(value):
    """A JSON value with its wall-clock figures (seconds, rates) removed: everything else
    must equal bit for bit."""
    timing = {"seconds", "points_per_second", "points_per_second_per_thread"}
    if isinstance(value, dict):
        return {k: without_timing(v) for k, v in value.items() if k not in timing}
    if isinstance(value, list):
        return [without_timing(v) for v in value]
    return value


@pytest.fixture(scope="session")
def problems():
    assert Path(CLI).exists(), f"no CLI at {CLI} (build first, or set GAITCYCLE_CLI)"
    return PROBLEMS


@pytest.fixture(scope="session")
def simplest(problems):
    return str(problems / "simplest.json")
