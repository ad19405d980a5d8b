# uavcov.idl Clock: topic /uavcov/clock (world -> all), one sample per tick.
string mission_id
uint64 tick
float64 time_s
bool finished              # the mission is over: processes write their reports and exit
uint64 barrier_timeouts    # lockstep: ticks that went on without some UAV, so far
UavState[] states          # the UAVs live at this tick: the states the camera used
CameraFrame[] frames       # what each of them saw at this tick
Count[] dropped            # what the world dropped so far, by reason
