# uavcov.idl UavBrief: a member of the team and its start pose.
int32 id
Vec2 position_m
float64 heading_rad
