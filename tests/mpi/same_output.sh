#!/usr/bin/env bash
# Usage: same_output.sh NASHGRID WORKDIR RANKS -- ARGS...
# Runs `NASHGRID ARGS...` once as one process and once under `mpirun -np K` for each K in
# RANKS (e.g. "1 2 3"), each in an empty folder of its own, and checks that the exit code,
# standard output and every file written are byte for byte those of the one process (issue 9
# part 3: the same results for every number of ranks). Exit 77 (skipped) without mpirun. Paths
# in ARGS must be absolute (each run has its own working folder).
set -uo pipefail
bin="$1"; work="$2"; ranks="$3"; shift 3
[[ "${1:-}" == "--" ]] && shift
command -v mpirun >/dev/null 2>&1 || { echo "no mpirun: skipped"; exit 77; }
# CI may run as root; one machine with fewer cores than ranks: oversubscribe.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
# no network interfaces needed between ranks of one machine (and none probed)
export OMPI_MCA_btl=self,vader OMPI_MCA_btl_vader_single_copy_mechanism=none
rm -rf "$work" && mkdir -p "$work"
run() {  # run DIR COMMAND...: stdout to DIR.stdout, exit code to DIR.code, files in DIR/
  local dir="$1"; shift
  mkdir -p "$dir"
  (cd "$dir" && "$@" >"../$(basename "$dir").stdout" 2>"../$(basename "$dir").stderr"; echo $? >"../$(basename "$dir").code")
}
run "$work/one" "$bin" "$@"
status=0
# A comparison of two failures proves nothing: the one process must succeed (or end with
# EXPECT_CODE, e.g. 3 for "not certified").
if [[ "$(cat "$work/one.code")" != "${EXPECT_CODE:-0}" ]]; then
  echo "one process: exit code $(cat "$work/one.code"), expected ${EXPECT_CODE:-0}:"; head -20 "$work/one.stderr"
  exit 1
fi
for k in $ranks; do
  run "$work/np$k" mpirun --oversubscribe -np "$k" "$bin" "$@"
  for what in code stdout; do
    if ! cmp -s "$work/one.$what" "$work/np$k.$what"; then
      echo "mpirun -np $k $*: $what differs from one process:"
      diff "$work/one.$what" "$work/np$k.$what" | head -20
      status=1
    fi
  done
  if ! diff -r "$work/one" "$work/np$k" >/dev/null; then
    echo "mpirun -np $k $*: the files written differ from one process:"
    diff -r "$work/one" "$work/np$k" | head -20
    status=1
  fi
  if [[ "$(cat "$work/np$k.code")" != "$(cat "$work/one.code")" ]]; then cat "$work/np$k.stderr" | head -20; fi
done
[[ $status == 0 ]] && echo "same exit code ($(cat "$work/one.code")), output and files for one process and mpirun -np $ranks"
exit $status
