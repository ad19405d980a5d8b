# Targets that follow no fixed path: each walks straight legs of 5 s whose heading turns by a
# normal draw of 0.5 rad standard deviation and whose speed is uniform in [speed_max / 2,
# speed_max], reflected at the region's edges; all drawn from the seed. The UAVs predict with
# the Kalman filter and search when a target is lost. Otherwise the settings of figure 9.
name: random_walk
description: Five targets on random walks (no fixed paths), two UAVs, Voronoi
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
  - {id: 1, motion: {kind: random_walk, start: [15, 15], speed_max: 0.25, turn_sigma: 0.5, leg_time: 5}}
  - {id: 2, motion: {kind: random_walk, start: [85, 20], speed_max: 0.28, turn_sigma: 0.5, leg_time: 5}}
  - {id: 3, motion: {kind: random_walk, start: [50, 50], speed_max: 0.2, turn_sigma: 0.5, leg_time: 5}}
  - {id: 4, motion: {kind: random_walk, start: [20, 80], speed_max: 0.18, turn_sigma: 0.5, leg_time: 5}}
  - {id: 5, motion: {kind: random_walk, start: [80, 85], speed_max: 0.25, turn_sigma: 0.5, leg_time: 5}}
