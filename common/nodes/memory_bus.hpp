#pragma once
// The in-memory twin of the DDS bus (Drake's in-memory LCM in spirit): every node of one process
// joins the same MemoryBus as a participant of its own, and samples are delivered by deliver(),
// in the order they were written, on the caller's thread. It keeps the guarantees of bus.hpp
// (durable samples for late readers, lost state writers, no handler inside another) and adds
// what a test needs to break them: a participant can be cut off and reconnected, and a
// participant that goes away takes its writers with it. Single-threaded: one caller at a time.
#include "bus.hpp"
#include "node.hpp"

#include <array>
#include <cstddef>
#include <deque>
#include <memory>
#include <string>
#include <vector>

namespace uavcov::bus {

class MemoryBus {
 public:
  // `lease`: how long a state writer may be silent before it is lost (the DDS QoS has
  // kLivelinessLease; a test may ask for a shorter one, to check the writers' margin).
  explicit MemoryBus(const nodes::Timebase& time, double lease = kLivelinessLease);
  ~MemoryBus();
  MemoryBus(const MemoryBus&) = delete;
  MemoryBus& operator=(const MemoryBus&) = delete;

  // A participant: the bus one node is given. It must outlive the readers and writers made on
  // it, and the MemoryBus must outlive it. Destroying a node (its readers and writers) is the
  // death of that process: its state readers' peers hear that its writers are lost.
  std::unique_ptr<Bus> join(const std::string& name);

  // Delivers queued samples and lost-writer events in order, including those that handlers write
  // meanwhile, at most `most` of them; once the queue is empty, reports the state writers whose
  // lease lapsed. Returns how many it delivered.
  // @throws std::logic_error when an on-arrival handler did what bus.hpp forbids it.
  std::size_t deliver(std::size_t most = static_cast<std::size_t>(-1));

  // A partition: a participant cut off reaches no one and is reached by no one, and its state
  // writers are lost once their lease lapses. Reconnected, it gets the durable samples again
  // (as DDS resends a reliable history) and its writers' samples reach the others again.
  void set_connected(const Bus& participant, bool connected);

  struct Detail;  // what the participants, readers and writers share (memory_bus.cpp)

 private:
  std::unique_ptr<Detail> detail_;
};

}  // namespace uavcov::bus
