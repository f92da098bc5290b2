#!/usr/bin/env bash
# CTest: installs the build into a temporary prefix, then builds and runs a separate project
# that finds it with find_package(nashgrid) and links nashgrid::equilibrium alone, builds
# docs/equilibrium.md's example against it, compiles every installed header, and checks that
# the internal headers are not installed.
# Usage: tests/cmake_consumer/check_install.sh BUILD_DIR
set -euo pipefail
build="$1"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
here="$(cd "$(dirname "$0")" && pwd)"
(cd "$tmp/prefix/include" && find nashgrid -name '*.h' | sort | sed 's/.*/#include <&>/') > "$tmp/all_headers.cc"
cmake -S "$here" -B "$tmp/build" -DCMAKE_PREFIX_PATH="$tmp/prefix" \
  -DNASHGRID_EXAMPLE="$here/../../examples/solve_four_ways.cc" -DNASHGRID_ALL_HEADERS="$tmp/all_headers.cc" >/dev/null
cmake --build "$tmp/build" >/dev/null
"$tmp/build/consumer"
"$tmp/build/solve_four_ways" >/dev/null
# What is not part of the public interface is not installed.
for internal in analysis/test_games.h report/reproduction_context.h equilibrium/lex_dictionary.h equilibrium/mask_map.h equilibrium/polytope_form.h equilibrium/lemke_howson_workspace.h equilibrium/vertex_search.h; do
  if [ -e "$tmp/prefix/include/nashgrid/$internal" ]; then echo "installed an internal header: $internal" >&2; exit 1; fi
done
test -x "$tmp/prefix/bin/nashgrid"
echo "installed package found and linked: OK"
