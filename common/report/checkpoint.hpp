#pragma once
// The monitor's statistics as it goes: every tick it records (the ground truth and the states the
// world used) appended to a text file, with a summary of its counters at each commit, so that a
// monitor that crashes loses at most what came since the last commit, and one restarted into the
// same folder replays the file and carries on (docs/report.md, "checkpoint.txt").
#include "messages.hpp"
#include "mission_report.hpp"

#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace uavcov {

inline constexpr const char* kCheckpointFormat = "uavcov.checkpoint/1";
inline constexpr const char* kCheckpointFile = "checkpoint.txt";

struct CheckpointTick {
  Tick tick = 0;
  std::vector<TargetTruth> truth;
  std::vector<UavState> states;
  bool operator==(const CheckpointTick&) const = default;
};

// What the monitor counts besides the ticks, as of a commit.
struct CheckpointSummary {
  std::map<std::string, TopicAccount> topics;
  std::map<std::string, double> counters;
  bool operator==(const CheckpointSummary&) const = default;
};

struct Checkpoint {
  std::string mission_id;
  std::vector<CheckpointTick> ticks;  // in the order written, up to the last commit
  CheckpointSummary summary;          // the last commit's
};

// The file's content up to its last commit; nothing when there is no file or no commit yet.
// What follows the last commit (a crash in the middle of a line) is ignored.
// @throws std::runtime_error for a file of another format, or a committed line that does not read.
std::optional<Checkpoint> read_checkpoint(const std::filesystem::path& file);

class CheckpointWriter {
 public:
  // Continues the file (`resume`: it holds this mission's ticks) or starts it anew.
  // @throws std::runtime_error when it cannot be opened.
  CheckpointWriter(const std::filesystem::path& file, const std::string& mission_id, bool resume);
  ~CheckpointWriter();
  CheckpointWriter(const CheckpointWriter&) = delete;
  CheckpointWriter& operator=(const CheckpointWriter&) = delete;

  // Buffers one tick.
  void tick(Tick tick, const std::vector<TargetTruth>& truth, const std::vector<UavState>& states);
  // Writes the buffered ticks and the summary, and hands them to the kernel: from here a crash of
  // the process keeps them. @throws std::runtime_error when the write fails.
  void commit(const CheckpointSummary& summary);

 private:
  std::filesystem::path file_;
  std::FILE* out_ = nullptr;
  std::string pending_;
};

}  // namespace uavcov
