#pragma once
// `uavcov replay`: a recording (recorder.hpp) fed through the monitor node offline. The node is
// the live monitor's (common/nodes/monitor_node), configured as the recording says, on a bus
// whose readers hand it the recorded samples decoded as DdsBus decodes them (the generated
// deserializer, then wire_convert's from_wire against the reader's own expectations, malformed
// ones counted and dropped), at the recorded times, with its timers run at the recorded
// wake-ups. Its report is then the live monitor's, byte for byte.
#include "mission_report.hpp"
#include "monitor_node.hpp"
#include "node.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

namespace uavcov::record {

// A file that is no uavcov recording, or that does not decode: names the file and what.
class ReplayError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ReplayResult {
  std::optional<MissionReport> report;  // none when no complete tick was recorded
  std::string mission_id;
  std::uint64_t samples = 0;  // bus samples fed
  std::uint64_t events = 0;   // wake-ups replayed
  bool complete_file = true;  // false: the recording has no summary (its monitor died)
};

// @throws ReplayError, or mcap::FormatError for a malformed file.
ReplayResult replay_recording(const std::filesystem::path& file, nodes::Log& log);

}  // namespace uavcov::record
