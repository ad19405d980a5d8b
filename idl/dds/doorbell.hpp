#pragma once
// Wakes a process's main loop when data arrives. Readers get it as their listener; the
// callbacks (middleware threads) only ring it, and the main thread takes the samples, so all
// the logic stays single-threaded. Measured faster than a WaitSet on Fast DDS 2.9 (the
// WaitSet's wake-up added milliseconds per tick: 120 against over 1000 lockstep ticks/s).
#include <fastdds/dds/subscriber/DataReaderListener.hpp>

#include <condition_variable>
#include <cstdint>
#include <mutex>

namespace uavcov::wire {

class Doorbell : public eprosima::fastdds::dds::DataReaderListener {
 public:
  void on_data_available(eprosima::fastdds::dds::DataReader*) override { ring(); }
  void on_liveliness_changed(eprosima::fastdds::dds::DataReader*,
                             const eprosima::fastdds::dds::LivelinessChangedStatus&) override {
    ring();
  }
  void on_subscription_matched(eprosima::fastdds::dds::DataReader*,
                               const eprosima::fastdds::dds::SubscriptionMatchedStatus&) override {
    ring();
  }

  void ring() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++rings_;
    }
    rung_.notify_all();
  }

  // Returns when the bell rang since the last wait returned, or after `seconds`.
  void wait(double seconds) { wait_for_rings(1, seconds); }

  // Returns when it rang `rings` times since the last wait returned, or after `seconds`: for a
  // reader that takes its samples in batches (the monitor), each wake-up costs more than a
  // sample.
  void wait_for_rings(std::uint64_t rings, double seconds) {
    std::unique_lock<std::mutex> lock(mutex_);
    rung_.wait_for(lock, std::chrono::duration<double>(seconds),
                   [this, rings] { return rings_ - seen_ >= rings; });
    seen_ = rings_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable rung_;
  std::uint64_t rings_ = 0;
  std::uint64_t seen_ = 0;
};

}  // namespace uavcov::wire
