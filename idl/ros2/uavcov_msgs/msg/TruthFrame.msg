# uavcov.idl TruthFrame: topic /uavcov/target_truth (world -> monitor), one sample per tick.
string mission_id
uint64 tick
float64 time_s
TargetTruth[] targets
