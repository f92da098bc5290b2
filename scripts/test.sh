#!/usr/bin/env bash
# The whole test suite: installs missing packages, builds, runs every test, then builds and
# runs the suite again under AddressSanitizer + UndefinedBehaviorSanitizer, then runs each
# libFuzzer target of fuzz/ for a bounded time (NASHGRID_FUZZ_SECONDS each, default 30).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
# Chromium is only for the browser check of the report; without it that test is skipped.
scripts/deps.sh chromium || echo "nashgrid: chromium could not be installed; the browser test will be skipped" >&2
jobs="$(nproc)"
echo "== format check (clang-format with the repository's .clang-format)"
scripts/check_format.sh
echo "== release build and tests"
scripts/build.sh build -DNASHGRID_TESTS=ON -DNASHGRID_BENCH=ON
ctest --test-dir build -j "$jobs" --output-on-failure --timeout 600
echo "== sanitizer build (ASan + UBSan) and tests"
scripts/build.sh build-asan -DNASHGRID_SANITIZE=ON -DNASHGRID_TESTS=ON -DNASHGRID_BENCH=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  NASHGRID_SANITIZED=1 ctest --test-dir build-asan -j "$jobs" --output-on-failure --timeout 1200
echo "== fuzz targets (clang, libFuzzer + ASan + UBSan): each parser for ${NASHGRID_FUZZ_SECONDS:-30} s"
scripts/deps.sh clang-14 libclang-rt-14-dev
scripts/fuzz.sh "${NASHGRID_FUZZ_SECONDS:-30}" build-fuzz
