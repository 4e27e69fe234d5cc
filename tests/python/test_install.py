"""`cmake --install --component python` puts the package where a virtual environment made with
--system-site-packages imports it (PERPGYRO_BUILD_DIR, set by ctest)."""

import os
import subprocess
import sys

import pytest


def test_install_into_a_venv(tmp_path):
    build = os.environ.get("PERPGYRO_BUILD_DIR")
    if not build:
        pytest.skip("PERPGYRO_BUILD_DIR is not set (ctest sets it)")
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", "--system-site-packages",
                    str(venv)], check=True)
    subprocess.run(["cmake", "--install", build, "--component", "python", "--prefix", str(venv)],
                   check=True, capture_output=True)
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    r = subprocess.run([str(venv / "bin" / "python"), "-c",
                        "import perpgyro; print(perpgyro.__file__); "
                        "print(perpgyro.sweep([0.0]).omega[0, 0])"],
                       capture_output=True, text=True, env=env, cwd=str(tmp_path))
    assert r.returncode == 0, r.stderr
    where, value = r.stdout.split()
    # the paper's clamped set, first branch at rest (the tool's value, to its 1e-12)
    assert where.startswith(str(venv)) and abs(float(value) / 33.6849702772427 - 1) < 1e-11
