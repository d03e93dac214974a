#!/usr/bin/env bash
# Sets up (packages + build), then the main job on its default config: train a blind walking
# policy on flat ground (configs/train/flat.yaml, ~10 minutes on 2 cores), evaluate it, render a
# video and plot the training curves. Then the shipped policies, which took longer to train than
# a demo has: the flat walker on the plane and the terrain walker on a slope, evaluated and
# rendered, so a newcomer sees a robot walk and climb. Extra arguments go to `hmloco train`
# (e.g. --set ppo.max_iterations=1800 for the full flat recipe: walking, ~40 minutes here).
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

# The shipped walkers (docs/benchmarks.md has their runs).
shipped="$run_dir/shipped"
build/hmloco eval --checkpoint assets/policies/flat_walk.h5 --episodes 20 --out "$shipped/flat_walk"
build/hmloco render --checkpoint assets/policies/flat_walk.h5 --out "$shipped/flat_walk.mp4" \
  --seconds 10 --strip "$shipped/flat_walk_strip.png"
# A pyramid slope rising 0.3 on a one-tile map (renders fast), where the terrain walker climbs
# (2 % falls in the five-column 500-episode suite; 15 cm stairs up still 13 %, stairs down
# 12 %, docs/benchmarks.md "Stage 11").
slope=(--set terrain.types=[slope_up] --set terrain.num_levels=1 --set terrain.slope_rise_min=0.3
       --set terrain.slope_rise_max=0.3 --set terrain.curriculum=false --set "terrain.type_shares=[]")
build/hmloco eval --checkpoint assets/policies/terrain_walk.h5 --episodes 20 \
  --out "$shipped/terrain_walk_slope" "${slope[@]}"
build/hmloco render --checkpoint assets/policies/terrain_walk.h5 --out "$shipped/terrain_walk.mp4" \
  --seconds 10 --strip "$shipped/terrain_walk_strip.png" "${slope[@]}"
echo
echo "Everything is in $run_dir:"
ls -1 "$run_dir"
