"""nashgrid.reproduce: the command's reproduction from Python, with the same numbers, and
Ctrl-C stopping both cleanly."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time

import nashgrid
from conftest import cli_binary, run_cli

QUICK = dict(quick=True, jobs=2)  # the settings of CTest's reproduce_quick_in_browser


def cli_numbers(tmp_path):
    """numbers.json of `nashgrid reproduce --quick --jobs 2`: the browser test's run when it
    ran before this test in the same build (CTest DEPENDS), else a run of our own."""
    tree = os.environ.get("NASHGRID_BUILD_TREE")
    made = os.path.join(tree, "reproduction-quick", "numbers.json") if tree else ""
    if made and os.path.exists(made) and os.path.getmtime(made) > os.path.getmtime(cli_binary()):
        path = made
    else:
        run_cli("reproduce", "--quick", "--quiet", "--jobs", "2", "--out", str(tmp_path / "cli"))
        path = str(tmp_path / "cli" / "numbers.json")
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def without_settings(numbers):
    # The settings hold the run time, the machine and the command line: the rest is computed.
    return {k: v for k, v in numbers.items() if k != "settings"}


def test_reproduce_equals_the_command(tmp_path):
    r = nashgrid.reproduce(tmp_path / "py", progress=False, **QUICK)
    assert r.report == tmp_path / "py" / "report.html" and r.report.stat().st_size > 0
    assert (tmp_path / "py" / "data").is_dir()
    assert r.compared > 0 and 0 <= r.differences <= r.compared
    s = r.numbers["settings"]
    assert (s["compared"], s["differences"], s["quick"], s["seeds"]) == (r.compared, r.differences, True, 3)
    assert "nashgrid.reproduce(" in r.report.read_text(encoding="utf-8")
    theirs = cli_numbers(tmp_path)
    assert theirs["settings"]["compared"] == r.compared
    assert without_settings(r.numbers) == without_settings(theirs)


def test_bad_options_raise_the_commands_error(tmp_path):
    try:
        nashgrid.reproduce(tmp_path / "bad", seeds=-1)
    except nashgrid.InputError as e:
        assert "--seeds" in str(e)
    else:
        raise AssertionError("seeds=-1 was accepted")


def interrupt(cmd, tmp_path, after=3.0, **kw):
    """Starts cmd, sends SIGINT after `after` seconds, returns (returncode, stderr, seconds
    from the signal to the end)."""
    p = subprocess.Popen(cmd, stderr=subprocess.PIPE, stdout=subprocess.PIPE, text=True, **kw)
    time.sleep(after)
    assert p.poll() is None, "ended before the signal: " + p.stderr.read()
    p.send_signal(signal.SIGINT)
    t0 = time.monotonic()
    _, err = p.communicate(timeout=300)
    return p.returncode, err, time.monotonic() - t0


def test_ctrl_c_stops_python_cleanly(tmp_path):
    out = tmp_path / "stopped"
    code = f"import nashgrid; nashgrid.reproduce({str(out)!r}, quick=True, jobs=2, progress=False)"
    rc, err, _ = interrupt([sys.executable, "-c", code], tmp_path, env=os.environ)
    assert rc != 0 and "KeyboardInterrupt" in err, err
    assert not (out / "report.html").exists()


def test_ctrl_c_stops_the_command_cleanly(tmp_path):
    out = tmp_path / "stopped-cli"
    rc, err, _ = interrupt([cli_binary(), "reproduce", "--quick", "--quiet", "--out", str(out)], tmp_path)
    assert rc == 130, (rc, err)
    # Between two sections it is "the reproduction stopped by SIGINT", inside a batch of
    # learning runs "the batch of training runs stopped by SIGINT": either way one line that
    # says what was not written.
    assert "stopped by SIGINT" in err and "report.html was not written" in err, err
    assert not (out / "report.html").exists()
