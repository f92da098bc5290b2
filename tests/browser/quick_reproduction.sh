#!/usr/bin/env bash
# CTest: runs `nashgrid reproduce --quick` and checks the report in headless Chromium.
# Usage: tests/browser/quick_reproduction.sh NASHGRID_BINARY OUT_DIR
set -euo pipefail
bin="$1"; out="$2"
rm -rf "$out"
"$bin" reproduce --quick --quiet --jobs 2 --out "$out"
for f in report.html numbers.json; do [ -s "$out/$f" ] || { echo "missing $out/$f"; exit 1; }; done
# The numbers behind the fidelity claims (issue 15), checked before the browser part (which
# is skipped where no Chromium is installed).
python3 - "$out/numbers.json" <<'PY'
import json, sys
n = json.load(open(sys.argv[1]))
problems = []
q = [t for t in n["thresholds"] if t["param"] == "q"]
rep = q[0]["stage_sets"]["repeated_state"] if q else {}
if not any("(NE, NW)" in c["vanished"] and c["exact"] == "1/101" for c in rep.get("changes", [])):
    problems.append("no repeated-state equilibrium (NE, NW) at (5,4) that leaves at q = 1/101")
rows = [c for c in n["paper_comparisons"] if "held]" in c["what"] and "robot 2" in c["what"]]
if len(rows) != 1 or "1/101" not in rows[0]["ours"]:
    problems.append("robot 2's computed q threshold is not beside the published one")
for name, algos in n["compare"].items():
    for a in algos:
        if not 0 <= a["converged_share"] <= 1 or a["nash_conv_ci95_bootstrap"][0] < 0:
            problems.append(f"{name} {a['algorithm']}: share or NashConv interval out of range")
# More robots (issue 11): the three-robot built-ins certified, and Nash-Q learned to NashConv ~0.
for name in ("drones-3", "passage-3"):
    e = n["more_robots"][name].get(name, {})
    if not e.get("certified"):
        problems.append(f"{name}: no certified exact analysis in the report")
    for a in e.get("learning", []):
        if a["algorithm"] == "nashq" and not a["nash_conv_max"] <= 1e-6:
            problems.append(f"{name}: Nash-Q's learned NashConv is {a['nash_conv_max']}, not ~0")
    if not any(a["algorithm"] == "nashq" for a in e.get("learning", [])):
        problems.append(f"{name}: no Nash-Q learning in the report")
if problems:
    print("numbers.json check FAILED:\n  - " + "\n  - ".join(problems))
    sys.exit(1)
PY
exec bash "$(dirname "$0")/check_report.sh" "$out"
