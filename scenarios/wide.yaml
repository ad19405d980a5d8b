# Figure 9's team and five targets on a region four times as large.
# Written by bench/judge_layouts.py: a layout for judging the planner, which no setting
# of the code is tuned on.
name: wide
description: Figure 9's team and five targets on a region four times as large
algorithm: voronoi
duration: 500
dt: 0.1
seed: 1
terrain: {kind: flat}
camera: {altitude: 20, fov_deg: 90}
uav: {vmax: 1.0, umax: 0.2, d_safe: 5, avoidance: keep_apart}
uncertainty: {shape: linear, hold: 10}
estimation: {speed_error: 0.1, position_error: 0, paths_known: true}
region: {width: 200.0, height: 200.0}
team:
  - {id: 1, position: [40.0, 40.0], heading_deg: 45}
  - {id: 2, position: [160.0, 160.0], heading_deg: 225}
targets:
  - {id: 1, speed: 0.18, phase: 0.26, path: {kind: loop, points: [[15.0, 109.1], [57.5, 84.7], [93.9, 187.9]]}}
  - {id: 2, speed: 0.27, phase: 0.47, path: {kind: back_and_forth, points: [[91.1, 47.8], [127.1, 24.5]]}}
  - {id: 3, speed: 0.2, phase: 0.57, path: {kind: loop, points: [[21.0, 150.2], [126.1, 125.1], [24.8, 60.0]]}}
  - {id: 4, speed: 0.24, phase: 0.82, path: {kind: back_and_forth, points: [[103.1, 110.5], [168.3, 59.5]]}}
  - {id: 5, speed: 0.22, phase: 0.53, path: {kind: loop, points: [[86.6, 184.6], [45.9, 188.8], [127.7, 83.6]]}}
