#!/usr/bin/env python3
"""Exits 1 unless the PNG is a browser's screenshot of a run's snapshots plot: at least 400 x 250
pixels, with the first UAV's red tracks, the targets' cyan dots and the box plots' blue among
its pixels (tools/plot/uavcov_plot.py's colours), so that a blank, broken or missing image fails.

  check_screenshot.py SHOT.png
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.image  # noqa: E402
import numpy as np  # noqa: E402

COLOURS = {"UAV 1 red": (0xd6, 0x27, 0x28), "target cyan": (0x17, 0xbe, 0xcf),
           "UAV 2 blue": (0x1f, 0x77, 0xb4)}

pixels = matplotlib.image.imread(sys.argv[1])[:, :, :3] * 255.0
height, width = pixels.shape[:2]
problems = []
if width < 400 or height < 250:
    problems.append(f"only {width} x {height} pixels")
for name, rgb in COLOURS.items():
    near = (np.abs(pixels - np.array(rgb)).max(axis=2) < 40).sum()
    if near < 50:
        problems.append(f"{near} pixels of the {name}")
for p in problems:
    print(f"{sys.argv[1]}: {p}", file=sys.stderr)
if not problems:
    print(f"{sys.argv[1]}: {width} x {height} pixels, the plot's colours present")
sys.exit(1 if problems else 0)
