# uavcov.idl Observation: a camera's sighting of a target.
int32 target_id
float64 time_s
Vec2 position_m            # measured
Vec2 velocity_mps          # measured, error up to epsilon
