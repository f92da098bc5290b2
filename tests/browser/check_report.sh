#!/usr/bin/env bash
# Opens a reproduction report in headless Chromium and checks that it renders: the eight
# sections (and any more the contents list) are there, each viewer draws, every figure has a
# non-zero size, the tables have their expected shapes; writes a screenshot beside the report. Exit 77 (a skip for CTest) when no
# Chromium can be found or installed.
# Usage: tests/browser/check_report.sh REPORT_DIR
set -euo pipefail
dir="$(cd "$1" && pwd)"
report="$dir/report.html"
[ -f "$report" ] || { echo "no report at $report" >&2; exit 1; }
here="$(cd "$(dirname "$0")" && pwd)"
source "$here/chromium.sh"
harness="$dir/.browser-check.html"
cp "$here/harness.html" "$harness"
trap 'rm -rf "$chromium_profile" "$harness"' EXIT
dom="$(timeout 120 "$browser" "${chromium_flags[@]}" --virtual-time-budget=15000 --dump-dom "file://$harness" 2>/dev/null)"
timeout 120 "$browser" "${chromium_flags[@]}" --window-size=1200,5000 --hide-scrollbars \
  --screenshot="$dir/report-screenshot.png" "file://$report" >/dev/null 2>&1 || true
python3 "$here/check_dom.py" "$dir" <<<"$dom"
