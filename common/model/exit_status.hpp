#pragma once
// The exit statuses of every uavcov executable: the launcher judges its children by them, never
// by what they print.
namespace uavcov {

inline constexpr int kExitOk = 0;       // done: the mission flown, the report written
inline constexpr int kExitFailure = 1;  // the run failed
inline constexpr int kExitUsage = 2;    // bad usage or bad input; nothing ran
// uavcov run: the mission flew to its end and its report stands, but a UAV's process died during
// it and the team flew on without it (the report's team changes name it).
inline constexpr int kExitUavLost = 3;
// uavcov run: the mission flew to its end, but the monitor died during it and the one started
// in its place merged its checkpoint with ticks missing (the report's missed_tick_ranges and
// counters.monitor_restarts say which and how often). Takes precedence over kExitUavLost.
inline constexpr int kExitStatisticsLost = 5;

// The node was done and well, and the process then failed while leaving the bus: Fast DDS 2.9.1
// can abort a process while the team's participants leave together (an assertion in
// PDP::check_remote_participant_liveliness, seen with 32 and 64 UAVs). The mission stands.
inline constexpr int kExitTeardown = 4;

}  // namespace uavcov
