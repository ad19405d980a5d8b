# uavcov.idl LinkReceipt: what a UAV received from one teammate so far (the directed link from -> it).
int32 from_uav
uint64 first_sequence
uint64 newest_sequence
uint64 received              # distinct states
int64 longest_outage_ticks
uint32[<=32] age_ticks       # own ticks by the age of the newest state; last bin: older
