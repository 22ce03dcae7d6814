"""Fixtures of the Python module's tests (run by ctest: tests/python/CMakeLists.txt sets
PYTHONPATH to the built module and HEXAGLIDE_PROGRAM to the program beside it)."""
import json
import os
import subprocess

import numpy as np
import pytest

import hexaglide


@pytest.fixture(scope="session")
def robot():
    return hexaglide.Robot()


@pytest.fixture(scope="session")
def program():
    path = os.environ.get("HEXAGLIDE_PROGRAM")
    assert path and os.access(path, os.X_OK), "HEXAGLIDE_PROGRAM must name the hexaglide program"
    return path


@pytest.fixture
def run_program(program, tmp_path):
    """Runs `hexaglide ARGS --json -o TMP` and returns (its JSON, the output folder)."""

    def run(*args):
        out = tmp_path / "out"
        done = subprocess.run([program, *args, "--json", "-o", str(out)], capture_output=True, text=True)
        assert done.returncode == 0, done.stderr
        return json.loads(done.stdout), out

    return run


def read_csv(path):
    """A CSV the program wrote, as (header, rows): each field read by Python's float, which
    rounds correctly, so that the shortest text the program writes reads back bit for bit."""
    with open(path) as f:
        header = f.readline().strip().split(",")
        rows = [[float(x) for x in line.split(",")] for line in f if line.strip()]
    return header, np.array(rows)


def write_csv(path, header, rows):
    """Rows written with repr (the shortest text that reads back as the same double)."""
    with open(path, "w") as f:
        f.write(",".join(header) + "\n")
        for row in rows:
            f.write(",".join(repr(float(v)) for v in row) + "\n")


def random_reachable_poses(robot, count, seed=1):
    """`count` poses inside the workspace, from a box around the reference pose."""
    rng = np.random.default_rng(seed)
    kept = []
    while sum(len(k) for k in kept) < count:
        n = 2 * count
        q = np.column_stack([rng.uniform(-250, 250, n), rng.uniform(-250, 250, n), rng.uniform(150, 900, n),
                             rng.uniform(-0.4, 0.4, n), rng.uniform(-0.4, 0.4, n), rng.uniform(-0.6, 0.6, n)])
        _, inside = hexaglide.ik(robot, q, check=False)
        kept.append(q[inside])
    return np.concatenate(kept)[:count]
