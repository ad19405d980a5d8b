#pragma once
// uavcov-monitor: listens to the bus only. Computes coverage and revisit statistics from the
// world's ground truth and the UAVs' published poses, independently of what the UAVs claim,
// prints live progress and writes the report folder (the same one `uavcov sim` writes).
#include "participant.hpp"
#include "stop_signal.hpp"

#include <filesystem>
#include <memory>

namespace uavcov::monitor {

struct MonitorConfig {
  std::filesystem::path out;     // empty: runs/<mission id>
  double finish_grace = 3.0;     // s to wait for missing data after the world says finished
  bool quiet = false;
  wire::BusOptions bus;
};

class MonitorNode {
 public:
  MonitorNode(MonitorConfig config, wire::StopSignal& stop);
  ~MonitorNode();
  MonitorNode(const MonitorNode&) = delete;
  MonitorNode& operator=(const MonitorNode&) = delete;

  // Returns the exit code: 0 with the report written (also when stopped by a signal), 1 when it
  // could not be written.
  int run();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace uavcov::monitor
