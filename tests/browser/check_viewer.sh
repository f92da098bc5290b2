#!/usr/bin/env bash
# CTest: writes viewer pages (every built-in; a random episode from simulate; a train run's
# episodes and learned Q; a graph; three robots; a 32x32 map with a 1,000-step episode), opens them in headless
# Chromium from file:// with every network request refused, drives them (step through the
# equilibrium path, drag a robot, step through each episode) and checks the DOM against
# `nashgrid analyze` and the episode files; checks that screenshots are not blank; prints
# how long the 32x32 page takes to open. Exit 77 (a skip) without Chromium.
# Usage: tests/browser/check_viewer.sh NASHGRID_BINARY OUT_DIR
set -euo pipefail
bin="$1"; out="$2"
here="$(cd "$(dirname "$0")" && pwd)"
source "$here/chromium.sh"
rm -rf "$out"; mkdir -p "$out"; out="$(cd "$out" && pwd)"
pages=()
for s in paper-1 paper-2 hu-wellman-gg1 hu-wellman-gg2; do
  "$bin" view "$s" --out "$out/$s.html" 2>/dev/null
  "$bin" analyze "$s" --format json >"$out/$s.analyze.json"
  pages+=("$s.html")
done
# A random episode where barriers make steps random, and a learning run with its Q.
"$bin" simulate hu-wellman-gg2 --episodes 3 --seed 5 --record-episodes 3 \
  --record-file "$out/gg2-random.episodes.jsonl" >/dev/null
"$bin" view hu-wellman-gg2 --episodes "$out/gg2-random.episodes.jsonl" --out "$out/gg2-random.html" 2>/dev/null
cp "$out/hu-wellman-gg2.analyze.json" "$out/gg2-random.analyze.json"
"$bin" train paper-2 --steps 3000 --seed 3 --quiet --record-episodes 2 --out "$out/train-paper-2" >/dev/null 2>&1
cp "$out/train-paper-2/episodes.jsonl" "$out/paper-2-learned.episodes.jsonl"
"$bin" view paper-2 --episodes "$out/paper-2-learned.episodes.jsonl" --learned "$out/train-paper-2/q.json" \
  --out "$out/paper-2-learned.html" 2>/dev/null
cp "$out/paper-2.analyze.json" "$out/paper-2-learned.analyze.json"
# A graph topology (equilibrium and drag) and three robots (an episode, no equilibrium).
examples="$here/../../docs/viewer-examples"
"$bin" view "$examples/graph.yaml" --out "$out/graph.html" 2>/dev/null
"$bin" analyze "$examples/graph.yaml" --format json >"$out/graph.analyze.json"
echo "$examples/graph.yaml" >"$out/graph.scenario"  # what analyze --state is given for the drag
"$bin" simulate "$examples/three.yaml" --episodes 2 --seed 4 --record-episodes 2 \
  --record-file "$out/three.episodes.jsonl" >/dev/null
"$bin" view "$examples/three.yaml" --equilibrium none --episodes "$out/three.episodes.jsonl" \
  --out "$out/three.html" 2>/dev/null
pages+=(gg2-random.html paper-2-learned.html graph.html three.html)

cp "$here/viewer_harness.html" "$out/harness.html"
list="$(IFS=,; echo "${pages[*]}")"
timeout 120 "$browser" "${chromium_flags[@]}" --dump-dom "file://$out/harness.html?pages=$list" >"$out/dom.html" 2>/dev/null
# The states the harness dragged robot 1 to: ask analyze for their paths.
python3 - "$out" "$bin" <<'PY'
import html, json, re, subprocess, sys, os
out, binary = sys.argv[1], sys.argv[2]
m = re.search(r"RESULT:(.*?):END", open(os.path.join(out, "dom.html")).read(), re.S)
if m:
    for rec in json.loads(html.unescape(m.group(1))):
        for v in rec.get("views", []):
            if v.get("dragged"):
                stem = os.path.splitext(rec["page"])[0]
                named = os.path.join(out, stem + ".scenario")
                scenario = open(named).read().strip() if os.path.exists(named) else v["scenario"]
                with open(os.path.join(out, stem + ".drag.json"), "w") as f:
                    subprocess.run([binary, "analyze", scenario, "--state", v["dragged"]["state"],
                                    "--format", "json"], stdout=f, check=True)
PY
# Screenshots: voxel floors, hexagons, and squares with three robots.
for p in paper-1.html paper-2.html three.html; do
  timeout 60 "$browser" "${chromium_flags[@]}" --window-size=1300,900 --hide-scrollbars \
    --screenshot="$out/${p%.html}.png" "file://$out/$p" >/dev/null 2>&1 || true
done
python3 "$here/check_viewer.py" "$out" <"$out/dom.html"

# The page of a 32x32 map with a 1,000-step random episode, opened twice.
python3 - "$out/open32.yaml" <<'PY'
import sys
rows = [" ".join(f"c{r}_{c}" for c in range(32)) for r in range(32)]
yaml = "name: open32\ntopology:\n  type: square\n  map: |\n" + "".join("    " + r + "\n" for r in rows)
yaml += "robots:\n  - {start: c0_0, goals: c31_31}\n  - {start: c0_31, goals: c31_0}\n"
open(sys.argv[1], "w").write(yaml)
PY
"$bin" simulate "$out/open32.yaml" --episodes 1 --max-steps 1000 --seed 1 --record-episodes 1 \
  --record-file "$out/open32.episodes.jsonl" >/dev/null
"$bin" view "$out/open32.yaml" --equilibrium none --episodes "$out/open32.episodes.jsonl" --out "$out/open32.html" 2>/dev/null
for run in 1 2; do
  dom32="$(timeout 120 "$browser" "${chromium_flags[@]}" --dump-dom "file://$out/harness.html?pages=open32.html" 2>/dev/null)"
  python3 "$here/check_viewer.py" "$out" <<<"$dom32" | sed "s/^/run $run: /"
done
ls -l "$out/open32.html" | awk '{print "open32.html: " $5 " bytes"}'
