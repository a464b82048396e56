# Shared by the pytest suites of the Python package. CTest (tests/CMakeLists.txt) runs them with the
# interpreter the package was built for, PYTHONPATH=build/python, and the paths below.
import json
import math
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ["TPTDG_SOURCE_DIR"])
CLI = os.environ["TPTDG_CLI"]
# The two-player examples in the plane, the team ones (examples/team-*.yaml) and the 3-D ones
# (examples/*-3d.yaml, test_space.py).
EXAMPLES = sorted(str(p) for p in (SOURCE_DIR / "examples").glob("*.yaml")
                  if "manifest" not in p.name and not p.name.startswith("team-") and not p.stem.endswith("-3d"))
TEAM_EXAMPLES = sorted(str(p) for p in (SOURCE_DIR / "examples").glob("team-*.yaml"))
SPACE_EXAMPLES = sorted(str(p) for p in (SOURCE_DIR / "examples").glob("*-3d.yaml"))


def run_cli(*args):
    """tptdg-figure ARGS: (exit code, stdout, stderr)."""
    r = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True, check=False)
    return r.returncode, r.stdout, r.stderr


def cli_json(*args):
    code, out, err = run_cli(*args, "--format", "json")
    assert code == 0, err
    return json.loads(out)


def as_cli_json(value):
    """`value` with non-finite floats as None, the way the CLI's JSON writes them."""
    if isinstance(value, dict):
        return {k: as_cli_json(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [as_cli_json(v) for v in value]
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


@pytest.fixture(params=EXAMPLES, ids=[pathlib.Path(p).stem for p in EXAMPLES])
def example(request):
    return request.param
