#!/usr/bin/env bash
# The closed-loop results of docs/results.md (issue 12) at a scale that fits the 2-core machine:
# two perception datasets (the scripted walk with per-episode base-height and pitch jitter, and
# one recorded with the terrain walker itself), one pair of autoencoders (on the walk), four
# reconstructors (on the walk; on the policy's data; on the policy's data with 4 noisy depth
# copies; on the policy's data with the edge-aware loss), eval-eds of each on both test splits,
# and the terrain suite of POLICY with every heightmap source: ground truth, the paper's 2 cm
# noise, each EDS (clean depth), and the policy-data EDSs fed noisy depth. Every step is an
# ordinary hmloco subcommand.
#
#   scripts/closed_loop_results.sh [POLICY] [OUT_DIR] [EPISODES]
#       (defaults assets/policies/terrain_walk.h5, runs/closed-loop, 20)
#   SUITES_ONLY=1 scripts/closed_loop_results.sh POLICY OUT      another policy on the same EDSs
#   SUITES="gt eds-policy" ...       only these suites (default: all seven below)
#   EDS_MODELS="walk policy" ...     only these reconstructors (default: all four)
#   DAGGER_SAMPLES="8000 16000" ...  DAgger rounds, one per entry (default none): POLICY records
#                                    that many frames while it walks on the previous round's EDS
#                                    (round 1: the policy-data one), and reconstructor dagger<k>
#                                    is trained on that recording alone; suites eds-dagger<k>
#   RECORD_ENVS=14 ...               envs of the policy recordings (default 7, one per type)
#
# Prints the closed-loop table (scripts/closed_loop_table.py). Steps whose output exists are
# skipped, so an interrupted run continues where it stopped.
set -euo pipefail
cd "$(dirname "$0")/.."
HMLOCO=${HMLOCO:-build/hmloco}
export HMLOCO OMP_WAIT_POLICY=passive
POLICY=${1:-assets/policies/terrain_walk.h5}
OUT=${2:-runs/closed-loop}
EPISODES=${3:-20}
# A policy-driven recording puts env i on terrain type i % types (the training env's columns), so
# it takes one env per type of configs/perception/dataset.yaml (7): with fewer, stairs and boxes
# are never recorded (`hmloco dataset` refuses that).
record_envs=(--set env.num_envs="${RECORD_ENVS:-7}")
TAG=$(basename "$POLICY" .h5)
mkdir -p "$OUT"

if [ -z "${SUITES_ONLY:-}" ]; then
  [ -f "$OUT/dataset_walk.h5" ] || "$HMLOCO" dataset --out "$OUT/dataset_walk.h5" --samples 8000 \
    --set dataset.walk.height_jitter=0.05 --set dataset.walk.pitch_jitter=0.05
  [ -f "$OUT/dataset_policy.h5" ] || "$HMLOCO" dataset --out "$OUT/dataset_policy.h5" \
    --samples 8000 --checkpoint "$POLICY" "${record_envs[@]}"
  for m in depth lidar; do
    [ -f "$OUT/ae-$m/autoencoder_$m.h5" ] || "$HMLOCO" pretrain-ae --modality "$m" \
      --dataset "$OUT/dataset_walk.h5" --out "$OUT/ae-$m" --set autoencoder.epochs=4
  done
  train() {  # name dataset [--set ...]
    local name=$1 data=$2
    shift 2
    [ -f "$OUT/eds-$name/eds_model.h5" ] || "$HMLOCO" train-eds --dataset "$OUT/dataset_$data.h5" \
      --modalities depth,lidar --depth-ae "$OUT/ae-depth/autoencoder_depth.h5" \
      --lidar-ae "$OUT/ae-lidar/autoencoder_lidar.h5" --out "$OUT/eds-$name" "$@"
    for d in walk policy $([[ $data == walk || $data == policy ]] || echo "$data"); do
      [ -s "$OUT/eval-eds-$name-on-$d.json" ] || "$HMLOCO" eval-eds --model "$OUT/eds-$name/eds_model.h5" --dataset "$OUT/dataset_$d.h5" \
        --split test --out "$OUT/eds-$name/eval-on-$d" --json > "$OUT/eval-eds-$name-on-$d.json"
    done
  }
  models=" ${EDS_MODELS:-walk policy policy-noisy policy-edge} "
  [[ $models != *" walk "* ]] || train walk walk
  [[ $models != *" policy "* ]] || train policy policy
  [[ $models != *" policy-noisy "* ]] || train policy-noisy policy --set eds.depth_noise_copies=4
  [[ $models != *" policy-edge "* ]] || train policy-edge policy --set eds.loss.edge_weight=0.05
  previous=eds-policy round=0
  for samples in ${DAGGER_SAMPLES:-}; do
    round=$((round + 1))
    [ -f "$OUT/dataset_policy_eds$round.h5" ] || "$HMLOCO" dataset \
      --out "$OUT/dataset_policy_eds$round.h5" --samples "$samples" --checkpoint "$POLICY" \
      "${record_envs[@]}" \
      --set heightmap.source=eds --set heightmap.eds_env_share=1 \
      --set heightmap.eds_model="$OUT/$previous/eds_model.h5"
    train "dagger$round" "policy_eds$round"
    previous=eds-dagger$round
  done
fi

SUITES=${SUITES:-gt noisy2cm eds-walk eds-policy eds-policy-edge eds-policy-noisydepth eds-policy-noisy-noisydepth}
suite() {  # name [--set ...]
  local name=$1
  shift
  [[ " $SUITES " == *" $name "* ]] || return 0
  [ -f "$OUT/$TAG-$name/flat_tiles/eval.json" ] ||
    scripts/terrain_eval.sh "$POLICY" "$OUT/$TAG-$name" "$EPISODES" "$@" > /dev/null
}
eds=(--set heightmap.source=eds --set heightmap.eds_env_share=1)
# Every source is set in full: a policy trained on another source keeps it in its config.
suite gt --set heightmap.source=ground_truth
suite noisy2cm --set heightmap.source=noisy --set heightmap.noise.std=0.02 \
  --set heightmap.noise.offset_std=0
suite eds-walk "${eds[@]}" --set heightmap.eds_model="$OUT/eds-walk/eds_model.h5"
suite eds-policy "${eds[@]}" --set heightmap.eds_model="$OUT/eds-policy/eds_model.h5"
suite eds-policy-edge "${eds[@]}" --set heightmap.eds_model="$OUT/eds-policy-edge/eds_model.h5"
for k in 1 2 3 4; do
  suite "eds-dagger$k" "${eds[@]}" --set heightmap.eds_model="$OUT/eds-dagger$k/eds_model.h5"
done
for m in policy policy-noisy; do
  suite "eds-$m-noisydepth" "${eds[@]}" --set heightmap.eds_model="$OUT/eds-$m/eds_model.h5" \
    --set sensors.depth_noise.closed_loop=true
done
declare -A label=([gt]="ground truth" [noisy2cm]="noisy 2 cm" [eds-walk]="EDS (walk data)"
  [eds-policy]="EDS (policy data)" [eds-policy-noisydepth]="EDS (policy data), noisy depth"
  [eds-policy-noisy-noisydepth]="EDS (policy data, noisy copies), noisy depth"
  [eds-policy-edge]="EDS (policy data, edge-aware loss)")
for k in 1 2 3 4; do label[eds-dagger$k]="EDS (DAgger round $k)"; done
rows=()
for name in $SUITES; do rows+=("$TAG / ${label[$name]}=$OUT/$TAG-$name"); done
scripts/closed_loop_table.py "${rows[@]}"
