#!/usr/bin/env bash
# The EDS modality ablation of docs/results.md at a scale that fits the 2-core machine: one
# dataset from the scripted walk, both autoencoders (stage 1), four reconstructors (stage 2:
# fused, depth only, LiDAR only, fused with the edge-aware loss), each evaluated on the test
# split. Every step is an ordinary hmloco subcommand; this script only chains them.
#
#   scripts/eds_results.sh [OUT_DIR]        (default runs/eds-results)
#   SAMPLES=32000 AE_EPOCHS=8 EDS_EPOCHS=120 scripts/eds_results.sh    a larger run
#
# Writes OUT_DIR/dataset.h5, ae-{depth,lidar}/, eds-{fused,depth,lidar,fused-edge}/ and
# eval-<name>.json (the eval-eds --json object), and prints one summary line per model.
set -euo pipefail
cd "$(dirname "$0")/.."

HMLOCO=${HMLOCO:-build/hmloco}
OUT=${1:-runs/eds-results}
SAMPLES=${SAMPLES:-8000}
AE_EPOCHS=${AE_EPOCHS:-4}
EDS_EPOCHS=${EDS_EPOCHS:-60}
EDGE_WEIGHT=${EDGE_WEIGHT:-0.02}
mkdir -p "$OUT"

if [ ! -f "$OUT/dataset.h5" ]; then
  "$HMLOCO" dataset --out "$OUT/dataset.h5" --samples "$SAMPLES"
fi
for modality in depth lidar; do
  if [ ! -f "$OUT/ae-$modality/autoencoder_$modality.h5" ]; then
    "$HMLOCO" pretrain-ae --modality "$modality" --dataset "$OUT/dataset.h5" \
      --out "$OUT/ae-$modality" --set autoencoder.epochs="$AE_EPOCHS"
  fi
done

train() {  # name modalities [--set ...]
  local name=$1 modalities=$2
  shift 2
  if [ ! -f "$OUT/eds-$name/eds_model.h5" ]; then
    "$HMLOCO" train-eds --dataset "$OUT/dataset.h5" --modalities "$modalities" \
      --depth-ae "$OUT/ae-depth/autoencoder_depth.h5" \
      --lidar-ae "$OUT/ae-lidar/autoencoder_lidar.h5" \
      --out "$OUT/eds-$name" --set eds.epochs="$EDS_EPOCHS" "$@"
  fi
  "$HMLOCO" eval-eds --model "$OUT/eds-$name/eds_model.h5" --dataset "$OUT/dataset.h5" \
    --split test --out "$OUT/eds-$name/eval" --json > "$OUT/eval-$name.json"
}
train fused depth,lidar
train depth depth
train lidar lidar
train fused-edge depth,lidar --set eds.loss.edge_weight="$EDGE_WEIGHT"

for name in fused depth lidar fused-edge; do
  printf '%-11s ' "$name"
  grep -o '"\(mae_cm\|rmse_cm\|p95_cm\|edge_mae_cm\)": *[0-9.]*' "$OUT/eval-$name.json" |
    tr '\n' ' '
  echo
done
