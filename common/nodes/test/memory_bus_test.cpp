// The in-memory bus keeps the guarantees of bus.hpp that the protocol builds on: order, durable
// samples for late readers, lost state writers, partitions, and what an on-arrival handler may
// not do.
#include "memory_bus.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace uavcov::bus {
namespace {

StateSample state(UavId uav, Tick tick) {
  UavState s;
  s.uav = uav;
  s.tick = tick;
  return {std::string(1, 'm'), 0, s};
}

class MemoryBusTest : public ::testing::Test {
 protected:
  nodes::ManualTimebase time;
  MemoryBus bus{time};
  std::unique_ptr<Bus> a = bus.join("a");
  std::unique_ptr<Bus> b = bus.join("b");
  std::vector<std::pair<UavId, Tick>> heard;
  std::vector<WriterId> lost;

  std::unique_ptr<Reader> read_states_on(Bus& on, ReaderOptions options = {}) {
    return on.read_states(
        options,
        [this](const std::shared_ptr<const StateSample>& s, WriterId) {
          heard.emplace_back(s->state.uav, s->state.tick);
        },
        [this](WriterId w) { lost.push_back(w); });
  }
};

TEST_F(MemoryBusTest, DeliversInTheOrderWrittenOnlyWhenAsked) {
  const auto reader = read_states_on(*b);
  const auto w1 = a->state_writer(TimeMode::lockstep, RadioDelivery::reliable);
  const auto w2 = b->state_writer(TimeMode::lockstep, RadioDelivery::reliable);
  w1->write(state(1, 0));
  w2->write(state(2, 0));
  w1->write(state(1, 1));
  EXPECT_TRUE(heard.empty());
  EXPECT_EQ(bus.deliver(), 3u);
  EXPECT_EQ(heard, (std::vector<std::pair<UavId, Tick>>{{1, 0}, {2, 0}, {1, 1}}));
}

TEST_F(MemoryBusTest, ALateReaderGetsTheLatestSampleOfEachWriterAndInstance) {
  const auto w1 = a->state_writer(TimeMode::lockstep, RadioDelivery::reliable);
  const auto w2 = a->state_writer(TimeMode::lockstep, RadioDelivery::reliable);
  w1->write(state(1, 0));
  w1->write(state(1, 1));
  w2->write(state(2, 5));
  bus.deliver();
  const auto reader = read_states_on(*b);
  bus.deliver();
  EXPECT_EQ(heard, (std::vector<std::pair<UavId, Tick>>{{1, 1}, {2, 5}}));
  EXPECT_EQ(reader->matched_writers(), 2);
  EXPECT_EQ(w1->matched_readers(), 1);
}

TEST_F(MemoryBusTest, AStateWriterThatGoesAwayIsLostAtOnce) {
  const auto reader = read_states_on(*b);
  auto writer = a->state_writer(TimeMode::lockstep, RadioDelivery::reliable);
  writer->write(state(1, 0));
  bus.deliver();
  writer.reset();
  bus.deliver();
  EXPECT_EQ(lost.size(), 1u);
}

TEST_F(MemoryBusTest, AStateWriterSilentForALeaseIsLostAndAssertingKeepsItAlive) {
  const auto reader = read_states_on(*b);
  const auto writer = a->state_writer(TimeMode::lockstep, RadioDelivery::reliable);
  writer->write(state(1, 0));
  time.advance_to(0.9 * kLivelinessLease);
  writer->assert_alive();
  time.advance_to(1.8 * kLivelinessLease);
  bus.deliver();
  EXPECT_TRUE(lost.empty());
  time.advance_to(1.9 * kLivelinessLease);
  bus.deliver();
  EXPECT_EQ(lost.size(), 1u);
}

TEST_F(MemoryBusTest, APartitionCutsBothWaysAndHealingResendsTheDurableSamples) {
  const auto on_b = read_states_on(*b);
  const auto writer = a->state_writer(TimeMode::lockstep, RadioDelivery::reliable);
  bus.set_connected(*a, false);
  writer->write(state(1, 7));
  bus.deliver();
  EXPECT_TRUE(heard.empty());
  EXPECT_EQ(writer->matched_readers(), 0);
  // The cut-off participant still hears itself.
  const auto on_a = read_states_on(*a);
  bus.deliver();
  EXPECT_EQ(heard, (std::vector<std::pair<UavId, Tick>>{{1, 7}}));
  heard.clear();
  bus.set_connected(*a, true);
  bus.deliver();
  EXPECT_EQ(heard, (std::vector<std::pair<UavId, Tick>>{{1, 7}}));
}

// A clock of tick k whose values all tell k: a recycled sample written into would show another.
void fill_clock(ClockSample& c, Tick k) {
  c.mission_id = "mission " + std::to_string(k % 7);
  c.tick = k;
  c.time = static_cast<double>(k);
  c.states.resize(3);
  for (std::size_t i = 0; i < c.states.size(); ++i) {
    UavState& s = c.states[i];  // its other fields are never set: they stay as they are
    s.uav = static_cast<UavId>(i + 1);
    s.tick = k;
    s.observed.assign(2, Observation{static_cast<TargetId>(k), 0.0, Vec2::Zero(), Vec2::Zero()});
  }
  c.frames.clear();
}

bool tells(const ClockSample& c, Tick k) {
  ClockSample expected;
  fill_clock(expected, k);
  return c == expected;
}

// The writer recycles its samples (memory_bus.cpp): never one that a reader, the delivery queue or
// a late reader's history still holds.
TEST_F(MemoryBusTest, ASampleAReaderHoldsKeepsItsValueWhileItsWriterRecyclesSamples) {
  std::vector<std::shared_ptr<const ClockSample>> held;
  const auto reader = b->read_clock({}, [&](const std::shared_ptr<const ClockSample>& c, WriterId) {
    if (c->tick % 5 == 0) held.push_back(c);  // some kept for good, the others let go
  });
  const auto writer = a->clock_writer(TimeMode::lockstep);
  ClockSample sample;
  constexpr Tick kTicks = 600;
  for (Tick k = 0; k < kTicks; ++k) {
    if (k % 3 == 0) {  // filled in place
      fill_clock(writer->loan(), k);
      writer->write_loaned();
    } else {
      fill_clock(sample, k);
      if (k % 3 == 1) {
        writer->write(static_cast<const ClockSample&>(sample));
      } else {
        writer->write(std::move(sample));
      }
    }
    if (k % 4 == 0) bus.deliver();  // some wait in the queue while more are written
  }
  bus.deliver();
  ASSERT_EQ(held.size(), static_cast<std::size_t>(kTicks / 5));
  for (std::size_t i = 0; i < held.size(); ++i) {
    EXPECT_TRUE(tells(*held[i], static_cast<Tick>(5 * i))) << "held sample " << 5 * i;
  }
  // The history a late reader gets is intact too: the last kLockstepWindow clocks, oldest first.
  std::vector<std::shared_ptr<const ClockSample>> late;
  const auto late_reader = b->read_clock(
      {}, [&](const std::shared_ptr<const ClockSample>& c, WriterId) { late.push_back(c); });
  bus.deliver();
  ASSERT_EQ(late.size(), static_cast<std::size_t>(kLockstepWindow));
  for (std::size_t i = 0; i < late.size(); ++i) {
    EXPECT_TRUE(tells(*late[i], kTicks - kLockstepWindow + static_cast<Tick>(i)));
  }
}

TEST_F(MemoryBusTest, ALoanedSampleComesWithTheBuffersOfOneNoOneHolds) {
  std::vector<Tick> heard_ticks;
  const auto reader = b->read_clock(
      {}, [&](const std::shared_ptr<const ClockSample>& c, WriterId) {
        heard_ticks.push_back(c->tick);
        EXPECT_TRUE(tells(*c, c->tick));
      });
  const auto writer = a->clock_writer(TimeMode::lockstep);
  std::set<const UavState*> buffers;
  int came_with_buffers = 0;
  constexpr int kWrites = 1000;
  for (Tick k = 0; k < kWrites; ++k) {
    ClockSample& sample = writer->loan();
    if (sample.states.capacity() >= 3 && !sample.states.empty() &&
        sample.states[0].observed.capacity() >= 2) {
      ++came_with_buffers;
    }
    fill_clock(sample, k);
    buffers.insert(sample.states.data());
    writer->write_loaned();
    bus.deliver();
  }
  // Every sample reached the reader with its own values; after the pool's first round every
  // loan brings an earlier sample's buffers, and the samples' vectors are a bounded set,
  // allocated once each.
  ASSERT_EQ(heard_ticks.size(), static_cast<std::size_t>(kWrites));
  for (std::size_t i = 0; i < heard_ticks.size(); ++i) EXPECT_EQ(heard_ticks[i], static_cast<Tick>(i));
  EXPECT_GE(came_with_buffers, kWrites - 2 * kLockstepWindow);
  EXPECT_LE(buffers.size(), static_cast<std::size_t>(2 * kLockstepWindow));
}

TEST_F(MemoryBusTest, AnOnArrivalHandlerMayNotMakeAReader) {
  ReaderOptions options;
  options.on_arrival = true;
  std::unique_ptr<Reader> made;
  const auto reader = b->read_clock(options, [&](const auto&, WriterId) {
    made = b->read_missions([](const auto&, WriterId) {});
  });
  const auto writer = a->clock_writer(TimeMode::lockstep);
  writer->write(ClockSample{});
  EXPECT_THROW(bus.deliver(), std::logic_error);
  EXPECT_EQ(made, nullptr);
}

TEST_F(MemoryBusTest, AnOrdinaryHandlerMayMakeReadersAndWriters) {
  std::unique_ptr<Reader> made;
  std::unique_ptr<Writer<StateSample>> writer_made;
  const auto reader = b->read_missions([&](const auto&, WriterId) {
    made = read_states_on(*b);
    writer_made = b->state_writer(TimeMode::lockstep, RadioDelivery::reliable);
    writer_made->write(state(2, 0));
  });
  const auto writer = a->mission_writer();
  writer->write(MissionSample{});
  bus.deliver();
  EXPECT_EQ(heard, (std::vector<std::pair<UavId, Tick>>{{2, 0}}));
}

}  // namespace
}  // namespace uavcov::bus
