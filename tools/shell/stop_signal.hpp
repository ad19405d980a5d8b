#pragma once
// SIGINT and SIGTERM ring the process's doorbell: its main loop wakes up on a signal like on
// data, and shuts down through the normal path (report written, entities deleted). The signals
// are blocked in every thread and taken by one thread with sigwait, so nothing unsafe runs in a
// signal handler.
#include "doorbell.hpp"

#include <atomic>
#include <thread>

namespace uavcov::wire {

class StopSignal {
 public:
  // Call at the start of main, before any thread (Fast DDS's included) is created.
  StopSignal();
  ~StopSignal();
  StopSignal(const StopSignal&) = delete;
  StopSignal& operator=(const StopSignal&) = delete;

  bool requested() const { return requested_.load(); }
  int signal_number() const { return signal_.load(); }
  // The process's doorbell: readers take it as their listener, the main loop waits on it.
  Doorbell& doorbell() { return doorbell_; }
  // Stops the process from inside (as a signal would).
  void request();

 private:
  std::atomic<bool> requested_{false};
  std::atomic<int> signal_{0};
  Doorbell doorbell_;
  std::thread waiter_;
};

}  // namespace uavcov::wire
