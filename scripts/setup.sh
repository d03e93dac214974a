#!/usr/bin/env bash
# Installs every Debian 12 package hmloco needs (idempotent; root or sudo), then configures and
# builds into build/. Usage: scripts/setup.sh [--no-build]
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake pkg-config git
  libmujoco-dev libqhull-dev          # MuJoCo 2.2.2; its CMake config needs qhull
  libeigen3-dev libyaml-cpp-dev libhdf5-dev libspdlog-dev libfmt-dev
  libcli11-dev nlohmann-json3-dev libgtest-dev libpng-dev
  libosmesa6-dev ffmpeg               # headless rendering and video encoding
  python3-h5py python3-numpy          # scripts/policy_act.py (docs/policy-format.md) and its test
  python3-onnx                        # scripts/onnx_check.py (export-policy --format onnx) and its test
  libopenmpi-dev openmpi-bin          # data-parallel training (mpirun -np K hmloco train)
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo=""; [ "$(id -u)" -ne 0 ] && sudo="sudo"
  echo "setup: installing ${missing[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

[ "${1:-}" = "--no-build" ] && exit 0
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
