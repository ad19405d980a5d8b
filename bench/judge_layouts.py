#!/usr/bin/env python3
"""Writes the layouts that judge the planner (issue 20): nothing in the code is tuned on them.

    judge_layouts.py OUT_DIR

writes OUT_DIR/{clusters,crossing,team8,wide}.yaml, deterministic (the seed below is fixed):
- clusters: 3 UAVs, 12 targets in two groups at opposite corners of a 150 m square, so that a
  partition by distance alone leaves one UAV between the groups with little to do;
- crossing: 4 UAVs, 12 targets on straight roads that cross the whole 200 m square edge to edge,
  so that every target leaves every UAV's neighbourhood in turn;
- team8: 8 UAVs, 40 targets on a 200 m square (each UAV's share about figure 9's);
- wide: figure 9's team and camera on a region four times as large (200 m square), 5 targets.
Every layout keeps figure 9's UAV limits, camera, uncertainty and estimation settings and
Algorithm 3 as the scenario's algorithm, but the default avoidance (keep_apart: figure 9 keeps
the paper's rule for reproducing the paper); the planner's comparison sets `algorithm=` on the command line.
"""
import argparse
import math
import pathlib
import random

COMMON = """duration: 500
dt: 0.1
seed: 1
terrain: {kind: flat}
camera: {altitude: 20, fov_deg: 90}
uav: {vmax: 1.0, umax: 0.2, d_safe: 5, avoidance: keep_apart}
uncertainty: {shape: linear, hold: 10}
estimation: {speed_error: 0.1, position_error: 0, paths_known: true}
"""


def grid_team(count, side, rng):
    """UAVs at the centres of a grid of cells over the square, random headings."""
    columns = math.ceil(math.sqrt(count))
    rows = math.ceil(count / columns)
    team = []
    for i in range(count):
        x = side / columns * (i % columns + 0.5)
        y = side / rows * (i // columns + 0.5)
        team.append((x, y, rng.randrange(360)))
    return team


def point(rng, lo_x, hi_x, lo_y, hi_y):
    return [round(rng.uniform(lo_x, hi_x), 1), round(rng.uniform(lo_y, hi_y), 1)]


def target_line(j, rng, kind, points):
    speed = round(rng.uniform(0.15, 0.28), 2)
    phase = min(round(rng.random(), 2), 0.99)
    pts = ", ".join(f"[{p[0]}, {p[1]}]" for p in points)
    return f"  - {{id: {j}, speed: {speed}, phase: {phase}, path: {{kind: {kind}, points: [{pts}]}}}}"


def scattered_targets(rng, count, lo, hi):
    """Targets anywhere in [lo, hi]^2, loops and back-and-forth lines in turn."""
    targets = []
    for j in range(1, count + 1):
        kind = "loop" if j % 2 else "back_and_forth"
        points = [point(rng, lo, hi, lo, hi) for _ in range(3 if kind == "loop" else 2)]
        targets.append(target_line(j, rng, kind, points))
    return targets


def write(out, name, description, side, team, targets):
    lines = [f"# {description}.",
             "# Written by bench/judge_layouts.py: a layout for judging the planner, which no setting",
             "# of the code is tuned on.",
             f"name: {name}", f"description: {description}", "algorithm: voronoi", COMMON.rstrip(),
             f"region: {{width: {side}, height: {side}}}", "team:"]
    for i, (x, y, heading) in enumerate(team, start=1):
        lines.append(f"  - {{id: {i}, position: [{x:.1f}, {y:.1f}], heading_deg: {heading}}}")
    lines.append("targets:")
    lines += targets
    (out / f"{name}.yaml").write_text("\n".join(lines) + "\n")


def clusters(out, rng):
    side = 150.0
    team = [(20.0, 20.0, 45), (75.0, 75.0, rng.randrange(360)), (130.0, 130.0, 225)]
    targets = []
    for j in range(1, 13):
        # Six targets loop inside a 40 m box at the south-west corner, six at the north-east.
        lo = 5.0 if j <= 6 else side - 45.0
        kind = "loop" if j % 2 else "back_and_forth"
        count = 3 if kind == "loop" else 2
        points = [point(rng, lo, lo + 40.0, lo, lo + 40.0) for _ in range(count)]
        targets.append(target_line(j, rng, kind, points))
    write(out, "clusters", "Three UAVs, twelve targets in two groups at opposite corners", side,
          team, targets)


def crossing(out, rng):
    side = 200.0
    team = grid_team(4, side, rng)
    targets = []
    for j in range(1, 13):
        # A straight road from one edge to the opposite one, driven back and forth.
        if j % 2:
            a, b = [2.0, round(rng.uniform(5, side - 5), 1)], [side - 2.0, round(rng.uniform(5, side - 5), 1)]
        else:
            a, b = [round(rng.uniform(5, side - 5), 1), 2.0], [round(rng.uniform(5, side - 5), 1), side - 2.0]
        targets.append(target_line(j, rng, "back_and_forth", [a, b]))
    write(out, "crossing", "Four UAVs, twelve targets on roads crossing a 200 m square", side,
          team, targets)


def team8(out, rng):
    side = 200.0
    team = grid_team(8, side, rng)
    targets = scattered_targets(rng, 40, 5, side - 5)
    write(out, "team8", "Eight UAVs, forty targets on a 200 m square", side, team, targets)


def wide(out, rng):
    side = 200.0
    team = [(40.0, 40.0, 45), (160.0, 160.0, 225)]
    targets = scattered_targets(rng, 5, 10, side - 10)
    write(out, "wide", "Figure 9's team and five targets on a region four times as large", side,
          team, targets)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", type=pathlib.Path)
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    for layout in (clusters, crossing, team8, wide):
        layout(args.out, random.Random(f"judge-{layout.__name__}"))


if __name__ == "__main__":
    main()
