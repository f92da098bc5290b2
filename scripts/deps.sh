#!/usr/bin/env bash
# Installs the Debian packages nashgrid needs, only those that are missing.
# Usage: scripts/deps.sh [extra-package ...]
set -euo pipefail
packages=(
  build-essential cmake pkg-config git
  libgmp-dev libyaml-cpp-dev libcli11-dev libfmt-dev nlohmann-json3-dev
  coinor-libclp-dev libgfortran-12-dev
  libgtest-dev libgmock-dev libbenchmark-dev librapidcheck-dev
  lrslib gnuplot-nox
  libopenmpi-dev openmpi-bin
  pybind11-dev python3-dev python3-numpy python3-pytest python3-typing-extensions python3-cloudpickle python3-venv
  "$@"
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then exit 0; fi
echo "nashgrid: installing missing packages: ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
