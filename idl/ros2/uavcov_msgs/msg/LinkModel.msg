# uavcov.idl LinkModel: the scenario's comm section, inside the Mission (docs/scenario.md).
bool enabled
float64 loss                 # independent loss probability
float64 burst_mean_length    # ticks; 0: no bursts
float64 burst_bad_fraction
float64 burst_loss_good
float64 burst_loss_bad
uint8 range_kind             # 0 none, 1 disk, 2 log_distance
float64 range_radius_m
float64 tx_power_dbm
float64 reference_loss_db
float64 path_loss_exponent
float64 shadowing_db
float64 threshold_dbm
int32 latency_fixed_ticks
int32 latency_jitter_ticks
float64 max_age_s
bool dead_reckoning
uint8 radio                  # RadioDelivery: 0 reliable, 1 best effort (real-time UAV states)
