# Figure 11 of the paper: two UAVs, Algorithm 3 (Voronoi partition), uneven terrain.
# Figure 9's settings and targets over the terrain of fig10.yaml, generated at 0.1 m: a
# 1001 x 1001 grid (4 MB on the durable terrain topic), which also exercises the large-sample
# path of the distributed run. (21) and (22) hold; docs/results.md has tau.
name: fig11
description: Two UAVs, Algorithm 3 (Voronoi partition), uneven terrain
algorithm: voronoi
duration: 500
dt: 0.1
seed: 1
region: {width: 100, height: 100}
terrain: {kind: procedural, seed: 3, hills: 8, ridges: 2, max_height: 4, hill_radius: 15,
          resolution: 0.1, z_safe: 5}
camera: {altitude: 20, fov_deg: 90}
uav: {vmax: 1.0, umax: 0.2, d_safe: 5, avoidance: back_away}  # the paper's rule (section 4.3), as its figures
uncertainty: {shape: linear, hold: 10}
estimation: {speed_error: 0.1, position_error: 0, paths_known: true}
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
