#!/usr/bin/env bash
# CTest: the code block that follows "<!-- example: FILE -->" in a docs page is FILE, byte for
# byte, so the page never shows an example that does not build.
# Usage: tests/docs_example.sh PAGE.md FILE
set -euo pipefail
page="$1" file="$2"
name="$(basename "$file")"
block="$(awk -v tag="<!-- example: $name -->" '
  $0 == tag { found = 1; next }
  found == 1 && /^```/ { if (inside) exit; inside = 1; next }
  inside { print }' "$page")"
if [ -z "$block" ]; then echo "$page: no code block after <!-- example: $name -->" >&2; exit 1; fi
if ! diff <(printf '%s\n' "$block") "$file" >/dev/null; then
  echo "$page: the example differs from $file (copy the file into the page):" >&2
  diff <(printf '%s\n' "$block") "$file" >&2 || true
  exit 1
fi
echo "$page shows $name as it is: OK"
