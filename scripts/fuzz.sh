#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ (clang, -fsanitize=fuzzer,address,undefined) and runs
# each for a bounded time on its seed corpus: fuzz/corpus/<target>/ plus scenarios/ (scenario),
# tests/data/nfg/ (nfg) and checkpoints the target writes itself (checkpoint).
# Usage: scripts/fuzz.sh [SECONDS per target, default 60] [BUILD_DIR, default build-fuzz] [TARGET...]
# Exit 1 on any finding: a crash, a sanitizer report (leaks included), an input that runs more
# than 10 s (a hang) or needs more than 2 GB; the input is kept in BUILD_DIR/findings/.
# libFuzzer's random choices start from NASHGRID_FUZZ_SEED (default 1): the same run each time.
set -euo pipefail
cd "$(dirname "$0")/.."
secs="${1:-60}"
dir="$(realpath -m "${2:-build-fuzz}")"
shift $(($# > 2 ? 2 : $#))
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(nfg expression scenario checkpoint)
cxx="${NASHGRID_FUZZ_CXX:-clang++-14}"
launcher=()
if command -v ccache >/dev/null 2>&1; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S . -B "$dir" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=RelWithDebInfo "${launcher[@]}" \
  -DNASHGRID_FUZZ=ON -DNASHGRID_TESTS=OFF -DNASHGRID_BENCH=OFF -DNASHGRID_PYTHON=OFF >/dev/null
cmake --build "$dir" -j "${NASHGRID_BUILD_JOBS:-$(nproc)}" --target "${targets[@]/#/fuzz_}"
mkdir -p "$dir/findings" "$dir/run"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:allocator_may_return_null=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
failed=()
for t in "${targets[@]}"; do
  corpus="$dir/corpus/$t"
  mkdir -p "$corpus"
  [ -d "fuzz/corpus/$t" ] && cp -n fuzz/corpus/"$t"/* "$corpus"/ 2>/dev/null || true
  case "$t" in
    scenario) cp -n scenarios/*.yaml scenarios/maps/*.yaml "$corpus"/ 2>/dev/null || true ;;
    nfg) cp -n tests/data/nfg/*.nfg "$corpus"/ 2>/dev/null || true ;;
    checkpoint) NASHGRID_FUZZ_WRITE_SEEDS="$corpus" "$dir/fuzz/fuzz_$t" ;;
  esac
  echo "== fuzz_$t for ${secs} s ($(ls "$corpus" | wc -l) inputs in $corpus)"
  # In an empty folder: a scenario that imports a relative file finds nothing of ours.
  if (cd "$dir/run" && "$dir/fuzz/fuzz_$t" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 \
        -malloc_limit_mb=2048 -max_len=16384 -seed="${NASHGRID_FUZZ_SEED:-1}" -print_final_stats=1 \
        -artifact_prefix="$dir/findings/$t-" "$corpus") >"$dir/fuzz_$t.log" 2>&1; then
    grep -E "^(stat::number_of_executed_units|stat::peak_rss_mb)" "$dir/fuzz_$t.log" | tr '\n' ' '; echo
  else
    failed+=("$t")
    tail -40 "$dir/fuzz_$t.log"
    echo "nashgrid: fuzz_$t found a problem; the input is in $dir/findings/ (log $dir/fuzz_$t.log)" >&2
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "nashgrid: fuzzing failed for: ${failed[*]}" >&2
  exit 1
fi
