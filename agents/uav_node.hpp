#pragma once
// uavcov-uav: one UAV as its own process. Needs only its id and the domain: the mission and the
// terrain come from the world's durable topics. A thin adapter around common/uav_agent.
#include "participant.hpp"
#include "stop_signal.hpp"
#include "uav_agent.hpp"

#include <memory>

namespace uavcov::agents {

struct UavConfig {
  UavId id = 0;
  AgentOptions agent;
  double world_timeout = 2.0;   // s without a camera frame before holding (real time)
  double identity_check = 1.0;  // s spent looking for another process with the same id
  bool quiet = false;
  wire::BusOptions bus;
};

class UavNode {
 public:
  UavNode(UavConfig config, wire::StopSignal& stop);
  ~UavNode();
  UavNode(const UavNode&) = delete;
  UavNode& operator=(const UavNode&) = delete;

  // Returns the process exit code: 0 when the mission ended or on a stop signal, 2 when the id
  // is taken or not in the roster, 1 on other failures.
  int run();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace uavcov::agents
