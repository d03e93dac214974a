#!/usr/bin/env bash
# Sets up (packages + build) and runs the whole test suite with CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
export OMP_WAIT_POLICY=passive
ctest --test-dir build --output-on-failure -j"$(nproc)" --timeout 600
