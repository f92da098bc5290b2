#!/usr/bin/python3
"""Soak test of `nashgrid analyze` (issue 10, item 17): random small scenarios (random maps
with walls, 2 or 3 robots, random starts and goals, rewards, rules, discounts and --set
overrides), each analyzed under a time limit. Every case must end within it with

  exit 0 and a certificate that is exact or an epsilon bound (never "violated"),
  exit 3 (a selection rule without a stationary point, named), or
  exit 2 with a one-line "nashgrid: error:" message (bad or degenerate input),

never a crash, a hang, an internal error, a non-finite number or a message of several lines.
Usage: analyze_soak.py NASHGRID_BINARY [--cases N] [--seed S] [--timeout SECONDS] [--keep DIR]
A failing case's scenario file is kept (in --keep, default a temporary folder) and named."""

from __future__ import annotations

import argparse
import json
import math
import os
import random
import subprocess
import sys
import tempfile
import time
from fractions import Fraction


def random_scenario(rng: random.Random, k: int, max_robots: int) -> tuple[str, list[str]]:
    """(YAML text, --set overrides) of a random scenario; k numbers the case."""
    robots = 3 if rng.random() < 0.25 else 2
    robots = min(robots, max_robots)
    w, h = rng.randint(2, 4), rng.randint(2, 4 if robots == 2 else 3)
    cells = [(r, c) for r in range(h) for c in range(w)]
    rng.shuffle(cells)
    need = 2 * robots
    if len(cells) < need:
        w, h = 3, 3
        cells = [(r, c) for r in range(h) for c in range(w)]
        rng.shuffle(cells)
    grid = [["." for _ in range(w)] for _ in range(h)]
    starts, goals = cells[:robots], cells[robots : 2 * robots]
    for i, (r, c) in enumerate(starts):
        grid[r][c] = "abc"[i]
    for i, (r, c) in enumerate(goals):
        grid[r][c] = "ABC"[i]
    for r, c in cells[2 * robots :]:
        if rng.random() < 0.2:
            grid[r][c] = "#"
    pogema = "\n".join("    " + "".join(row) for row in grid)
    goal = rng.choice([1, 10, 100, rng.randint(1, 1000)])
    rules = {
        "blocked_moves": rng.choice(["unavailable", "stay"]),
        "stay_action": rng.choice(["true", "false"]),
        "collide_in_goals": rng.choice(["true", "false"]),
        "swap": rng.choice(["pass", "collide"]),
        "end": rng.choice(["first", "all"]),
    }
    lines = [
        f"name: soak-{k}",
        "topology:",
        "  type: square",
        "  pogema: |",
        pogema,
    ]
    lines += [
        "parameters:",
        f"  g: {goal}",
        "rules: {" + ", ".join(f"{a}: {b}" for a, b in rules.items()) + "}",
        "rewards: {goal: g, other_goal: %s, collision: %s, step: %s}"
        % (rng.choice(["0", "g/2", "-g/4"]), rng.choice(["-1", "-10", "0", "-1/3"]), rng.choice(["0", "-1", "-1/100"])),
        f"discount: {rng.choice(['0.5', '0.9', '0.95', '0.99', '1/3'])}",
    ]
    sets = []
    if rng.random() < 0.3:
        sets.append(f"g={rng.choice(['50', '7/3', '0.125'])}")
    if rng.random() < 0.2:
        sets.append(f"discount={rng.choice(['0.8', '99/100'])}")
    return "\n".join(lines) + "\n", sets


last_code = [None]  # the exit code of the last case, for the summary


def check(binary: str, path: str, sets: list[str], timeout: float) -> str | None:
    """None if the case ended as promised, else what went wrong."""
    cmd = [binary, "analyze", path, "--format", "json", "--quiet"]
    for s in sets:
        cmd += ["--set", s]
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        last_code[0] = "timeout"
        return f"no answer within {timeout} s"
    last_code[0] = p.returncode
    err = p.stderr.strip()
    if p.returncode == 2:
        if not err.startswith("nashgrid: error:") or "\n" in err:
            return f"exit 2 without a one-line error: {err!r}"
        if "internal" in err.lower():
            return f"internal error: {err}"
        return None
    if p.returncode not in (0, 3):
        return f"exit {p.returncode}: {err[-400:]!r}"
    try:
        out = json.loads(p.stdout, parse_constant=lambda c: (_ for _ in ()).throw(ValueError(c)))
    except ValueError as e:
        return f"output is not finite JSON ({e}): {p.stdout[:200]!r}"
    cert = out.get("certificate", {})
    status = cert.get("status")
    if p.returncode == 0 and status not in ("exact", "approximate"):
        return f"exit 0 with certificate {status!r}"
    if status == "violated" and p.returncode != 3:  # exit 3: the rule's values are no fixed point
        return "certificate violated"
    if status == "approximate":
        try:
            eps = float(Fraction(str(cert.get("epsilon"))))
        except (ValueError, ZeroDivisionError):
            eps = math.nan
        if not math.isfinite(eps) or eps < 0:
            return f"approximate certificate without a finite epsilon: {cert}"
    if p.returncode == 3 and "no stationary point" not in err and "no fixed point" not in err:
        return f"exit 3 without saying which rule has no fixed point: {err[-300:]!r}"
    return None


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("binary")
    ap.add_argument("--cases", type=int, default=40)
    ap.add_argument("--seed", type=int, default=20261221)
    ap.add_argument("--timeout", type=float, default=30)
    ap.add_argument("--keep")
    ap.add_argument("--max-robots", type=int, default=3)
    a = ap.parse_args()
    keep = a.keep or tempfile.mkdtemp(prefix="nashgrid-soak-")
    os.makedirs(keep, exist_ok=True)
    rng = random.Random(a.seed)
    failures, codes, slow = [], {}, []
    for k in range(a.cases):
        text, sets = random_scenario(rng, k, a.max_robots)
        path = os.path.join(keep, f"soak-{k}.yaml")
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
        t0 = time.monotonic()
        problem = check(a.binary, path, sets, a.timeout)
        seconds = time.monotonic() - t0
        if seconds > 10 and not problem:
            slow.append(f"case {k} took {seconds:.0f} s (exit {last_code[0]}; kept: {path})")
        if problem:
            failures.append(f"case {k} ({path} {' '.join('--set ' + s for s in sets)}): {problem}")
        elif seconds <= 10:
            os.remove(path)
        codes[str(last_code[0])] = codes.get(str(last_code[0]), 0) + 1
    print(
        f"{a.cases} random scenarios analyzed (seed {a.seed}): {len(failures)} failed; exit codes "
        + ", ".join(f"{c}: {n}" for c, n in sorted(codes.items()))
    )
    # A soak where nothing is solved tests nothing: most random rooms must be analyzed.
    if codes.get("0", 0) < a.cases // 2:
        failures.append(f"only {codes.get('0', 0)} of {a.cases} cases were analyzed (exit 0)")
    for f in failures:
        print("  " + f)
    for s in slow:  # not a failure (it ended), but worth a look
        print("  slow: " + s)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
