# uavcov.idl TargetTruth: one target's ground truth.
int32 target_id
float64 x_m
float64 y_m
float64 z_m
Vec2 velocity_mps
