#!/usr/bin/env bash
# Ranks candidate policies on the two tiles the terrain walker falls on most: stairs up and down
# with 15 cm risers, five columns wide (as TERRAIN_COLUMNS=5 scripts/terrain_eval.sh), on the
# env and terrain seed SEED. Writes OUT/<candidate>/stairs_{up,down}_15cm/eval.json (a candidate
# already evaluated there is skipped, so an interrupted ranking resumes) and prints a table
# ranked by the falls on both tiles, with 95 % intervals.
# A selection is only as honest as its seeds: rank on one seed, rank the best few again on a
# second, and report the winner on a third that no ranking used (docs/benchmarks.md, "Snapshot
# averaging and selection").
# Usage: scripts/stairs_select.sh OUT_DIR SEED EPISODES POLICY.h5 [POLICY.h5 ...]
# (the candidate's name is <parent dir>_<file stem>; HMLOCO=path/to/hmloco picks another binary)
set -euo pipefail
cd "$(dirname "$0")/.."
out=$1 seed=$2 episodes=$3
shift 3
export OMP_WAIT_POLICY=passive
for policy in "$@"; do
  name=$(basename "$(dirname "$policy")")_$(basename "$policy" .h5)
  [[ -f $out/$name/stairs_down_15cm/eval.json ]] && continue
  for dir in up down; do
    "${HMLOCO:-build/hmloco}" eval --checkpoint "$policy" --episodes "$episodes" \
      --out "$out/$name/stairs_${dir}_15cm" \
      --set terrain.mode=curriculum --set terrain.curriculum=false --set "terrain.type_shares=[]" \
      --set "terrain.types=[stairs_$dir,stairs_$dir,stairs_$dir,stairs_$dir,stairs_$dir]" \
      --set terrain.step_min=0.15 --set terrain.step_max=0.15 \
      --set env.seed="$seed" --set terrain.seed="$seed" > /dev/null
  done
done
python3 - "$out" <<'PY'
import json, math, os, sys
out = sys.argv[1]

def wilson(k, n, z=1.96):
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return 100 * (centre - half), 100 * (centre + half)

rows = []
for name in sorted(os.listdir(out)):
    falls = []
    for tile in ("stairs_up_15cm", "stairs_down_15cm"):
        path = os.path.join(out, name, tile, "eval.json")
        if not os.path.exists(path):
            break
        episodes = json.load(open(path))["per_episode"]
        falls.append((sum(e["fell"] for e in episodes), len(episodes)))
    if len(falls) == 2:
        rows.append((falls[0][0] + falls[1][0], name, falls))
print("| candidate | stairs up | stairs down | both [95 % CI] |")
print("|---|---|---|---|")
for total, name, ((up, n_up), (down, n_down)) in sorted(rows):
    lo, hi = wilson(total, n_up + n_down)
    print(f"| {name} | {up} / {n_up} | {down} / {n_down} | "
          f"{100 * total / (n_up + n_down):.1f} % [{lo:.1f}, {hi:.1f}] |")
PY
