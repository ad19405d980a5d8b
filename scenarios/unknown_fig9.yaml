# Figure 9 with the paper's limitation lifted (section 6): the UAVs do NOT know the targets'
# paths. Each UAV predicts every target with a constant-velocity Kalman filter and, when a target
# is not where it was predicted, searches for it (docs/results.md, "Unknown paths").
# Otherwise the settings of figure 9:
# Section 5 settings: 100 m square, five targets, Z = 20 m, alpha = pi/2, epsilon = 0.1 m/s,
# Vmax = 1 m/s, Umax = 0.2, beta of (14) with T = 10 s, 500 s. The paper does not publish its
# target paths; docs/results.md compares our numbers with its figures.
name: unknown_fig9
description: Figure 9 with unknown target paths (Kalman prediction, search when lost)
algorithm: voronoi
duration: 500
dt: 0.1
seed: 1
region: {width: 100, height: 100}
terrain: {kind: flat}
camera: {altitude: 20, fov_deg: 90}
uav: {vmax: 1.0, umax: 0.2, d_safe: 5, avoidance: keep_apart}
uncertainty: {shape: linear, hold: 10}
estimation: {speed_error: 0.1, position_error: 0, paths_known: false}
team:
  - {id: 1, position: [20, 20], heading_deg: 45}
  - {id: 2, position: [80, 80], heading_deg: 225}
targets:
  # Shared by figures 6-9 (the paper: "all the targets move in the same way"). Paths chosen as
  # docs/results.md describes: each sweeps across the region at 0.15-0.28 m/s.
  - {id: 1, speed: 0.15, phase: 0.68, path: {kind: loop, points: [[9.5, 7.8], [17.5, 40.9], [89.0, 62.5]]}}
  - {id: 2, speed: 0.28, phase: 0.79, path: {kind: back_and_forth, points: [[5.7, 84.9], [91.3, 15.1]]}}
  - {id: 3, speed: 0.28, phase: 0.14, path: {kind: loop, points: [[70.1, 66.6], [7.7, 32.7], [66.4, 19.0]]}}
  - {id: 4, speed: 0.18, phase: 0.98, path: {kind: back_and_forth, points: [[31.3, 19.0], [76.6, 80.0]]}}
  - {id: 5, speed: 0.18, phase: 0.56, path: {kind: back_and_forth, points: [[5.7, 90.7], [87.8, 62.9]]}}
