# uavcov.idl TargetBelief: what a UAV believes of one target.
int32 target_id
float64 last_seen_s
Observation measurement
int32 observer             # 0: the briefing
