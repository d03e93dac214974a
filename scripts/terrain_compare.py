#!/usr/bin/env python3
"""Compares two terrain suites of scripts/terrain_eval.sh (policy A against baseline B): per
terrain the fall rate and the linear / angular tracking errors with their 95 % intervals, whether
the intervals separate (a difference beyond the episode-count noise), and over the terrain tiles
the relative reduction (B - A) / B of each, the paper's comparison, and how far the robots that
lasted the whole episode (the survivors) got on each tile (a walker can avoid falls by not climbing).
Prints markdown tables.

Usage: scripts/terrain_compare.py A_DIR B_DIR [--labels A,B] [--paper 70.1,25.0,17.2]
"""
import argparse
import json
import os

TILES = ["stairs_up_15cm", "stairs_down_15cm", "slope_up_0.3", "slope_down_0.3", "boxes_15cm",
         "rough_8cm"]
ORDER = TILES + ["flat_tiles"]


def load(directory):
    out = {}
    for name in ORDER:
        path = os.path.join(directory, name, "eval.json")
        if os.path.exists(path):
            with open(path) as f:
                out[name] = json.load(f)
    return out


def wilson(k, n, z=1.96):
    """95 % Wilson interval of k successes in n trials."""
    if n == 0:
        return (0.0, 1.0)
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * ((p * (1 - p) / n + z * z / (4 * n * n)) ** 0.5) / d
    return (max(0.0, c - h), min(1.0, c + h))


def separated(a, b):
    """True when the two 95 % intervals do not overlap."""
    return a[1] < b[0] or b[1] < a[0]


def survivors_distance(j):
    """Mean distance (m) and count of the episodes that ended neither in a fall nor off the
    terrain, i.e. ran the full length: terrain_eval.sh's "survivors" column, by the same rule."""
    d = [e["distance_m"] for e in j["per_episode"] if not e["fell"] and not e["off_terrain"]]
    return (sum(d) / len(d) if d else float("nan"), len(d))


def cell(j, key, scale=1.0, unit=""):
    lo, hi = j[key + "_ci95"]
    return f"{scale * j[key]:.{0 if scale == 100 else 2}f}{unit} [{scale * lo:.{0 if scale == 100 else 2}f}, {scale * hi:.{0 if scale == 100 else 2}f}]"


def main():
    p = argparse.ArgumentParser()
    p.add_argument("a")
    p.add_argument("b")
    p.add_argument("--labels", default="A,B")
    p.add_argument("--paper", default="70.1,25.0,17.2",
                   help="the paper's relative reductions: falls, linear, angular error (%%)")
    args = p.parse_args()
    la, lb = args.labels.split(",")
    a, b = load(args.a), load(args.b)
    names = [n for n in ORDER if n in a and n in b]
    print(f"| terrain | fall rate {la} | fall rate {lb} | sep. | lin. error {la} (m/s) | "
          f"lin. error {lb} | sep. | ang. error {la} (rad/s) | ang. error {lb} | sep. |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    yes = lambda x: "yes" if x else "no"
    for n in names:
        ja, jb = a[n], b[n]
        row = [n, cell(ja, "fall_rate", 100, " %"), cell(jb, "fall_rate", 100, " %"),
               yes(separated(ja["fall_rate_ci95"], jb["fall_rate_ci95"])),
               cell(ja, "lin_vel_error"), cell(jb, "lin_vel_error"),
               yes(separated(ja["lin_vel_error_ci95"], jb["lin_vel_error_ci95"])),
               cell(ja, "ang_vel_error"), cell(jb, "ang_vel_error"),
               yes(separated(ja["ang_vel_error_ci95"], jb["ang_vel_error_ci95"]))]
        print("| " + " | ".join(row) + " |")
    tiles = [n for n in TILES if n in names]
    paper = [float(x) for x in args.paper.split(",")]
    print()
    print(f"| over the {len(tiles)} terrain tiles (mean) | {la} | {lb} | relative reduction | paper |")
    print("|---|---|---|---|---|")
    for (key, label, fmt), ref in zip([("fall_rate", "fall rate", "{:.0%}"),
                                       ("lin_vel_error", "linear error (m/s)", "{:.3f}"),
                                       ("ang_vel_error", "angular error (rad/s)", "{:.3f}")], paper):
        ma = sum(a[n][key] for n in tiles) / len(tiles)
        mb = sum(b[n][key] for n in tiles) / len(tiles)
        red = 100 * (mb - ma) / mb if mb > 0 else float("nan")
        print(f"| {label} | {fmt.format(ma)} | {fmt.format(mb)} | {red:.1f} % | {ref:.1f} % |")
    print()
    print(f"| 20 s survivors' distance (m) | {la} | {lb} |")
    print("|---|---|---|")
    for n in names:
        (da, ka), (db, kb) = survivors_distance(a[n]), survivors_distance(b[n])
        print(f"| {n} | {da:.2f} ({ka} episodes) | {db:.2f} ({kb} episodes) |")
    # The fall rates pooled over the tiles' episodes, with their intervals.
    pooled = []
    for runs in (a, b):
        falls = sum(round(runs[n]["fall_rate"] * runs[n]["episodes"]) for n in tiles)
        episodes = sum(runs[n]["episodes"] for n in tiles)
        pooled.append((falls, episodes, wilson(falls, episodes)))
    (fa, na, ca), (fb, nb, cb) = pooled
    print()
    print(f"Pooled over the tiles: {la} {fa}/{na} falls = {100*fa/na:.0f} % [{100*ca[0]:.0f}, "
          f"{100*ca[1]:.0f}], {lb} {fb}/{nb} = {100*fb/nb:.0f} % [{100*cb[0]:.0f}, "
          f"{100*cb[1]:.0f}]: {'separated' if separated(ca, cb) else 'the intervals overlap'}.")


if __name__ == "__main__":
    main()
