#include "stop_signal.hpp"

#include <pthread.h>

#include <csignal>

namespace uavcov::wire {

namespace {

sigset_t stop_set() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGUSR2);  // our own wake-up, to end the waiter thread
  return set;
}

}  // namespace

StopSignal::StopSignal() {
  const sigset_t set = stop_set();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  waiter_ = std::thread([this] {
    const sigset_t waited = stop_set();
    for (;;) {
      int number = 0;
      if (sigwait(&waited, &number) != 0) continue;
      if (number == SIGUSR2) return;
      signal_ = number;
      request();
    }
  });
}

StopSignal::~StopSignal() {
  pthread_kill(waiter_.native_handle(), SIGUSR2);
  waiter_.join();
}

void StopSignal::request() {
  requested_ = true;
  doorbell_.ring();
}

}  // namespace uavcov::wire
