#!/usr/bin/env python3
"""Writes valley.asc: a synthetic DEM, made up here (no survey data), that looks like a real one.

A 120 m x 120 m ESRI ASCII grid of 1 m cells in the region's own coordinates (lower-left corner
at -10, -10), absolute heights about 400-412 m like a real DEM: a valley running south-west to
north-east with a meandering stream, rolling slopes from a few octaves of smooth noise, and a
quarry face whose 60-70 degree wall breaks the paper's condition (22). The north-west corner is
NODATA, outside the 100 m region, as real tiles have. Deterministic: rerun to get the same file.

    python3 scenarios/dem/make_dem.py > scenarios/dem/valley.asc
"""
import math
import random

N = 120
CELL = 1.0
X0 = Y0 = -10.0
NODATA = -9999

rng = random.Random(20240)
waves = [(rng.uniform(0, 2 * math.pi), rng.uniform(0, 2 * math.pi), 2.0 ** -k, 2.0 ** k)
         for k in range(5) for _ in range(3)]
directions = [(math.cos(a), math.sin(a)) for a in (rng.uniform(0, math.pi) for _ in waves)]


def noise(x, y):
    total = 0.0
    for (phase, _, amp, freq), (dx, dy) in zip(waves, directions):
        total += amp * math.sin(freq * 0.05 * (dx * x + dy * y) + phase)
    return total


def height(x, y):
    # Valley axis: the line x = y; the floor rises gently to the north-east.
    across = (x - y) / math.sqrt(2.0)
    along = (x + y) / math.sqrt(2.0)
    meander = 6.0 * math.sin(along / 18.0)
    d = across - meander
    valley = 7.0 * (1.0 - math.exp(-(d / 30.0) ** 2))
    stream = -0.8 * math.exp(-(d / 2.0) ** 2)
    h = 401.0 + 0.02 * along + valley + stream + 0.9 * noise(x, y)
    # Quarry: a terrace cut 4 m into the east slope, with a steep face on its west side.
    qx, qy = 78.0, 30.0
    r = math.hypot(x - qx, y - qy)
    cut = 4.0 / (1.0 + math.exp((r - 12.0) / 0.6))
    return h - cut


print(f"ncols {N}\nnrows {N}\nxllcorner {X0:.1f}\nyllcorner {Y0:.1f}\ncellsize {CELL:.1f}\n"
      f"NODATA_value {NODATA}")
for row in range(N):  # north row first
    y = Y0 + (N - 1 - row + 0.5) * CELL
    values = []
    for col in range(N):
        x = X0 + (col + 0.5) * CELL
        if x < -2.0 and y > 102.0:
            values.append(str(NODATA))
        else:
            values.append(f"{height(x, y):.2f}")
    print(" ".join(values))
