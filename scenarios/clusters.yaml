# Three UAVs, twelve targets in two groups at opposite corners.
# Written by bench/judge_layouts.py: a layout for judging the planner, which no setting
# of the code is tuned on.
name: clusters
description: Three UAVs, twelve targets in two groups at opposite corners
algorithm: voronoi
duration: 500
dt: 0.1
seed: 1
terrain: {kind: flat}
camera: {altitude: 20, fov_deg: 90}
uav: {vmax: 1.0, umax: 0.2, d_safe: 5, avoidance: keep_apart}
uncertainty: {shape: linear, hold: 10}
estimation: {speed_error: 0.1, position_error: 0, paths_known: true}
region: {width: 150.0, height: 150.0}
team:
  - {id: 1, position: [20.0, 20.0], heading_deg: 45}
  - {id: 2, position: [75.0, 75.0], heading_deg: 356}
  - {id: 3, position: [130.0, 130.0], heading_deg: 225}
targets:
  - {id: 1, speed: 0.25, phase: 0.83, path: {kind: loop, points: [[25.7, 39.5], [35.6, 8.5], [37.3, 26.7]]}}
  - {id: 2, speed: 0.16, phase: 0.63, path: {kind: back_and_forth, points: [[15.4, 16.9], [15.0, 16.6]]}}
  - {id: 3, speed: 0.21, phase: 0.11, path: {kind: loop, points: [[34.2, 26.3], [20.6, 19.0], [24.2, 24.6]]}}
  - {id: 4, speed: 0.26, phase: 0.27, path: {kind: back_and_forth, points: [[10.9, 19.4], [10.4, 38.6]]}}
  - {id: 5, speed: 0.21, phase: 0.71, path: {kind: loop, points: [[19.2, 31.5], [44.5, 10.0], [40.7, 8.1]]}}
  - {id: 6, speed: 0.19, phase: 0.57, path: {kind: back_and_forth, points: [[39.8, 23.5], [20.3, 5.9]]}}
  - {id: 7, speed: 0.18, phase: 0.13, path: {kind: loop, points: [[116.6, 130.9], [116.7, 131.4], [143.3, 132.8]]}}
  - {id: 8, speed: 0.26, phase: 0.94, path: {kind: back_and_forth, points: [[119.0, 132.6], [138.1, 110.8]]}}
  - {id: 9, speed: 0.27, phase: 0.21, path: {kind: loop, points: [[115.6, 117.5], [126.4, 133.6], [136.9, 119.7]]}}
  - {id: 10, speed: 0.21, phase: 0.01, path: {kind: back_and_forth, points: [[123.5, 112.1], [140.1, 131.6]]}}
  - {id: 11, speed: 0.2, phase: 0.17, path: {kind: loop, points: [[121.1, 117.0], [105.3, 127.1], [137.3, 112.5]]}}
  - {id: 12, speed: 0.26, phase: 0.16, path: {kind: back_and_forth, points: [[126.8, 137.2], [129.3, 105.6]]}}
