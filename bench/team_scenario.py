#!/usr/bin/env python3
"""Writes a scaling scenario: N UAVs (Algorithm 3) and M targets sweeping a square region.

The region grows with the team so that each UAV's share stays about figure 9's (a 100 m square
for two UAVs); targets run back and forth between random points at 0.1-0.3 m/s. Deterministic
for a given (N, M, seed).
    team_scenario.py N M [--duration S] [--seed K] > team.yaml
"""
import argparse
import math
import random

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("uavs", type=int)
parser.add_argument("targets", type=int)
parser.add_argument("--duration", type=float, default=100.0)
parser.add_argument("--seed", type=int, default=1)
args = parser.parse_args()

rng = random.Random(args.seed)
side = round(100.0 * math.sqrt(args.uavs / 2.0), 1)
columns = math.ceil(math.sqrt(args.uavs))
spacing = side / columns

print(f"# Scaling benchmark: {args.uavs} UAVs, {args.targets} targets (bench/team_scenario.py)")
print(f"name: team-{args.uavs}x{args.targets}")
print("algorithm: voronoi")
print(f"duration: {args.duration}")
print("dt: 0.1")
print("seed: 1")
print(f"region: {{width: {side}, height: {side}}}")
print("camera: {altitude: 20, fov_deg: 90}")
print("uav: {vmax: 1.0, umax: 0.2, d_safe: 5, avoidance: back_away}")
print("uncertainty: {shape: linear, hold: 10}")
print("estimation: {speed_error: 0.1, position_error: 0, paths_known: true}")
print("team:")
for i in range(args.uavs):
    x = spacing * (i % columns + 0.5)
    y = spacing * (i // columns + 0.5)
    print(f"  - {{id: {i + 1}, position: [{x:.1f}, {y:.1f}], heading_deg: {rng.randrange(360)}}}")
print("targets:")
for j in range(args.targets):
    a = [round(rng.uniform(0, side), 1) for _ in range(2)]
    b = [round(rng.uniform(0, side), 1) for _ in range(2)]
    speed = round(rng.uniform(0.1, 0.3), 2)
    phase = min(round(rng.random(), 2), 0.99)
    print(f"  - {{id: {j + 1}, speed: {speed}, phase: {phase}, "
          f"path: {{kind: back_and_forth, points: [{a}, {b}]}}}}")
