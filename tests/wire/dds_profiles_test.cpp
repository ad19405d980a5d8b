// --dds-profile's per-topic profiles (qos.hpp TopicProfiles) and the naming of topics and types
// as a real participant registers them. Starts DDS participants: run inside tools/isolated.
#include "dds_bus.hpp"
#include "participant.hpp"
#include "qos.hpp"
#include "topics.hpp"
#include "uavcovPubSubTypes.h"

#include <fastdds/dds/topic/Topic.hpp>
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace uavcov::wire {
namespace {

namespace dds = eprosima::fastdds::dds;
namespace fs = std::filesystem;

// A file of its own name for each test. Fast DDS's factory keeps every profile it loaded, so
// the topic profiles the participants load all come from one file (kProfiles); the files of
// the refused profiles are read by TopicProfiles::load only.
fs::path write_file(const std::string& name, const std::string& text) {
  const fs::path path = fs::temp_directory_path() /
                        ("uavcov-profiles-" + std::to_string(::getpid()) + "-" + name + ".xml");
  std::ofstream(path) << text;
  return path;
}

const char* const kProfiles = R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <data_writer profile_name="uavcov/uav_state">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>9</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
      </qos>
    </data_writer>
    <data_reader profile_name="uavcov/team_belief">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>3</depth></historyQos>
      </topic>
    </data_reader>
    <data_writer profile_name="another_application_writer">
      <qos><partition><names><name>theirs</name></names></partition></qos>
    </data_writer>
  </profiles>
</dds>
)";

class DdsProfiles : public testing::Test {
 protected:
  static void SetUpTestSuite() { file_ = new fs::path(write_file("topics", kProfiles)); }
  static void TearDownTestSuite() {
    fs::remove(*file_);
    delete file_;
  }
  static BusOptions options(Naming naming = Naming::uavcov) {
    BusOptions o;
    o.profile_file = file_->string();
    o.transport = Transport::local;
    o.naming = naming;
    return o;
  }
  static fs::path* file_;
};

fs::path* DdsProfiles::file_ = nullptr;

TEST_F(DdsProfiles, WriterProfileChangesWhatItNamesAndTheWriterHasIt) {
  Participant participant(options());
  const TopicProfiles profiles = TopicProfiles::load(file_->string());
  dds::DataWriterQos q = state_writer_qos(TimeMode::lockstep, RadioDelivery::reliable);
  const dds::DataWriterQos ours = q;
  ASSERT_EQ(ours.reliability().kind, dds::RELIABLE_RELIABILITY_QOS);
  profiles.apply(topics::kUavState, *participant.publisher(), q);
  EXPECT_EQ(q.reliability().kind, dds::BEST_EFFORT_RELIABILITY_QOS);
  EXPECT_EQ(q.history().depth, 9);
  // What the profile does not name stays uavcov's: liveliness (none: its presence has it),
  // durability, the heartbeat.
  EXPECT_EQ(q.liveliness().lease_duration, ours.liveliness().lease_duration);
  EXPECT_EQ(q.durability().kind, dds::TRANSIENT_LOCAL_DURABILITY_QOS);
  EXPECT_EQ(q.reliable_writer_qos().times.heartbeatPeriod,
            ours.reliable_writer_qos().times.heartbeatPeriod);
  // The deeper history would not fit uavcov's limits: they grew with it.
  EXPECT_GE(q.resource_limits().max_samples_per_instance, 9);

  dds::DataWriter* writer = participant.writer(
      participant.topic<UavStatePubSubType>(topics::kUavState), q);
  ASSERT_NE(writer, nullptr);
  EXPECT_EQ(writer->get_qos().reliability().kind, dds::BEST_EFFORT_RELIABILITY_QOS);
  EXPECT_EQ(writer->get_qos().history().depth, 9);
}

TEST_F(DdsProfiles, ReaderProfileChangesTheReader) {
  Participant participant(options());
  const TopicProfiles profiles = TopicProfiles::load(file_->string());
  dds::DataReaderQos q = belief_reader_qos({2, 3});
  ASSERT_EQ(q.history().depth, 1);
  profiles.apply(topics::kTeamBelief, *participant.subscriber(), q);
  EXPECT_EQ(q.history().depth, 3);
  EXPECT_EQ(q.reliability().kind, dds::RELIABLE_RELIABILITY_QOS);
  dds::DataReader* reader = participant.reader(
      participant.topic<BeliefSnapshotPubSubType>(topics::kTeamBelief), q);
  ASSERT_NE(reader, nullptr);
  EXPECT_EQ(reader->get_qos().history().depth, 3);
}

TEST_F(DdsProfiles, TopicWithoutAProfileKeepsUavcovsQos) {
  Participant participant(options());
  const TopicProfiles profiles = TopicProfiles::load(file_->string());
  dds::DataWriterQos q = clock_writer_qos(TimeMode::lockstep);
  const dds::DataWriterQos ours = q;
  profiles.apply(topics::kClock, *participant.publisher(), q);
  EXPECT_TRUE(q == ours);
  // A reader profile of a topic changes none of its writers.
  dds::DataWriterQos belief = belief_writer_qos();
  const dds::DataWriterQos belief_ours = belief;
  profiles.apply(topics::kTeamBelief, *participant.publisher(), belief);
  EXPECT_TRUE(belief == belief_ours);
}

// The warnings a bus logs, from whichever middleware thread.
class WarningLog final : public nodes::Log {
 public:
  void write(nodes::Level level, std::string_view line) override {
    if (level != nodes::Level::warning) return;
    {
      const std::lock_guard<std::mutex> guard(mutex_);
      lines_.emplace_back(line);
    }
    changed_.notify_all();
  }
  // Whether a warning containing `text` came within `seconds`.
  bool wait_for(const std::string& text, double seconds) {
    std::unique_lock<std::mutex> lock(mutex_);
    return changed_.wait_for(lock, std::chrono::duration<double>(seconds), [&] {
      for (const std::string& l : lines_) {
        if (l.find(text) != std::string::npos) return true;
      }
      return false;
    });
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<std::string> lines_;
};

// A profile that makes the UAV state writer best effort: uavcov's reliable state readers do not
// match it, and both sides say which policy (docs/interop.md).
TEST_F(DdsProfiles, IncompatibleQosIsWarnedOfOnBothSides) {
  Doorbell bell;
  WarningLog writer_log;
  WarningLog reader_log;
  DdsBus tuned(options(), bell, writer_log);
  BusOptions plain_options;
  plain_options.transport = Transport::local;
  DdsBus plain(plain_options, bell, reader_log);
  const auto reader = plain.read_states(
      {}, [](const std::shared_ptr<const StateSample>&, bus::WriterId) {}, [](bus::WriterId) {});
  const auto writer = tuned.state_writer(TimeMode::lockstep, RadioDelivery::reliable);
  EXPECT_TRUE(reader_log.wait_for(
      "a writer of uavcov/uav_state offers QoS our reader does not accept (reliability)", 20.0));
  EXPECT_TRUE(writer_log.wait_for(
      "a reader of uavcov/uav_state requests QoS our writer does not offer (reliability)", 20.0));
}

TEST(TopicProfilesLoad, ElementUavcovDoesNotApplyIsOneClearError) {
  const fs::path file = write_file("partition", R"(<dds><profiles>
    <data_writer profile_name="uavcov/clock">
      <qos><partition><names><name>a</name></names></partition></qos>
    </data_writer></profiles></dds>)");
  try {
    TopicProfiles::load(file.string());
    ADD_FAILURE() << "a partition was accepted";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file.string()), std::string::npos) << what;
    EXPECT_NE(what.find("uavcov/clock"), std::string::npos) << what;
    EXPECT_NE(what.find("qos.partition.names.name"), std::string::npos) << what;
  }
  fs::remove(file);
}

