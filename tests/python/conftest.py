"""Fixtures of the Python package's tests: the command-line tool, whose C++ results the
package must reproduce bit for bit (PERPGYRO_CLI, set by ctest)."""

import io
import os
import subprocess

import numpy as np
import pytest


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("PERPGYRO_CLI")
    if not path:
        pytest.skip("PERPGYRO_CLI is not set (ctest sets it to the built tool)")

    def run(*args, check=True):
        r = subprocess.run([path, *map(str, args)], capture_output=True)
        if check and r.returncode != 0:
            raise AssertionError(f"perpgyro {' '.join(map(str, args))}: exit {r.returncode}: "
                                 f"{r.stderr.decode()}")
        return r

    return run


def read_csv(data):
    """A CSV of the tool: header and columns; numbers parsed exactly (shortest round-trip text),
    text columns kept as str."""
    lines = data.decode().splitlines()
    header = lines[0].split(",")
    rows = [line.split(",") for line in lines[1:]]
    columns = {}
    for j, name in enumerate(header):
        cells = [r[j] for r in rows]
        try:
            columns[name] = np.array([float(c) for c in cells])
        except ValueError:
            columns[name] = np.array(cells, dtype=object)
    return columns


def same(a, b):
    """Equal bit for bit, NaN where NaN."""
    a, b = np.asarray(a), np.asarray(b)
    return a.shape == b.shape and np.array_equal(a, b, equal_nan=True)
