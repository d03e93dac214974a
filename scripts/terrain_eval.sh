#!/usr/bin/env bash
# Evaluates a policy on the terrain walker's suite, one terrain type at one difficulty each
# (docs/terrain.md): stairs up and down with 15 cm risers, slopes rising 0.3, boxes 15 cm, rough
# 8 cm, and the flat tile type; 20 episodes of 20 s each by default. Writes OUT/<terrain>/eval.json
# and prints a markdown table (fall rate with its 95 % interval, falls of robots that were
# climbing or descending the second before, how far the robots that lasted 20 s got from their
# spawn point, tracking errors).
# Usage: scripts/terrain_eval.sh POLICY.h5 OUT_DIR [EPISODES] [--set ...]
# (HMLOCO=path/to/hmloco picks another binary, e.g. a copy that a rebuild cannot replace mid-run)
# TERRAIN_COLUMNS=N lays N columns of the terrain side by side (default 1: one 8 m tile wide,
# where about half the robots walk off the map before 20 s and end as off-terrain truncations;
# with 5, 40 m wide, most stay on their terrain for the whole episode, so a fall rate is per
# 20 s on it).
set -euo pipefail
cd "$(dirname "$0")/.."
policy=$1 out=$2 episodes=${3:-20}
shift $(( $# >= 3 ? 3 : 2 ))
export OMP_WAIT_POLICY=passive
declare -A suite=(
  [stairs_up_15cm]="terrain.types=[stairs_up] terrain.step_min=0.15 terrain.step_max=0.15"
  [stairs_down_15cm]="terrain.types=[stairs_down] terrain.step_min=0.15 terrain.step_max=0.15"
  [slope_up_0.3]="terrain.types=[slope_up] terrain.slope_rise_min=0.3 terrain.slope_rise_max=0.3"
  [slope_down_0.3]="terrain.types=[slope_down] terrain.slope_rise_min=0.3 terrain.slope_rise_max=0.3"
  [boxes_15cm]="terrain.types=[boxes] terrain.box_min=0.15 terrain.box_max=0.15"
  [rough_8cm]="terrain.types=[rough] terrain.rough_min=0.08 terrain.rough_max=0.08"
  [flat_tiles]="terrain.types=[flat]"
)
order=(stairs_up_15cm stairs_down_15cm slope_up_0.3 slope_down_0.3 boxes_15cm rough_8cm flat_tiles)
columns=${TERRAIN_COLUMNS:-1}
for name in "${order[@]}"; do
  sets=(--set terrain.mode=curriculum --set terrain.curriculum=false --set "terrain.type_shares=[]")
  for kv in ${suite[$name]}; do
    if [[ $kv == terrain.types=* ]]; then  # the type, repeated once per column
      type=${kv#terrain.types=[}
      type=${type%]}
      kv="terrain.types=[$(printf "$type,%.0s" $(seq "$columns") | sed 's/,$//')]"
    fi
    sets+=(--set "$kv")
  done
  "${HMLOCO:-build/hmloco}" eval --checkpoint "$policy" --episodes "$episodes" --out "$out/$name" \
    "${sets[@]}" "$@" > /dev/null 2> "$out.$name.log" || { cat "$out.$name.log"; exit 1; }
  rm -f "$out.$name.log"
done
python3 - "$out" "${order[@]}" <<'PY'
import json, sys
out, names = sys.argv[1], sys.argv[2:]
print("| terrain | episodes | fall rate [95 % CI] | falls climbing / descending | off terrain | "
      "20 s survivors' distance (m) | lin. error m/s | ang. error rad/s |")
print("|---|---|---|---|---|---|---|---|")
for n in names:
    j = json.load(open(f"{out}/{n}/eval.json"))
    lo, hi = j["fall_rate_ci95"]
    rows = j["per_episode"]
    # The terrain under the base rose / fell more than 5 cm over the second before the fall's
    # last one (the last second is the fall itself: a robot tumbling back down the steps it was
    # climbing reads as descending there). Evaluations written before that field: the last.
    rise = lambda r: r.get("rise_second_before_m", r["rise_last_s_m"])
    climbing = sum(r["fell"] and rise(r) > 0.05 for r in rows)
    descending = sum(r["fell"] and rise(r) < -0.05 for r in rows)
    survivors = [r["distance_m"] for r in rows if not r["fell"] and not r["off_terrain"]]
    distance = f"{sum(survivors) / len(survivors):.2f}" if survivors else "-"
    print(f"| {n} | {j['episodes']} | {100*j['fall_rate']:.0f} % [{100*lo:.0f}, {100*hi:.0f}] | "
          f"{climbing} / {descending} | {j['off_terrain']} | {distance} | "
          f"{j['lin_vel_error']:.3f} | {j['ang_vel_error']:.3f} |")
PY
