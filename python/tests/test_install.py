"""The README's Python steps on this machine: a virtual environment that sees the system's
NumPy, ``pip install --no-build-isolation ./python`` (offline: --no-index), then the
done-when one-liner from outside the source tree. The module is taken from this build
folder (setup.py builds only the target _nashgrid there, already up to date) unless
NASHGRID_TEST_PIP_FRESH=1, which lets setup.py configure and build a folder of its own (the
fresh-machine path; minutes)."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

from conftest import source_dir

ONE_LINER = "import nashgrid; print(nashgrid.solve([[3,0],[5,1]], [[3,5],[0,1]], method='all'))"


def test_pip_install_into_a_venv(tmp_path):
    build = os.environ.get("NASHGRID_BUILD_TREE")
    fresh = os.environ.get("NASHGRID_TEST_PIP_FRESH") == "1"
    if not build and not fresh:
        pytest.skip("NASHGRID_BUILD_TREE (the CMake build folder) is not set")
    try:
        import venv  # noqa: F401
        import ensurepip  # noqa: F401
    except ImportError:
        if os.environ.get("CI", "").lower() == "true":
            raise
        pytest.skip("python3-venv is not installed")
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME")}
    env["NASHGRID_BUILD_DIR"] = str(tmp_path / "cmake") if fresh else build
    env["PIP_DISABLE_PIP_VERSION_CHECK"] = "1"
    env["PIP_NO_INPUT"] = "1"
    venv_dir = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", str(venv_dir)], check=True, env=env)
    py = str(venv_dir / "bin" / "python")
    pip = subprocess.run(
        [py, "-m", "pip", "install", "--no-build-isolation", "--no-index", os.path.join(source_dir(), "python")],
        capture_output=True,
        text=True,
        env=env,
        cwd=tmp_path,
        timeout=1800,
    )
    assert pip.returncode == 0, pip.stdout[-3000:] + pip.stderr[-3000:]
    run = subprocess.run([py, "-c", ONE_LINER], capture_output=True, text=True, env=env, cwd=tmp_path)
    assert run.returncode == 0, run.stderr
    assert run.stdout == "[Equilibrium(strategies=[[0, 1], [0, 1]], payoffs=[1, 1])]\n"
    where = subprocess.run([py, "-c", "import nashgrid; print(nashgrid.__file__)"], capture_output=True,
                           text=True, env=env, cwd=tmp_path)
    assert str(venv_dir) in where.stdout, where.stdout
