#pragma once
// The mission `uavcov run` and `uavcov-world` fly when given no scenario: scenarios/fig9.yaml,
// embedded at build time (the build generates default_mission.cpp from it).
namespace uavcov {

const char* default_mission_yaml();
inline constexpr const char* kDefaultMissionName = "scenarios/fig9.yaml (embedded)";

}  // namespace uavcov
