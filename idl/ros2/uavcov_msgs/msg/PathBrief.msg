# uavcov.idl PathBrief: a target's path, as the mission briefs it.
uint8 kind             # PathKind: 0 polyline, 1 loop, 2 back_and_forth, 3 circle
Vec2[] points_m
Vec2 center_m
float64 radius_m
bool clockwise
