#!/usr/bin/env python3
"""The closed-loop table of docs/results.md: terrain suites of scripts/terrain_eval.sh, one per
(policy, heightmap source), side by side. Per suite: falls on each terrain tile, the falls pooled
over the six terrain tiles with their 95 % Wilson interval, the mean linear / angular tracking
error over those tiles, and the closed-loop heightmap error (mean over the tiles of eval's
heightmap_mae_cm / heightmap_bias_cm: prediction - ground truth, 0 for the ground truth).
Prints a markdown table.

Usage: scripts/closed_loop_table.py LABEL=SUITE_DIR [LABEL=SUITE_DIR ...]
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from terrain_compare import TILES, load, wilson  # noqa: E402

SHORT = {"stairs_up_15cm": "st. up", "stairs_down_15cm": "st. down", "slope_up_0.3": "sl. up",
         "slope_down_0.3": "sl. down", "boxes_15cm": "boxes", "rough_8cm": "rough"}


def row(label, suite):
    tiles = [t for t in TILES if t in suite]
    if not tiles:
        raise SystemExit(f"{label}: no terrain tile's eval.json")
    falls = [round(suite[t]["fall_rate"] * suite[t]["episodes"]) for t in tiles]
    episodes = sum(suite[t]["episodes"] for t in tiles)
    lo, hi = wilson(sum(falls), episodes)
    mean = lambda key: sum(suite[t][key] for t in tiles) / len(tiles)  # noqa: E731
    per_tile = " | ".join(f"{100 * suite[t]['fall_rate']:.0f}" if t in suite else "-"
                          for t in TILES)
    return (f"| {label} | {per_tile} | {100 * sum(falls) / episodes:.0f} % [{100 * lo:.0f}, "
            f"{100 * hi:.0f}] | {mean('lin_vel_error'):.3f} | {mean('ang_vel_error'):.3f} | "
            f"{mean('heightmap_mae_cm'):.2f} / {mean('heightmap_bias_cm'):+.2f} |")


def main():
    if len(sys.argv) < 2:
        raise SystemExit(__doc__)
    print("| policy / heightmap source | " + " | ".join(f"falls {SHORT[t]} %" for t in TILES) +
          " | falls, six tiles [95 % CI] | lin. error m/s | ang. error rad/s | "
          "heightmap MAE / bias cm |")
    print("|---" * (len(TILES) + 5) + "|")
    for arg in sys.argv[1:]:
        label, _, directory = arg.partition("=")
        if not directory:
            raise SystemExit(f"expected LABEL=SUITE_DIR, got '{arg}'")
        print(row(label, load(directory)))


if __name__ == "__main__":
    main()
