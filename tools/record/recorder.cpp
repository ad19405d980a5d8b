#include "recorder.hpp"

#include <charconv>
#include <system_error>

namespace uavcov::record {

namespace {

std::uint64_t system_ns() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                        std::chrono::system_clock::now().time_since_epoch())
                                        .count());
}

// Shortest text that reads back as the same double.
std::string exact(double v) {
  char text[32];
  const auto [end, ec] = std::to_chars(text, text + sizeof text, v);
  return ec == std::errc() ? std::string(text, end) : std::to_string(v);
}

}  // namespace

const char* to_string(NodeEvent e) {
  switch (e) {
    case NodeEvent::start: return "start";
    case NodeEvent::poll: return "poll";
    case NodeEvent::stop: return "stop";
  }
  return "?";
}

RecordingTimebase::RecordingTimebase()
    : steady_origin_(std::chrono::steady_clock::now()), origin_(system_ns()), frozen_(origin_) {}

std::uint64_t RecordingTimebase::mark() {
  const auto elapsed = std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::steady_clock::now() - steady_origin_);
  frozen_ = origin_ + static_cast<std::uint64_t>(elapsed.count());
  return frozen_;
}

Recorder::Recorder(const std::filesystem::path& file, const nodes::MonitorConfig& monitor,
                   RecordingTimebase& time, nodes::Log& log)
    : writer_(file, {"", "uavcov-monitor", 1u << 20}), time_(time), log_(log) {
  writer_.add_metadata(kInfoName, {{kFormatKey, kFormat},
                                   {kOriginKey, std::to_string(time.origin())},
                                   {kFinishGraceKey, exact(monitor.finish_grace)},
                                   {kProgressPeriodKey, exact(monitor.progress_period)},
                                   {kRunnerKey, monitor.runner}});
  const std::uint16_t schema = writer_.add_schema(kEventsSchemaName, "jsonschema", kEventsSchema);
  events_channel_ = writer_.add_channel(schema, kEventsTopic, "json");
}

std::uint16_t Recorder::channel_of(const char* topic, const char* type_name) {
  const auto known = channels_.find(topic);
  if (known != channels_.end()) return known->second;
  auto schema = schemas_.find(type_name);
  if (schema == schemas_.end()) {
    schema = schemas_.emplace(type_name, writer_.add_schema(type_name, kSchemaEncoding, uavcov_idl()))
                 .first;
  }
  return channels_.emplace(topic, writer_.add_channel(schema->second, topic, kMessageEncoding))
      .first->second;
}

void Recorder::fail(const std::exception& e) {
  error_ = e.what();
  log_.error(std::string("recording stopped: ") + e.what());
}

void Recorder::sample(const wire::DdsBus::WireSample& s) {
  const std::uint64_t log_time = time_.mark();
  if (error_) return;
  try {
    const std::uint64_t publish_time =
        s.source_time_ns > 0 ? static_cast<std::uint64_t>(s.source_time_ns) : log_time;
    writer_.write(channel_of(s.topic, s.type_name), log_time, publish_time, s.cdr, s.size);
    ++samples_;
  } catch (const std::exception& e) {
    fail(e);
  }
}

void Recorder::event(NodeEvent e) {
  const std::uint64_t log_time = time_.mark();
  if (error_) return;
  try {
    const std::string payload = std::string(R"({"event":")") + to_string(e) + "\"}";
    writer_.write(events_channel_, log_time, log_time, payload.data(), payload.size());
  } catch (const std::exception& ex) {
    fail(ex);
  }
}

void Recorder::close() {
  if (error_) throw std::runtime_error(*error_);
  writer_.close();
}

}  // namespace uavcov::record
