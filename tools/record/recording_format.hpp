#pragma once
// What a uavcov recording holds (README "Record, replay, watch live"): an MCAP file with one
// channel per bus topic the monitor read, each message a sample as it came off the wire (CDR, as
// Fast DDS sends it) with the IDL as its schema (MCAP's `omgidl` schema encoding, `cdr` message
// encoding, as Foxglove reads them); log time when the monitor took it, publish time the writer's
// stamp. One channel more, kEventsTopic, holds the monitor's own wake-ups (start, poll, stop),
// so that a replay runs the monitor's timers exactly when the live monitor ran them. The
// metadata record kInfoName says what made the file and how its log times map to the monitor's
// clock.
#include <cstdint>
#include <string>

namespace uavcov::record {

// The IDL of the wire types (idl/uavcov.idl), embedded at build time.
const char* uavcov_idl();

inline constexpr const char* kSchemaEncoding = "omgidl";
inline constexpr const char* kMessageEncoding = "cdr";

inline constexpr const char* kEventsTopic = "uavcov/monitor_events";
inline constexpr const char* kEventsSchemaName = "uavcov.MonitorEvent";
inline constexpr const char* kEventsSchema = R"json({
  "title": "uavcov.MonitorEvent",
  "description": "The monitor woke up: start, a poll of its timers, or a stop signal",
  "type": "object",
  "properties": {"event": {"type": "string", "enum": ["start", "poll", "stop"]}},
  "required": ["event"]
})json";

enum class NodeEvent { start, poll, stop };
const char* to_string(NodeEvent e);

inline constexpr const char* kInfoName = "uavcov.recording";
// Keys of the kInfoName metadata record.
inline constexpr const char* kFormatKey = "format";           // kFormat
inline constexpr const char* kFormat = "uavcov-recording-1";
inline constexpr const char* kOriginKey = "clock_origin_ns";  // log time at monitor time 0
inline constexpr const char* kFinishGraceKey = "finish_grace_s";
inline constexpr const char* kProgressPeriodKey = "progress_period_s";
inline constexpr const char* kRunnerKey = "runner";

// The monitor's time of a log time: the same expression live and in a replay, so that both see
// the same doubles.
inline double monitor_seconds(std::uint64_t log_time_ns, std::uint64_t origin_ns) {
  return static_cast<double>(log_time_ns - origin_ns) * 1e-9;
}

}  // namespace uavcov::record
