#pragma once
// The bus seam (DESIGN.md "The bus seam"): how the world, UAV and monitor nodes reach each
// other, topic by topic, with the guarantees the protocol builds on:
// - a reader made late still gets, on the durable topics (mission, terrain, uav_state,
//   team_belief, and a short history of clock and target_truth), the latest samples of every
//   writer and instance;
// - a state writer that neither writes nor asserts its liveliness for longer than its lease
//   (kLivelinessLease), or that goes away, is reported lost to every state reader;
// - handlers never run concurrently with each other or with the node's other entry points.
// Implementations: MemoryBus (memory_bus.hpp) for nodes in one process, DdsBus (idl/dds) between
// processes over Fast DDS.
#include "samples.hpp"

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>

namespace uavcov::bus {

// How long a UAV's state writer may go unannounced before it is lost (DESIGN.md: death noticed
// in about a second).
inline constexpr double kLivelinessLease = 1.0;

// How often a UAV asserts its liveliness per lease, whether it writes states (DdsBus) or has
// nothing to write (UavNode::keep_alive): often enough that a lossy link does not lose the UAV
// (with 30 % loss, all of a lease's 8 are lost with probability 7e-5; at 4 it was 8e-3, and a
// UAV waiting for the start on such a link was taken for lost), rarely enough to cost nothing
// per tick.
inline constexpr int kAssertionsPerLease = 8;

// Ticks the world may run ahead of the slowest lockstep reader before its writes wait.
inline constexpr std::int32_t kLockstepWindow = 32;

// One writer on the bus as its readers see it; 0 is no writer. Its upper 32 bits tell the
// participant (the process) it belongs to: both buses make them so, so that a receiver can accept
// a clock only from the participant that published the mission, and bind a UAV's id to one
// process (trust.hpp).
using WriterId = std::uint64_t;
inline std::uint32_t participant_of(WriterId writer) {
  return static_cast<std::uint32_t>(writer >> 32);
}

template <typename Sample>
using Handler = std::function<void(const std::shared_ptr<const Sample>&, WriterId)>;
using LostHandler = std::function<void(WriterId)>;

// What a reader is for; each bus turns it into its own means (DDS: the QoS of idl/dds/qos.cpp).
struct ReaderOptions {
  TimeMode mode = TimeMode::lockstep;
  std::int32_t uavs = 64;     // instances of the keyed UAV topics
  std::int32_t targets = 64;  // instances of the keyed target topics
  // Samples are checked against this mission's roster and targets when it is set (DdsBus drops
  // and counts those that name unknown ids). It must outlive the reader.
  const Mission* mission = nullptr;
  // Handle each sample on the transport's own thread as it arrives (DdsBus), instead of waking
  // the node's main thread: how a lockstep UAV answers a tick without a context switch. Such a
  // handler may not make or destroy readers and writers or flush: both buses refuse it. Its
  // writes to a writer that may block (the lockstep clock and truth) DdsBus hands to the main
  // thread, which makes them, in order, before anything else it does under the bus's lock.
  bool on_arrival = false;
  // Keep every sample, not only the latest of each instance (the monitor counts them).
  bool every_sample = false;
  // How the UAV states travel: a best-effort reader is the one that matches best-effort writers.
  RadioDelivery states = RadioDelivery::reliable;
  // A clock reader that needs only this UAV's camera frame (a lockstep UAV): the bus may leave
  // the other UAVs' frames out of the samples it hands over (DdsBus does, and so does not convert
  // them), so the handler must not look for them. 0: every frame.
  UavId only_frame_of = 0;
};

template <typename Sample>
class Writer {
 public:
  virtual ~Writer() = default;
  virtual void write(const Sample& sample) = 0;
  virtual void write(Sample&& sample) { write(static_cast<const Sample&>(sample)); }
  // A sample to fill and then write with write_loaned(), for a writer that publishes every tick:
  // MemoryBus lends one that no reader holds any more, with its buffers and an earlier sample's
  // values (every field must be set), so that neither allocates nor copies; by default, the
  // writer's own sample, written as write(const Sample&) writes.
  virtual Sample& loan() { return loaned_; }
  virtual void write_loaned() { write(static_cast<const Sample&>(loaned_)); }
  virtual std::int32_t matched_readers() const = 0;
  // Liveliness (state writers): every write asserts it; this asserts it without a sample.
  virtual void assert_alive() = 0;
  // Waits at most `seconds` until every matched reader has acknowledged what was written.
  virtual void flush(double seconds) = 0;

 private:
  Sample loaned_;
};

class Reader {
 public:
  virtual ~Reader() = default;
  virtual std::int32_t matched_writers() const = 0;
  // Samples dropped as malformed, by reason (never handed to the node).
  virtual std::map<std::string, std::int64_t> dropped() const = 0;
};

class Bus {
 public:
  virtual ~Bus() = default;

  virtual std::unique_ptr<Writer<MissionSample>> mission_writer() = 0;
  virtual std::unique_ptr<Writer<TerrainSample>> terrain_writer() = 0;
  virtual std::unique_ptr<Writer<ClockSample>> clock_writer(TimeMode mode) = 0;
  virtual std::unique_ptr<Writer<TruthSample>> truth_writer(TimeMode mode) = 0;
  // `delivery` is the scenario's comm.radio; the other topics are always reliable.
  virtual std::unique_ptr<Writer<StateSample>> state_writer(TimeMode mode, RadioDelivery delivery) = 0;
  virtual std::unique_ptr<Writer<BeliefSample>> belief_writer() = 0;

  virtual std::unique_ptr<Reader> read_missions(Handler<MissionSample> on_sample) = 0;
  virtual std::unique_ptr<Reader> read_terrain(Handler<TerrainSample> on_sample) = 0;
  virtual std::unique_ptr<Reader> read_clock(const ReaderOptions& options,
                                             Handler<ClockSample> on_sample) = 0;
  virtual std::unique_ptr<Reader> read_truth(const ReaderOptions& options,
                                             Handler<TruthSample> on_sample) = 0;
  // `on_lost`: a state writer lost its liveliness or went away.
  virtual std::unique_ptr<Reader> read_states(const ReaderOptions& options,
                                              Handler<StateSample> on_sample,
                                              LostHandler on_lost) = 0;
  virtual std::unique_ptr<Reader> read_beliefs(const ReaderOptions& options,
                                               Handler<BeliefSample> on_sample) = 0;
};

}  // namespace uavcov::bus
