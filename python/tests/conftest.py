"""Shared helpers of the Python tests (run by CTest: python/CMakeLists.txt)."""

from __future__ import annotations

import json
import os
import subprocess
from fractions import Fraction

import pytest


def cli_binary() -> str:
    path = os.environ.get("NASHGRID_BINARY")
    if not path or not os.path.exists(path):
        pytest.skip("NASHGRID_BINARY (the built nashgrid command) is not set")
    return path


def run_cli(*args: str, check: bool = True) -> subprocess.CompletedProcess:
    """Runs the nashgrid command; returns the completed process (text output)."""
    p = subprocess.run([cli_binary(), *args], capture_output=True, text=True, timeout=600)
    if check and p.returncode != 0:
        raise AssertionError(f"nashgrid {' '.join(args)} failed ({p.returncode}): {p.stderr}")
    return p


def cli_json(*args: str):
    return json.loads(run_cli(*args).stdout)


def exact(text: str) -> Fraction:
    return Fraction(text)


def source_dir() -> str:
    d = os.environ.get("NASHGRID_SOURCE_DIR")
    if d:
        return d
    return os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
