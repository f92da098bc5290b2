#!/usr/bin/python3
"""Reads Chromium's --dump-dom of harness.html on stdin and checks the report's shape."""
import html
import json
import re
import sys

dom = sys.stdin.read()
m = re.search(r"RESULT:(.*?):END", dom, re.S)
if not m:
    print("browser check: the harness produced no result (page did not load?)")
    sys.exit(1)
data = json.loads(html.unescape(m.group(1)))
problems = []
if "error" in data:
    problems.append("harness error: " + data["error"])
sections = data.get("sections", [])
# The eight sections of the paper's reproduction, and as many more as the contents list.
if len(sections) < 8 or len(sections) != data.get("toc", len(sections)):
    problems.append(f"expected at least 8 sections, one per entry of the contents ({data.get('toc')}), "
                    f"found {len(sections)}: {[s['heading'] for s in sections]}")
viewers = data.get("viewers", [])
if not viewers:
    problems.append("no viewer of the built-ins' equilibrium paths")
for v in viewers:
    if v["error"] or v["robots"] < 2 or v["width"] <= 0:
        problems.append(f"viewer of {v['scenario']}: {v['error'] or 'not drawn'}")
figures = data.get("figures", [])
if not figures:
    problems.append("no figures")
for f in figures:
    if f["width"] <= 0 or f["height"] <= 0:
        problems.append(f"figure '{f['caption'][:60]}' has zero size")
tables = data.get("tables", [])
if not tables:
    problems.append("no tables")
for t in tables:
    if t["expect"]:
        want = t["expect"]
        got = f"{t['rows']}x{t['cols']}"
        if want != got:
            problems.append(f"table {t['id'] or '?'}: shape {got}, expected {want}")
if problems:
    print("browser check FAILED:")
    for p in problems:
        print("  - " + p)
    sys.exit(1)
print(f"browser check passed: {len(sections)} sections, {len(figures)} figures, {len(viewers)} viewers, "
      f"{len(tables)} tables ({sum(1 for t in tables if t['expect'])} with checked shapes); "
      f"screenshot in {sys.argv[1]}/report-screenshot.png")
