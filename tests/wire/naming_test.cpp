// The names topics and types take on the wire (topics.hpp): uavcov's own, and ROS 2's, which a
// ROS 2 tool with the uavcov_msgs package looks for (docs/interop.md).
#include "topics.hpp"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>

namespace uavcov::wire {
namespace {

TEST(Naming, UavcovNamesAreTheContractsOwn) {
  EXPECT_EQ(dds_topic_name(topics::kUavState, Naming::uavcov), "uavcov/uav_state");
  EXPECT_EQ(dds_type_name("uavcov::wire::UavState", Naming::uavcov), "uavcov::wire::UavState");
}

TEST(Naming, Ros2TopicsTakeTheRtPrefix) {
  for (const char* topic : topics::kAll) {
    EXPECT_EQ(dds_topic_name(topic, Naming::ros2), std::string("rt/") + topic);
  }
  EXPECT_EQ(dds_topic_name(topics::kTeamBelief, Naming::ros2), "rt/uavcov/team_belief");
}

TEST(Naming, Ros2TypesAreThePackagesDdsNames) {
  EXPECT_EQ(dds_type_name("uavcov::wire::UavState", Naming::ros2),
            "uavcov_msgs::msg::dds_::UavState_");
  EXPECT_EQ(dds_type_name("uavcov::wire::BeliefSnapshot", Naming::ros2),
            "uavcov_msgs::msg::dds_::BeliefSnapshot_");
}

TEST(Naming, Ros2TypeOutsideTheIdlModuleIsRefused) {
  EXPECT_THROW(dds_type_name("other::UavState", Naming::ros2), std::logic_error);
  EXPECT_THROW(dds_type_name("uavcov::UavState", Naming::ros2), std::logic_error);
}

TEST(Naming, TopicListHasEveryTopicOnce) {
  const std::set<std::string> names(topics::kAll.begin(), topics::kAll.end());
  EXPECT_EQ(names.size(), topics::kAll.size());
  EXPECT_TRUE(names.count(topics::kClock) == 1 && names.count(topics::kMission) == 1);
}

TEST(Naming, DefaultDomainIsNotRos2s) {
  // ROS 2's default domain is 0; ROS 2 recommends 0-101 on Linux.
  EXPECT_NE(kDefaultDomain, 0);
  EXPECT_LE(kDefaultDomain, 101);
}

}  // namespace
}  // namespace uavcov::wire
