#pragma once
// The exit statuses of every uavcov executable: the launcher judges its children by them.
namespace uavcov {

inline constexpr int kExitOk = 0;       // done: the mission flown, the report written
inline constexpr int kExitFailure = 1;  // the run failed
inline constexpr int kExitUsage = 2;    // bad usage or bad input; nothing ran

// What a UAV says once it has the mission's last clock: the launcher reads it in the UAV's output
// (a UAV that fails after it did not fail the mission).
inline constexpr const char* kUavMissionEnded = "the mission's last clock came";

}  // namespace uavcov
