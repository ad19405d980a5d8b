#pragma once
// Recording in the monitor process (`uavcov-monitor --record FILE`): every sample the monitor's
// readers take, as it came off the wire (DdsBus::tap), and the monitor's own wake-ups, into an
// MCAP file laid out as recording_format.hpp says. While it records, the monitor's clock is
// RecordingTimebase: frozen at each thing the monitor handles, at the log time recorded for it,
// so that `uavcov replay` can hand the monitor the very same times.
#include "dds_bus.hpp"
#include "mcap_writer.hpp"
#include "monitor_node.hpp"
#include "node.hpp"
#include "recording_format.hpp"

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>

namespace uavcov::record {

class RecordingTimebase final : public nodes::Timebase {
 public:
  RecordingTimebase();
  // The time of the last mark().
  double now() const override { return monitor_seconds(frozen_, origin_); }
  // Freezes the time at now; returns it as a log time (ns on the system clock's scale, advancing
  // with the steady clock).
  std::uint64_t mark();
  std::uint64_t origin() const { return origin_; }

 private:
  std::chrono::steady_clock::time_point steady_origin_;
  std::uint64_t origin_;
  std::uint64_t frozen_;
};

class Recorder {
 public:
  // Creates the file and says in it how the monitor is configured.
  // @throws std::runtime_error when the file cannot be created.
  Recorder(const std::filesystem::path& file, const nodes::MonitorConfig& monitor,
           RecordingTimebase& time, nodes::Log& log);

  // The DdsBus tap.
  void sample(const wire::DdsBus::WireSample& s);
  void event(NodeEvent e);
  // Writes the summary and closes the file.
  // @throws std::runtime_error when the file could not be written (now or earlier).
  void close();

  std::uint64_t samples() const { return samples_; }
  const std::filesystem::path& file() const { return writer_.file(); }

 private:
  std::uint16_t channel_of(const char* topic, const char* type_name);
  void fail(const std::exception& e);

  mcap::Writer writer_;
  RecordingTimebase& time_;
  nodes::Log& log_;
  std::map<std::string, std::uint16_t> schemas_;   // by type name
  std::map<std::string, std::uint16_t> channels_;  // by topic
  std::uint16_t events_channel_ = 0;
  std::uint64_t samples_ = 0;
  std::optional<std::string> error_;  // the first write that failed: recording stopped there
};

// A node whose start(), poll() and stop() are recorded before they run.
class RecordedNode final : public nodes::Node {
 public:
  RecordedNode(nodes::Node& inner, Recorder& recorder) : inner_(inner), recorder_(recorder) {}

  void start() override {
    recorder_.event(NodeEvent::start);
    inner_.start();
  }
  void poll() override {
    recorder_.event(NodeEvent::poll);
    inner_.poll();
  }
  void stop() override {
    recorder_.event(NodeEvent::stop);
    inner_.stop();
  }
  double next_poll() const override { return inner_.next_poll(); }
  bool done() const override { return inner_.done(); }
  int exit_status() const override { return inner_.exit_status(); }
  std::string state_name() const override { return inner_.state_name(); }

 private:
  nodes::Node& inner_;
  Recorder& recorder_;
};

}  // namespace uavcov::record
