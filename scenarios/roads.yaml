# Targets on a road network: a 3 x 3 grid of junctions with two diagonals; at each junction a
# target takes, with equal chances drawn from the seed, any road but the one it came by (it turns
# back only at a dead end). Speeds fluctuate as on the paper's paths. The UAVs do not know the
# roads or the turns: they predict with the Kalman filter and search when a target is lost.
name: roads
description: Five targets turning at random on a road network, two UAVs, Voronoi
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
roads:
  nodes: [[10, 10], [50, 10], [90, 10], [10, 50], [50, 50], [90, 50], [10, 90], [50, 90], [90, 90]]
  edges: [[0, 1], [1, 2], [3, 4], [4, 5], [6, 7], [7, 8], [0, 3], [3, 6], [1, 4], [4, 7], [2, 5], [5, 8], [0, 4], [4, 8]]
targets:
  - {id: 1, speed: 0.15, motion: {kind: roads, start_node: 0}}
  - {id: 2, speed: 0.28, motion: {kind: roads, start_node: 2}}
  - {id: 3, speed: 0.28, motion: {kind: roads, start_node: 4}}
  - {id: 4, speed: 0.18, motion: {kind: roads, start_node: 6}}
  - {id: 5, speed: 0.18, motion: {kind: roads, start_node: 8}}
