#pragma once
// Every topic name of the wire contract, in one place (DESIGN.md "Topics"), and the names the
// topics and their types take on the wire. The camera frames travel inside the clock sample
// (uavcov.idl says why), so there is no camera topic.
#include <array>
#include <stdexcept>
#include <string>
#include <string_view>

namespace uavcov::wire::topics {

inline constexpr const char* kMission = "uavcov/mission";
inline constexpr const char* kTerrain = "uavcov/terrain";
inline constexpr const char* kClock = "uavcov/clock";
inline constexpr const char* kUavState = "uavcov/uav_state";
// No samples: each UAV's writer on it only asserts its liveliness, a few times a lease
// (bus::kAssertionsPerLease), so that the state topic carries none (dds_bus.cpp).
inline constexpr const char* kUavPresence = "uavcov/uav_presence";
inline constexpr const char* kTeamBelief = "uavcov/team_belief";
inline constexpr const char* kTargetTruth = "uavcov/target_truth";

inline constexpr std::array<const char*, 7> kAll = {kMission,    kTerrain,    kClock,       kUavState,
                                                    kUavPresence, kTeamBelief, kTargetTruth};

}  // namespace uavcov::wire::topics

namespace uavcov::wire {

// The DDS domain of a team unless told otherwise (--domain). Not ROS 2's default 0, so that a
// uavcov team and a ROS 2 system on one network do not discover each other by default; below
// 101, the highest ROS 2 recommends on Linux (higher domains' ports reach the ephemeral range).
inline constexpr int kDefaultDomain = 73;

// How topics and types are named on the wire (docs/interop.md):
//   uavcov  the topic names above, the IDL's type names:   uavcov/uav_state, uavcov::wire::UavState
//   ros2    what ROS 2's rmw layer maps the ROS topic /uavcov/uav_state of the message type
//           uavcov_msgs/msg/UavState (idl/ros2/uavcov_msgs) to:
//                                                          rt/uavcov/uav_state,
//                                                          uavcov_msgs::msg::dds_::UavState_
enum class Naming { uavcov, ros2 };

inline constexpr std::string_view kIdlModule = "uavcov::wire::";  // uavcov.idl's modules
inline constexpr std::string_view kRos2Package = "uavcov_msgs";
inline constexpr std::string_view kRos2TopicPrefix = "rt/";  // ROS 2 topics (not services)

// The DDS topic name of `topic` (one of topics:: above).
inline std::string dds_topic_name(std::string_view topic, Naming naming) {
  if (naming == Naming::uavcov) return std::string(topic);
  return std::string(kRos2TopicPrefix).append(topic);
}

// The DDS type name of the IDL type `idl_type` ("uavcov::wire::UavState", as fastddsgen names
// it). @throws std::logic_error for a type outside uavcov.idl's modules.
inline std::string dds_type_name(std::string_view idl_type, Naming naming) {
  if (naming == Naming::uavcov) return std::string(idl_type);
  if (idl_type.substr(0, kIdlModule.size()) != kIdlModule) {
    throw std::logic_error("type " + std::string(idl_type) + " is not in uavcov.idl's modules");
  }
  return std::string(kRos2Package)
      .append("::msg::dds_::")
      .append(idl_type.substr(kIdlModule.size()))
      .append("_");
}

}  // namespace uavcov::wire
