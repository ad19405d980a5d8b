# uavcov.idl CameraFrame: what one UAV saw at a tick (inside Clock).
int32 uav_id
uint64 tick
float64 time_s
int32 occluded             # targets in the footprint hidden by the terrain
Observation[] seen
