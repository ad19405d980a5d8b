# Four UAVs and twenty targets, Algorithm 3 (Voronoi partition), flat ground: the team of the
# loss tests (tests/net, docs/reliability.md). A 150 m square keeps each UAV's cell about as large
# as a figure 9 UAV's; paths are seeded random sweeps at the figure 9 speeds (0.15-0.28 m/s).
name: team4
description: Four UAVs, twenty targets, Algorithm 3 (Voronoi partition), flat ground
algorithm: voronoi
duration: 500
dt: 0.1
seed: 1
region: {width: 150, height: 150}
terrain: {kind: flat}
camera: {altitude: 20, fov_deg: 90}
uav: {vmax: 1.0, umax: 0.2, d_safe: 5, avoidance: keep_apart}
uncertainty: {shape: linear, hold: 10}
estimation: {speed_error: 0.1, position_error: 0, paths_known: true}
team:
  - {id: 1, position: [30, 30], heading_deg: 45}
  - {id: 2, position: [120, 30], heading_deg: 135}
  - {id: 3, position: [120, 120], heading_deg: 225}
  - {id: 4, position: [30, 120], heading_deg: 315}
targets:
  - {id: 1, speed: 0.19, phase: 0.99, path: {kind: loop, points: [[47.5, 106.0], [72.0, 17.6], [7.8, 81.9]]}}
  - {id: 2, speed: 0.27, phase: 0.83, path: {kind: loop, points: [[36.1, 80.1], [43.7, 29.2], [19.9, 35.0]]}}
  - {id: 3, speed: 0.25, phase: 0.85, path: {kind: back_and_forth, points: [[117.1, 32.1], [48.4, 92.8]]}}
  - {id: 4, speed: 0.17, phase: 0.47, path: {kind: back_and_forth, points: [[17.1, 89.8], [99.0, 75.8]]}}
  - {id: 5, speed: 0.24, phase: 0.31, path: {kind: loop, points: [[137.2, 119.5], [136.9, 122.7], [6.0, 45.9]]}}
  - {id: 6, speed: 0.16, phase: 0.05, path: {kind: loop, points: [[63.0, 88.8], [65.3, 27.6], [47.7, 118.8]]}}
  - {id: 7, speed: 0.24, phase: 0.07, path: {kind: back_and_forth, points: [[77.6, 95.7], [103.1, 25.3]]}}
  - {id: 8, speed: 0.18, phase: 0.32, path: {kind: loop, points: [[93.9, 66.8], [30.7, 66.0], [87.4, 93.8]]}}
  - {id: 9, speed: 0.19, phase: 0.03, path: {kind: loop, points: [[104.1, 43.8], [86.5, 125.7], [22.1, 135.8]]}}
  - {id: 10, speed: 0.27, phase: 0.02, path: {kind: back_and_forth, points: [[102.6, 130.4], [138.7, 107.9]]}}
  - {id: 11, speed: 0.26, phase: 0.68, path: {kind: back_and_forth, points: [[50.0, 26.4], [96.3, 125.6]]}}
  - {id: 12, speed: 0.19, phase: 0.01, path: {kind: loop, points: [[46.1, 31.8], [67.2, 24.1], [58.4, 139.7]]}}
  - {id: 13, speed: 0.18, phase: 0.92, path: {kind: loop, points: [[68.7, 56.1], [117.6, 144.6], [85.0, 66.5]]}}
  - {id: 14, speed: 0.21, phase: 0.25, path: {kind: loop, points: [[13.3, 12.7], [28.6, 99.8], [25.9, 10.7]]}}
  - {id: 15, speed: 0.18, phase: 0.41, path: {kind: loop, points: [[22.1, 79.1], [113.3, 62.3], [143.3, 71.9]]}}
  - {id: 16, speed: 0.15, phase: 0.25, path: {kind: loop, points: [[35.7, 67.1], [95.6, 64.9], [35.2, 31.3]]}}
  - {id: 17, speed: 0.17, phase: 0.57, path: {kind: loop, points: [[113.1, 63.4], [41.6, 50.5], [129.7, 49.0]]}}
  - {id: 18, speed: 0.19, phase: 0.66, path: {kind: loop, points: [[74.2, 18.0], [34.5, 127.3], [131.0, 134.4]]}}
  - {id: 19, speed: 0.18, phase: 0.92, path: {kind: back_and_forth, points: [[119.1, 78.9], [96.7, 101.0]]}}
  - {id: 20, speed: 0.16, phase: 0.90, path: {kind: back_and_forth, points: [[15.4, 141.0], [139.6, 98.6]]}}