TEST(TopicProfilesLoad, ProfileNamedAfterNoTopicIsRefused) {
  const fs::path file = write_file("typo", R"(<dds><profiles>
    <data_reader profile_name="uavcov/uav_states">
      <topic><historyQos><depth>2</depth></historyQos></topic>
    </data_reader></profiles></dds>)");
  try {
    TopicProfiles::load(file.string());
    ADD_FAILURE() << "a profile of no topic was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("'uavcov/uav_states' is named after no uavcov topic"),
              std::string::npos)
        << e.what();
  }
  fs::remove(file);
}

TEST(TopicProfilesLoad, MalformedXmlNamesTheLine) {
  const fs::path file = write_file("malformed", "<dds>\n<profiles>\n<data_writer>\n</dds>\n");
  try {
    TopicProfiles::load(file.string());
    ADD_FAILURE() << "malformed XML was accepted";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file.string()), std::string::npos) << what;
    EXPECT_NE(what.find("(line "), std::string::npos) << what;
  }
  fs::remove(file);
}

TEST(ParticipantNaming, Ros2NamesAreWhatTheParticipantAnnounces) {
  BusOptions o;
  o.transport = Transport::local;
  o.naming = Naming::ros2;
  Participant participant(o);
  dds::Topic* topic = participant.topic<UavStatePubSubType>(topics::kUavState);
  EXPECT_EQ(topic->get_name(), "rt/uavcov/uav_state");
  EXPECT_EQ(topic->get_type_name(), "uavcov_msgs::msg::dds_::UavState_");
  // The same topic asked for again is the same entity.
  EXPECT_EQ(participant.topic<UavStatePubSubType>(topics::kUavState), topic);
}

TEST(ParticipantNaming, UavcovNamesByDefault) {
  BusOptions o;
  o.transport = Transport::local;
  EXPECT_EQ(o.domain, kDefaultDomain);
  Participant participant(o);
  dds::Topic* topic = participant.topic<ClockPubSubType>(topics::kClock);
  EXPECT_EQ(topic->get_name(), "uavcov/clock");
  EXPECT_EQ(topic->get_type_name(), "uavcov::wire::Clock");
}

}  // namespace
}  // namespace uavcov::wire
