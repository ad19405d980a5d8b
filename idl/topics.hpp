#pragma once
// Every topic name of the wire contract, in one place (DESIGN.md "Topics"). The camera frames
// travel inside the clock sample (uavcov.idl says why), so there is no camera topic.
namespace uavcov::wire::topics {

inline constexpr const char* kMission = "uavcov/mission";
inline constexpr const char* kTerrain = "uavcov/terrain";
inline constexpr const char* kClock = "uavcov/clock";
inline constexpr const char* kUavState = "uavcov/uav_state";
inline constexpr const char* kTeamBelief = "uavcov/team_belief";
inline constexpr const char* kTargetTruth = "uavcov/target_truth";

}  // namespace uavcov::wire::topics
