#pragma once
// The bus seam over Fast DDS: each topic's samples converted (and validated) at the edge by
// wire_convert, with the QoS of qos.cpp, on one participant per process. The shell drives it:
// spin() wakes on the doorbell and hands every pending sample to its node's handler; a reader
// made `on_arrival` hands its samples over on the middleware's receive thread instead, when it
// can take the bus's lock at once (it never waits for it, so the receive thread can never be
// stuck behind the node). Either way one lock serialises every handler and the shell's calls.
// Such a handler's writes to a writer that may block go out from the main thread
// (hand_over_write).
#include "bus.hpp"
#include "doorbell.hpp"
#include "node.hpp"
#include "participant.hpp"
#include "qos.hpp"
#include "security.hpp"

#include <fastdds/dds/common/InstanceHandle.hpp>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

namespace uavcov::wire {

class DdsBus final : public bus::Bus {
 public:
  // `doorbell` wakes the shell's loop (the stop signal rings it too); `log` hears of dropped
  // samples, and of matches and incompatible QoS from middleware threads (it must be
  // thread-safe). Each topic's QoS is qos.cpp's, with the options' profile file's per-topic
  // profiles on top (TopicProfiles).
  // @throws std::runtime_error when the participant cannot be created or the profile file has a
  // profile uavcov cannot apply.
  DdsBus(const BusOptions& options, Doorbell& doorbell, nodes::Log& log);
  ~DdsBus() override;
  DdsBus(const DdsBus&) = delete;
  DdsBus& operator=(const DdsBus&) = delete;

  // Waits until the doorbell rang `rings` times or `seconds` passed, then hands every pending
  // sample to its handler, under the lock.
  void spin(double seconds, std::uint64_t rings = 1);
  // Runs `f` under the lock that serialises the handlers (after the writes handed over by
  // on-arrival handlers, so that every writer's samples go out in the order written).
  template <typename F>
  void exclusive(F&& f) {
    std::lock_guard<std::mutex> guard(lock_);
    run_handed_over_writes();
    f();
  }
  // An on-arrival handler's write to a writer that may block (a keep-all history waits for its
  // slowest reader's acknowledgements, which this very receive thread would bring): handed to
  // the main thread, which makes it as soon as it holds the lock next. Under the lock.
  void hand_over_write(std::function<void()> write);
  // Called under the lock after samples were handled on arrival: the shell rings its doorbell
  // there when the node wants its poll() now.
  void after_arrival(std::function<void()> hook) { after_arrival_ = std::move(hook); }

  std::unique_ptr<bus::Writer<MissionSample>> mission_writer() override;
  std::unique_ptr<bus::Writer<TerrainSample>> terrain_writer() override;
  std::unique_ptr<bus::Writer<ClockSample>> clock_writer(TimeMode mode) override;
  std::unique_ptr<bus::Writer<TruthSample>> truth_writer(TimeMode mode) override;
  std::unique_ptr<bus::Writer<StateSample>> state_writer(TimeMode mode,
                                                         RadioDelivery delivery) override;
  std::unique_ptr<bus::Writer<BeliefSample>> belief_writer() override;

  std::unique_ptr<bus::Reader> read_missions(bus::Handler<MissionSample> on_sample) override;
  std::unique_ptr<bus::Reader> read_terrain(bus::Handler<TerrainSample> on_sample) override;
  std::unique_ptr<bus::Reader> read_clock(const bus::ReaderOptions& options,
                                          bus::Handler<ClockSample> on_sample) override;
  std::unique_ptr<bus::Reader> read_truth(const bus::ReaderOptions& options,
                                          bus::Handler<TruthSample> on_sample) override;
  std::unique_ptr<bus::Reader> read_states(const bus::ReaderOptions& options,
                                           bus::Handler<StateSample> on_sample,
                                           bus::LostHandler on_lost) override;
  std::unique_ptr<bus::Reader> read_beliefs(const bus::ReaderOptions& options,
                                            bus::Handler<BeliefSample> on_sample) override;

  // A sample as a reader took it off the wire, before conversion and validation.
  struct WireSample {
    const char* topic;        // topics.hpp
    const char* type_name;    // the IDL type, "uavcov::wire::Clock"
    const std::uint8_t* cdr;  // serialized as the middleware sends it, encapsulation first
    std::size_t size;
    std::int64_t source_time_ns;  // the writer's timestamp
  };
  // Hands every sample that a reader takes and gives its node (malformed ones too) to `tap`,
  // just before it is converted: under the lock, on the thread that handles it. For recorders
  // (tools/record); set it before the first reader is made.
  void tap(std::function<void(const WireSample&)> tap) { tap_ = std::move(tap); }

  // Whether `writer` belongs to a participant holding uav<N>'s certificate; always on an open
  // bus. Under the lock (it caches the keys).
  bool certified(UavId uav, const eprosima::fastdds::dds::InstanceHandle_t& writer);
  // The raw participant, for the few tools that need Fast DDS itself.
  Participant& participant() { return participant_; }

  struct Core;  // one reader's listener and handler (dds_bus.cpp)

 private:
  template <typename Wire, typename PubSub, typename Sample>
  std::unique_ptr<bus::Reader> make_reader(const char* topic, const char* what,
                                           const eprosima::fastdds::dds::DataReaderQos& qos,
                                           const bus::ReaderOptions& options,
                                           bus::Handler<Sample> on_sample,
                                           bus::LostHandler on_lost,
                                           const eprosima::fastdds::dds::DataReaderQos* presence =
                                               nullptr);
  template <typename Wire, typename PubSub, typename Sample>
  std::unique_ptr<bus::Writer<Sample>> make_writer(const char* topic,
                                                   const eprosima::fastdds::dds::DataWriterQos& qos);
  void refuse_on_receive_thread(const char* what) const;
  void delete_retired();
  void run_handed_over_writes();

  Participant participant_;
  TopicProfiles profiles_;
  Doorbell& doorbell_;
  nodes::Log& log_;
  std::mutex lock_;
  std::function<void()> after_arrival_;
  std::vector<std::function<void()>> handed_over_;  // writes of on-arrival handlers, in order
  std::function<void(const WireSample&)> tap_;
  std::filesystem::path security_dir_;       // DDS Security (ids bound to certificates) if set
  std::map<UavId, IdentityKey> uav_keys_;    // GUID prefix heads of uav<N>'s certificate
  std::vector<std::shared_ptr<Core>> readers_;
  // Readers the node let go of: their DDS reader is deleted outside any handler, and their
  // listener lives as long as the bus, since the middleware may still be calling it.
  std::vector<std::shared_ptr<Core>> retired_;
  std::vector<std::shared_ptr<Core>> detached_;

  friend struct Core;
};

}  // namespace uavcov::wire
