# Four UAVs, twelve targets on roads crossing a 200 m square.
# Written by bench/judge_layouts.py: a layout for judging the planner, which no setting
# of the code is tuned on.
name: crossing
description: Four UAVs, twelve targets on roads crossing a 200 m square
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
  - {id: 1, position: [50.0, 50.0], heading_deg: 167}
  - {id: 2, position: [150.0, 50.0], heading_deg: 317}
  - {id: 3, position: [50.0, 150.0], heading_deg: 321}
  - {id: 4, position: [150.0, 150.0], heading_deg: 287}
targets:
  - {id: 1, speed: 0.17, phase: 0.35, path: {kind: back_and_forth, points: [[2.0, 183.2], [198.0, 143.7]]}}
  - {id: 2, speed: 0.25, phase: 0.54, path: {kind: back_and_forth, points: [[15.1, 2.0], [90.4, 198.0]]}}
  - {id: 3, speed: 0.27, phase: 0.86, path: {kind: back_and_forth, points: [[2.0, 165.4], [198.0, 69.5]]}}
  - {id: 4, speed: 0.2, phase: 0.96, path: {kind: back_and_forth, points: [[145.7, 2.0], [86.0, 198.0]]}}
  - {id: 5, speed: 0.17, phase: 0.6, path: {kind: back_and_forth, points: [[2.0, 35.7], [198.0, 40.7]]}}
  - {id: 6, speed: 0.26, phase: 0.11, path: {kind: back_and_forth, points: [[188.0, 2.0], [44.3, 198.0]]}}
  - {id: 7, speed: 0.16, phase: 0.18, path: {kind: back_and_forth, points: [[2.0, 17.0], [198.0, 72.4]]}}
  - {id: 8, speed: 0.23, phase: 0.38, path: {kind: back_and_forth, points: [[21.7, 2.0], [157.7, 198.0]]}}
  - {id: 9, speed: 0.22, phase: 0.15, path: {kind: back_and_forth, points: [[2.0, 82.6], [198.0, 86.0]]}}
  - {id: 10, speed: 0.21, phase: 0.65, path: {kind: back_and_forth, points: [[166.5, 2.0], [117.1, 198.0]]}}
  - {id: 11, speed: 0.28, phase: 0.75, path: {kind: back_and_forth, points: [[2.0, 28.1], [198.0, 127.7]]}}
  - {id: 12, speed: 0.24, phase: 0.57, path: {kind: back_and_forth, points: [[30.0, 2.0], [94.6, 198.0]]}}
