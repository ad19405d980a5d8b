# uavcov.idl TargetBrief.
int32 id
Vec2 prior_position_m      # at t = 0
Vec2 prior_velocity_mps    # nominal, at t = 0
float64 nominal_speed_mps
bool path_known            # false: path below is empty and must not be used
PathBrief path
float64 phase              # used by the world only; 0 on the wire when unknown
float64 speed_variation
