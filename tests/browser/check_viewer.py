#!/usr/bin/python3
"""Checks what viewer_harness.html saw in headless Chromium against nashgrid's own answers.

Usage: check_viewer.py DIR < dumped-dom
DIR holds the pages, <page>.analyze.json (nashgrid analyze --format json of the start state),
<page>.drag.json (the same for the dragged state, written by check_viewer.sh after a first
pass), <page>.episodes.jsonl (the recorded episodes) and <page>.png (a screenshot)."""
import html
import json
import os
import re
import struct
import sys
import zlib

def result_of(dom):
    m = re.search(r"RESULT:(.*?):END", dom, re.S)
    if not m:
        return None
    return json.loads(html.unescape(m.group(1)))

def path_cells(analysis):
    """The equilibrium path of the first listed state, as lists of cell labels per step."""
    return [step["state"].split(",") for step in analysis["states"][0]["path"]]

def png_is_drawn(path):
    """True when the PNG has real content: several colours and a share of non-white pixels."""
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        return False, "not a PNG"
    pos, idat, width, height, bpp = 8, b"", 0, 0, 4
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            bpp = {2: 3, 6: 4, 0: 1, 4: 2}.get(colour, 4)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw = zlib.decompress(idat)
    stride = width * bpp + 1
    # Filter bytes make exact pixels hard without decoding; rows with filter 0 (none) or
    # the mix of byte values is enough to tell a blank page from a drawn one.
    values = set(raw[i] for i in range(0, len(raw), 7))
    nonwhite = sum(1 for i in range(0, len(raw), 13) if raw[i] not in (0, 255))
    share = nonwhite / max(1, len(raw) // 13)
    ok = len(values) > 20 and share > 0.005
    return ok, f"{width}x{height}, {len(values)} distinct byte values, {100 * share:.1f}% non-blank samples"

def main():
    folder = sys.argv[1]
    data = result_of(sys.stdin.read())
    problems = []
    if data is None:
        print("viewer check: the harness produced no result (page did not load?)")
        return 1
    summary = []
    for rec in data:
        page = rec["page"]
        stem = os.path.splitext(page)[0]
        if "error" in rec:
            problems.append(f"{page}: harness error {rec['error']}")
            continue
        if rec["resources"]:
            problems.append(f"{page}: loaded resources from outside the page: {rec['resources']}")
        if rec["map"]["width"] <= 0 or rec["map"]["cells"] == 0:
            problems.append(f"{page}: the map is not drawn ({rec['map']})")
        for v in rec["views"]:
            if v.get("error"):
                problems.append(f"{page}: viewer error {v['error']}")
                continue
            checked = 0
            analysis_file = os.path.join(folder, stem + ".analyze.json")
            if os.path.exists(analysis_file):
                want = path_cells(json.load(open(analysis_file)))
                got = [s["cells"] for s in v.get("path", [])]
                if got != want:
                    problems.append(f"{page}: robots along the path {got}, analyze says {want}")
                for k, s in enumerate(v.get("path", [])):
                    if k + 1 < len(want) and s["arrows"] == 0 and want[k] != want[k + 1]:
                        problems.append(f"{page}: step {k} moves robots but draws no arrow")
                    if k + 1 < len(want) and (s["tables"] == 0 or s["chosen"] == 0):
                        problems.append(f"{page}: step {k} shows no Nash Q table with the chosen equilibrium")
                checked += len(got)
            drag_file = os.path.join(folder, stem + ".drag.json")
            if v.get("dragged") and os.path.exists(drag_file):
                want = path_cells(json.load(open(drag_file)))
                got = [s["cells"] for s in v["dragged"]["steps"]]
                if got != want:
                    problems.append(f"{page}: after the drag to {v['dragged']['state']}: {got}, analyze says {want}")
                checked += len(got)
            episodes_file = os.path.join(folder, stem + ".episodes.jsonl")
            if os.path.exists(episodes_file):
                lines = [json.loads(l) for l in open(episodes_file) if l.strip()]
                if len(lines) != len(v["episodes"]):
                    problems.append(f"{page}: {len(v['episodes'])} episodes in the page, {len(lines)} in the file")
                for e, got in zip(lines, v["episodes"]):
                    want = [e["start"]] + [s["next"] for s in e["steps"]]
                    cells = [s["cells"] for s in got]
                    if cells != want:
                        problems.append(f"{page}: episode {e['episode']} drawn as {cells[:5]}..., file says {want[:5]}...")
                    for k, s in enumerate(e["steps"]):
                        n_out = got[k]["random"]
                        if n_out and got[k]["drawn"] != 1:
                            problems.append(f"{page}: episode step {k} is random but no outcome is marked drawn")
                    checked += len(cells)
            summary.append(f"{page} [{v['scenario']}]: {checked} frames checked")
        shot = os.path.join(folder, stem + ".png")
        if os.path.exists(shot):
            ok, why = png_is_drawn(shot)
            if not ok:
                problems.append(f"{page}: screenshot looks blank ({why})")
            else:
                summary.append(f"{page}: screenshot {why}")
        together = f"; {len(data)} pages opening at once" if len(data) > 1 else ""
        summary.append(f"{page}: opened in {rec['openMs']:.0f} ms{together} (navigation start to laid out; "
                       f"its script {rec['scriptMs']:.0f} ms; {rec['sinceHarnessMs']:.0f} ms since the harness began)")
    if problems:
        print("viewer check FAILED:")
        for p in problems:
            print("  - " + p)
        return 1
    print("viewer check passed:")
    for s in summary:
        print("  " + s)
    return 0

if __name__ == "__main__":
    sys.exit(main())
