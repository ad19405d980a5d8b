// A state writer's liveliness travels on topics::kUavPresence, not on the state topic
// (qos.cpp): what DdsBus promises on top of it (bus.hpp), on real participants in one process.
// Starts DDS participants: run inside tools/isolated. Every wait is bounded.
#include "dds_bus.hpp"
#include "topics.hpp"
#include "uavcovPubSubTypes.h"

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <memory>
#include <vector>

namespace uavcov::wire {
namespace {

namespace dds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;

BusOptions options() {
  BusOptions o;
  o.transport = Transport::local;
  o.domain = 91;  // none of the other suites' domains
  return o;
}

StateSample state(Tick tick) {
  StateSample s;
  s.session = 7;
  s.state.uav = 3;
  s.state.tick = tick;
  s.state.time = 0.1 * static_cast<double>(tick);
  s.state.sequence = tick;
  return s;
}

// One end of the bus: its node's loop is `spin` until `done` or `seconds` passed.
struct End {
  Doorbell doorbell;
  nodes::NullLog log;
  DdsBus bus{options(), doorbell, log};

  bool spin_until(const std::function<bool()>& done, double seconds,
                  const std::function<void()>& between = {}) {
    const auto deadline = Clock::now() + std::chrono::duration<double>(seconds);
    while (Clock::now() < deadline) {
      if (between) bus.exclusive(between);
      bus.spin(0.01);
      if (done()) return true;
    }
    return done();
  }
};

struct Received {
  std::vector<bus::WriterId> from;
  std::vector<bus::WriterId> lost;
};

std::unique_ptr<bus::Reader> read(End& end, Received& r) {
  bus::ReaderOptions o;
  o.mode = TimeMode::lockstep;
  return end.bus.read_states(
      o, [&r](const std::shared_ptr<const StateSample>&, bus::WriterId w) { r.from.push_back(w); },
      [&r](bus::WriterId w) { r.lost.push_back(w); });
}

TEST(Presence, AWriterThatGoesSilentIsLostWithinAboutALeaseAndOneThatWritesIsNot) {
  End uav, world;
  Received got;
  auto reader = read(world, got);
  auto writer = uav.bus.state_writer(TimeMode::lockstep, RadioDelivery::reliable);
  ASSERT_TRUE(world.spin_until([&] { return writer->matched_readers() > 0; }, 10.0));

  // Writing for three leases keeps it alive, although its presence is asserted a few times a
  // lease only.
  Tick tick = 0;
  world.spin_until([] { return false; }, 3.0 * bus::kLivelinessLease,
                   [&] { uav.bus.exclusive([&] { writer->write(state(++tick)); }); });
  ASSERT_FALSE(got.from.empty());
  EXPECT_TRUE(got.lost.empty()) << "a writer that writes was taken for lost";

  // Silent now: lost, as the writer of its states, within about a lease.
  const auto silent_since = Clock::now();
  ASSERT_TRUE(world.spin_until([&] { return !got.lost.empty(); }, 4.0 * bus::kLivelinessLease));
  const double after = std::chrono::duration<double>(Clock::now() - silent_since).count();
  EXPECT_LE(after, 2.0 * bus::kLivelinessLease);
  EXPECT_EQ(got.lost.front(), got.from.back());
}

TEST(Presence, AssertingWithoutWritingKeepsTheWriterAlive) {
  End uav, world;
  Received got;
  auto reader = read(world, got);
  auto writer = uav.bus.state_writer(TimeMode::lockstep, RadioDelivery::reliable);
  ASSERT_TRUE(world.spin_until([&] { return writer->matched_readers() > 0; }, 10.0));
  uav.bus.exclusive([&] { writer->write(state(1)); });
  ASSERT_TRUE(world.spin_until([&] { return !got.from.empty(); }, 5.0));

  // As UavNode::keep_alive does while it has nothing to write.
  auto next = Clock::now();
  world.spin_until([] { return false; }, 3.0 * bus::kLivelinessLease, [&] {
    if (Clock::now() < next) return;
    uav.bus.exclusive([&] { writer->assert_alive(); });
    next = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                              std::chrono::duration<double>(bus::kLivelinessLease / bus::kAssertionsPerLease));
  });
  EXPECT_TRUE(got.lost.empty()) << "a writer that asserts its liveliness was taken for lost";
}

TEST(Presence, SamplesOnThePresenceTopicAreCountedAndDropped) {
  End world;
  Received got;
  auto reader = read(world, got);
  // A peer that writes what the topic never carries.
  Participant peer(options());
  dds::DataWriter* w = peer.writer(peer.topic<UavStatePubSubType>(topics::kUavPresence),
                                   presence_writer_qos());
  ASSERT_TRUE(world.spin_until(
      [&] {
        dds::PublicationMatchedStatus s;
        w->get_publication_matched_status(s);
        return s.current_count > 0;
      },
      10.0));
  UavState sample;
  sample.uav_id(3);
  ASSERT_TRUE(w->write(&sample));
  ASSERT_TRUE(world.spin_until([&] { return !reader->dropped().empty(); }, 5.0));
  EXPECT_EQ(reader->dropped().begin()->second, 1);
  EXPECT_TRUE(got.from.empty());
  peer.publisher()->delete_datawriter(w);
}

}  // namespace
}  // namespace uavcov::wire
