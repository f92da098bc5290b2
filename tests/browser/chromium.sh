# Sourced by the browser checks: finds Chromium (exit 77, a skip for CTest, when there is
# none), makes a fresh profile (removed on exit) and sets `browser` and `chromium_flags`:
# headless, no background traffic, file:// pages may read files beside them, and no network
# at all (no DNS, a proxy that refuses everything), so a page that reached out would fail.
browser=""
for b in chromium chromium-browser google-chrome; do
  if command -v "$b" >/dev/null 2>&1; then browser="$(command -v "$b")"; break; fi
done
if [ -z "$browser" ]; then
  echo "SKIP: Chromium is not installed (scripts/deps.sh chromium installs it); nothing checked in a browser" >&2
  exit 77
fi
chromium_profile="$(mktemp -d)"
trap 'rm -rf "$chromium_profile"' EXIT
chromium_flags=(--headless --no-sandbox --disable-gpu --disable-quic --no-first-run
                --disable-background-networking --disable-component-update --disable-sync
                --disable-dev-shm-usage --user-data-dir="$chromium_profile" --allow-file-access-from-files
                "--host-resolver-rules=MAP * ~NOTFOUND" --proxy-server=127.0.0.1:9)
