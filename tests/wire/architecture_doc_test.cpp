// docs/architecture.md against the code: every QoS depth, lease, heartbeat and segment size the
// document states is read out of its sentence and compared with what qos.cpp returns (or the
// named constant of qos.hpp), so a changed number in either fails here until both agree.
#include "participant.hpp"
#include "qos.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#ifndef UAVCOV_SOURCE_DIR
#define UAVCOV_SOURCE_DIR "."
#endif

namespace uavcov::wire {
namespace {

namespace dds = eprosima::fastdds::dds;

std::string architecture_doc() {
  const std::string path = std::string(UAVCOV_SOURCE_DIR) + "/docs/architecture.md";
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  // Markdown wraps sentences: match them as one line.
  std::string flat = text.str();
  for (char& c : flat) {
    if (c == '\n') c = ' ';
  }
  return flat;
}

// The numbers the document's sentence matching `pattern` holds, in its capture groups.
std::vector<double> numbers_in_doc(const std::string& pattern) {
  static const std::string doc = architecture_doc();
  std::smatch m;
  if (!std::regex_search(doc, m, std::regex(pattern))) {
    ADD_FAILURE() << "docs/architecture.md has no text matching /" << pattern
                  << "/: say the number again where the code sets it";
    return {};
  }
  std::vector<double> v;
  for (std::size_t i = 1; i < m.size(); ++i) v.push_back(std::stod(m[i].str()));
  return v;
}

double seconds(const eprosima::fastrtps::Duration_t& d) {
  return static_cast<double>(d.seconds) + static_cast<double>(d.nanosec) * 1e-9;
}

TEST(ArchitectureDoc, TheMissionIsDurableWithTheLatestOne) {
  const dds::DataWriterQos q = mission_writer_qos();
  ASSERT_EQ(q.durability().kind, dds::TRANSIENT_LOCAL_DURABILITY_QOS);
  ASSERT_EQ(q.reliability().kind, dds::RELIABLE_RELIABILITY_QOS);
  const auto doc = numbers_in_doc(R"(`uavcov/mission` .*? reliable, transient-local, keep last (\d+))");
  ASSERT_EQ(doc.size(), 1u);
  EXPECT_EQ(doc[0], q.history().depth);
  EXPECT_EQ(q.history().kind, dds::KEEP_LAST_HISTORY_QOS);
}

TEST(ArchitectureDoc, ClockWindowsAndDepths) {
  const auto doc = numbers_in_doc(
      R"(keep-all writer bounded to (\d+) ticks, readers to (\d+) .*? heartbeat every (\d+) ms; real time: keep last (\d+) \(readers (\d+)\))");
  ASSERT_EQ(doc.size(), 5u);
  const dds::DataWriterQos lockstep = clock_writer_qos(TimeMode::lockstep);
  EXPECT_EQ(lockstep.history().kind, dds::KEEP_ALL_HISTORY_QOS);
  EXPECT_EQ(doc[0], lockstep.resource_limits().max_samples_per_instance);
  EXPECT_EQ(doc[0], bus::kLockstepWindow);
  EXPECT_EQ(doc[1], clock_reader_qos(TimeMode::lockstep).resource_limits().max_samples_per_instance);
  EXPECT_EQ(doc[2], 1000.0 * seconds(lockstep.reliable_writer_qos().times.heartbeatPeriod));
  EXPECT_EQ(doc[3], clock_writer_qos(TimeMode::realtime).history().depth);
  EXPECT_EQ(doc[4], clock_reader_qos(TimeMode::realtime).history().depth);
}

TEST(ArchitectureDoc, TruthIsAsTheClock) {
  EXPECT_EQ(truth_writer_qos(TimeMode::lockstep).resource_limits().max_samples_per_instance,
            clock_writer_qos(TimeMode::lockstep).resource_limits().max_samples_per_instance);
  EXPECT_EQ(truth_writer_qos(TimeMode::realtime).history().depth,
            clock_writer_qos(TimeMode::realtime).history().depth);
  EXPECT_EQ(truth_reader_qos(TimeMode::realtime).history().depth,
            clock_reader_qos(TimeMode::realtime).history().depth);
  numbers_in_doc(R"(`uavcov/target_truth` .*? \| as the clock \|)");
}

TEST(ArchitectureDoc, UavStateDepthsAndNoLiveliness) {
  const auto doc = numbers_in_doc(
      R"(keep last (\d+) in lockstep, (\d+) in real time; no liveliness of its own)");
  ASSERT_EQ(doc.size(), 2u);
  EXPECT_EQ(doc[0], state_writer_qos(TimeMode::lockstep, RadioDelivery::reliable).history().depth);
  EXPECT_EQ(doc[1], state_writer_qos(TimeMode::realtime, RadioDelivery::reliable).history().depth);
  // A finite lease on either side would cost timer wake-ups per state (qos.cpp).
  for (const TimeMode mode : {TimeMode::lockstep, TimeMode::realtime}) {
    EXPECT_EQ(state_writer_qos(mode, RadioDelivery::reliable).liveliness().lease_duration,
              eprosima::fastrtps::c_TimeInfinite);
    EXPECT_EQ(state_reader_qos(mode, {}, RadioDelivery::reliable).liveliness().lease_duration,
              eprosima::fastrtps::c_TimeInfinite);
  }
}

TEST(ArchitectureDoc, PresenceCarriesTheStateWritersLiveliness) {
  const auto doc = numbers_in_doc(
      R"(`uavcov/uav_presence` .*? liveliness manual by topic with a (\d+) s lease, asserted (\d+) times a lease)");
  ASSERT_EQ(doc.size(), 2u);
  const dds::DataWriterQos w = presence_writer_qos();
  const dds::DataReaderQos r = presence_reader_qos({});
  EXPECT_EQ(w.liveliness().kind, dds::MANUAL_BY_TOPIC_LIVELINESS_QOS);
  EXPECT_EQ(r.liveliness().kind, dds::MANUAL_BY_TOPIC_LIVELINESS_QOS);
  EXPECT_EQ(doc[0], seconds(w.liveliness().lease_duration));
  EXPECT_EQ(doc[0], seconds(r.liveliness().lease_duration));
  EXPECT_EQ(doc[1], bus::kAssertionsPerLease);
  // Liveliness assertions are heartbeats, which only reliable readers get.
  EXPECT_EQ(w.reliability().kind, dds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(r.reliability().kind, dds::RELIABLE_RELIABILITY_QOS);
}

TEST(ArchitectureDoc, BeliefKeepsTheLatestOfEach) {
  const auto doc = numbers_in_doc(R"(`uavcov/team_belief` .*? transient-local keep last (\d+))");
  ASSERT_EQ(doc.size(), 1u);
  EXPECT_EQ(doc[0], belief_writer_qos().history().depth);
  EXPECT_EQ(doc[0], belief_reader_qos({}).history().depth);
}

TEST(ArchitectureDoc, HeartbeatOfThePerTickWritersAgainstFastDdsDefault) {
  const auto doc = numbers_in_doc(
      R"(per-tick lockstep writers \(clock, truth, UAV state\) heartbeat every (\d+) ms.*?with the default (\d+) s period)");
  ASSERT_EQ(doc.size(), 2u);
  for (const dds::DataWriterQos& q : {clock_writer_qos(TimeMode::lockstep), truth_writer_qos(TimeMode::lockstep),
                                     state_writer_qos(TimeMode::lockstep, RadioDelivery::reliable)}) {
    EXPECT_EQ(doc[0], 1000.0 * seconds(q.reliable_writer_qos().times.heartbeatPeriod));
  }
  EXPECT_EQ(doc[0], 1000.0 * kLockstepHeartbeat);
  EXPECT_EQ(doc[1], seconds(dds::DATAWRITER_QOS_DEFAULT.reliable_writer_qos().times.heartbeatPeriod));
}

TEST(ArchitectureDoc, ParticipantLeaseAndSegments) {
  const auto lease = numbers_in_doc(R"(The participant lease is (\d+) s, announced every (\d+) s)");
  ASSERT_EQ(lease.size(), 2u);
  EXPECT_EQ(lease[0], kParticipantLease);
  EXPECT_EQ(lease[1], kParticipantLeaseAnnouncement);
  const auto segment = numbers_in_doc(R"(others (\d+) MB: every segment counts)");
  ASSERT_EQ(segment.size(), 1u);
  EXPECT_EQ(segment[0], static_cast<double>(BusOptions{}.shm_segment_bytes >> 20));
}

}  // namespace
}  // namespace uavcov::wire
