# Eight UAVs, forty targets on a 200 m square.
# Written by bench/judge_layouts.py: a layout for judging the planner, which no setting
# of the code is tuned on.
name: team8
description: Eight UAVs, forty targets on a 200 m square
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
  - {id: 1, position: [33.3, 33.3], heading_deg: 227}
  - {id: 2, position: [100.0, 33.3], heading_deg: 240}
  - {id: 3, position: [166.7, 33.3], heading_deg: 75}
  - {id: 4, position: [33.3, 100.0], heading_deg: 55}
  - {id: 5, position: [100.0, 100.0], heading_deg: 352}
  - {id: 6, position: [166.7, 100.0], heading_deg: 266}
  - {id: 7, position: [33.3, 166.7], heading_deg: 126}
  - {id: 8, position: [100.0, 166.7], heading_deg: 183}
targets:
  - {id: 1, speed: 0.16, phase: 0.49, path: {kind: loop, points: [[72.3, 76.6], [64.1, 60.8], [44.1, 76.5]]}}
  - {id: 2, speed: 0.19, phase: 0.09, path: {kind: back_and_forth, points: [[13.8, 182.1], [97.9, 114.2]]}}
  - {id: 3, speed: 0.23, phase: 0.92, path: {kind: loop, points: [[25.7, 119.8], [63.9, 89.8], [96.9, 153.7]]}}
  - {id: 4, speed: 0.24, phase: 0.65, path: {kind: back_and_forth, points: [[189.1, 154.6], [118.9, 26.7]]}}
  - {id: 5, speed: 0.17, phase: 0.73, path: {kind: loop, points: [[13.6, 10.1], [168.0, 187.3], [139.3, 185.8]]}}
  - {id: 6, speed: 0.22, phase: 0.98, path: {kind: back_and_forth, points: [[164.4, 46.1], [5.4, 169.8]]}}
  - {id: 7, speed: 0.21, phase: 0.75, path: {kind: loop, points: [[81.8, 8.5], [93.6, 6.0], [110.6, 102.3]]}}
  - {id: 8, speed: 0.25, phase: 0.15, path: {kind: back_and_forth, points: [[55.2, 177.3], [55.8, 85.8]]}}
  - {id: 9, speed: 0.28, phase: 0.73, path: {kind: loop, points: [[73.9, 26.2], [23.0, 152.3], [113.8, 13.9]]}}
  - {id: 10, speed: 0.23, phase: 0.82, path: {kind: back_and_forth, points: [[13.3, 20.2], [173.1, 98.7]]}}
  - {id: 11, speed: 0.27, phase: 0.71, path: {kind: loop, points: [[107.2, 141.8], [88.4, 119.2], [12.6, 50.0]]}}
  - {id: 12, speed: 0.23, phase: 0.77, path: {kind: back_and_forth, points: [[135.4, 160.4], [16.0, 62.8]]}}
  - {id: 13, speed: 0.23, phase: 0.88, path: {kind: loop, points: [[157.1, 18.9], [185.0, 14.4], [106.6, 17.0]]}}
  - {id: 14, speed: 0.16, phase: 0.97, path: {kind: back_and_forth, points: [[189.9, 44.2], [159.9, 110.0]]}}
  - {id: 15, speed: 0.23, phase: 0.85, path: {kind: loop, points: [[78.1, 183.1], [123.9, 150.9], [179.2, 148.0]]}}
  - {id: 16, speed: 0.27, phase: 0.48, path: {kind: back_and_forth, points: [[5.2, 11.3], [30.2, 5.8]]}}
  - {id: 17, speed: 0.23, phase: 0.42, path: {kind: loop, points: [[162.2, 79.1], [193.3, 70.5], [140.4, 183.1]]}}
  - {id: 18, speed: 0.2, phase: 0.69, path: {kind: back_and_forth, points: [[112.1, 82.6], [48.0, 160.3]]}}
  - {id: 19, speed: 0.18, phase: 0.33, path: {kind: loop, points: [[54.8, 82.1], [29.7, 171.4], [130.7, 136.4]]}}
  - {id: 20, speed: 0.23, phase: 0.2, path: {kind: back_and_forth, points: [[193.0, 165.8], [132.7, 164.4]]}}
  - {id: 21, speed: 0.22, phase: 0.17, path: {kind: loop, points: [[115.9, 6.2], [177.2, 70.8], [86.2, 168.5]]}}
  - {id: 22, speed: 0.24, phase: 0.6, path: {kind: back_and_forth, points: [[190.7, 92.9], [143.1, 11.6]]}}
  - {id: 23, speed: 0.15, phase: 0.11, path: {kind: loop, points: [[127.1, 46.1], [170.3, 36.4], [116.3, 176.7]]}}
  - {id: 24, speed: 0.15, phase: 0.19, path: {kind: back_and_forth, points: [[26.0, 177.6], [101.0, 140.1]]}}
  - {id: 25, speed: 0.16, phase: 0.12, path: {kind: loop, points: [[172.7, 126.8], [37.8, 82.9], [86.3, 22.5]]}}
  - {id: 26, speed: 0.16, phase: 0.41, path: {kind: back_and_forth, points: [[8.8, 160.0], [78.6, 146.7]]}}
  - {id: 27, speed: 0.23, phase: 0.01, path: {kind: loop, points: [[85.3, 66.1], [92.6, 142.7], [74.7, 88.6]]}}
  - {id: 28, speed: 0.26, phase: 0.04, path: {kind: back_and_forth, points: [[123.9, 191.6], [112.1, 117.3]]}}
  - {id: 29, speed: 0.28, phase: 0.64, path: {kind: loop, points: [[150.0, 73.2], [13.5, 81.3], [90.9, 90.1]]}}
  - {id: 30, speed: 0.15, phase: 0.88, path: {kind: back_and_forth, points: [[115.2, 155.2], [103.4, 26.3]]}}
  - {id: 31, speed: 0.22, phase: 0.67, path: {kind: loop, points: [[171.3, 52.2], [171.5, 91.0], [85.1, 124.5]]}}
  - {id: 32, speed: 0.19, phase: 0.14, path: {kind: back_and_forth, points: [[39.8, 83.3], [101.7, 64.3]]}}
  - {id: 33, speed: 0.23, phase: 0.31, path: {kind: loop, points: [[97.9, 95.9], [194.6, 151.8], [186.9, 108.3]]}}
  - {id: 34, speed: 0.22, phase: 0.03, path: {kind: back_and_forth, points: [[139.4, 166.7], [21.3, 170.0]]}}
  - {id: 35, speed: 0.21, phase: 0.14, path: {kind: loop, points: [[167.5, 71.8], [123.5, 122.2], [136.1, 15.6]]}}
  - {id: 36, speed: 0.21, phase: 0.46, path: {kind: back_and_forth, points: [[147.4, 33.1], [89.5, 75.8]]}}
  - {id: 37, speed: 0.19, phase: 0.75, path: {kind: loop, points: [[51.3, 182.8], [13.9, 58.7], [89.5, 59.1]]}}
  - {id: 38, speed: 0.28, phase: 0.41, path: {kind: back_and_forth, points: [[134.5, 88.0], [131.8, 43.7]]}}
  - {id: 39, speed: 0.25, phase: 0.92, path: {kind: loop, points: [[35.9, 66.4], [184.9, 19.8], [106.0, 134.8]]}}
  - {id: 40, speed: 0.27, phase: 0.13, path: {kind: back_and_forth, points: [[66.0, 17.7], [85.3, 165.5]]}}
