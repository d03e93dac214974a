#!/usr/bin/env bash
# Sets up (packages + build), then the main job on its default config: train a blind walking
# policy on flat ground (configs/train/flat.yaml, ~10 minutes on 2 cores), evaluate it, render a
# video and plot the training curves. Extra arguments go to `hmloco train` (e.g.
# --set ppo.max_iterations=1800 for the full recipe: walking, ~40 minutes here).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
export OMP_WAIT_POLICY=passive
run_dir="runs/demo-$(date +%Y%m%d-%H%M%S)"
build/hmloco train --config configs/train/flat.yaml --run-dir "$run_dir" "$@"
build/hmloco eval --checkpoint "$run_dir/checkpoint.h5" --episodes 20 --json | tee "$run_dir/eval_summary.json"
build/hmloco render --checkpoint "$run_dir/checkpoint.h5" --out "$run_dir/rollout.mp4" --seconds 10 \
  --strip "$run_dir/rollout_strip.png"
build/hmloco plot "$run_dir"
echo
echo "Everything is in $run_dir:"
ls -1 "$run_dir"
