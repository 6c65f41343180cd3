#!/usr/bin/env bash
# Installs the Debian packages serl needs (only those missing), then configures and builds.
# Sourced by scripts/main-job.sh and scripts/test.sh; run as root or with sudo available.
set -euo pipefail

SERL_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
SERL_BUILD="${SERL_BUILD:-$SERL_ROOT/build}"

serl_packages=(
  build-essential cmake pkg-config
  libeigen3-dev libceres-dev libnlopt-cxx-dev libode-dev
  libboost-dev libboost-program-options-dev libboost-math-dev
  catch2 libyaml-cpp-dev libbenchmark-dev gnuplot-nox
  libopenmpi-dev openmpi-bin slurm-wlm munge
  python3-dev pybind11-dev python3-pybind11 python3-numpy python3-pytest
)

# Commands that another distribution of them may already provide (e.g. a Node.js that brings
# its own npm): the package is installed only when the command is missing.
declare -A serl_commands=([node]=nodejs [npm]=npm)

serl_install_missing() {
  local missing=()
  for p in "${serl_packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  for c in "${!serl_commands[@]}"; do
    command -v "$c" >/dev/null || missing+=("${serl_commands[$c]}")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "serl: installing ${missing[*]}"
  local sudo=()
  [ "$(id -u)" -ne 0 ] && sudo=(sudo)
  "${sudo[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# ONNX Runtime for the check of exported ONNX models: npm's onnxruntime-node (its Linux binaries
# ship inside the package; --ignore-scripts skips an extra download that is not needed).
serl_install_onnxruntime() {
  local dir="$SERL_ROOT/.deps/npm"
  [ -f "$dir/node_modules/onnxruntime-node/package.json" ] && return 0
  echo "serl: installing onnxruntime-node (npm) into $dir"
  mkdir -p "$dir"
  (cd "$dir" && npm install --ignore-scripts --no-audit --no-fund --silent onnxruntime-node@1)
}

serl_build() {
  cmake -S "$SERL_ROOT" -B "$SERL_BUILD" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$SERL_BUILD" -j "$(nproc)"
}

serl_install_missing
serl_install_onnxruntime
serl_build
