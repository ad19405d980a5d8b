# uavcov.idl Mission: topic /uavcov/mission (world -> all, durable).
string mission_id          # unique per world start: a restarted world is a new mission id
string scenario_name
string description
uint8 time_mode            # 0 lockstep, 1 real time
float64 rate               # real time: sim seconds per wall second
float64 duration_s
float64 dt_s
uint64 seed
uint8 algorithm            # 0 single, 1 gamma_matrix, 2 voronoi, 3 coverage_path, 4 rollout
float64 region_width_m
float64 region_height_m
float64 camera_altitude_m
float64 camera_fov_rad
float64 vmax_mps
float64 umax_radps
float64 d_safe_m
uint8 avoidance            # 0 hold, 1 back_away, 2 keep_apart
uint8 beta_shape           # 0 linear, 1 quadratic, 2 exponential
float64 beta_hold_s
float64 beta_rate
float64 speed_error_mps
float64 position_error_m
bool paths_known
uint8 search_mode          # paths unknown: 0 alone, 1 team, 2 front, 3 likely
float64 help_age_s         # team search: 0 = no bound
float64 lane_spacing_m
float64 lane_margin_m
float64 trajectory_period_s
uint8 terrain_kind         # 0 flat, 1 procedural, 2 grid (heights on /uavcov/terrain)
float64 z_safe_m
float64 terrain_max_height_m  # procedural: its highest point
LinkModel comm
UavBrief[] team
TargetBrief[] targets
