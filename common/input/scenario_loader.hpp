#pragma once
// Loads and validates a scenario YAML file (schema: docs/scenario.md). A bad file gives exactly
// one ScenarioError, the first problem found, and no Scenario: nothing runs on half a mission.
#include "scenario.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace uavcov {

// One clear error: file, line, key, what was expected, what was found.
// what() reads "file:line: key: expected ..., got '...'". When the offending value came from a
// --set override, the line part names the override instead ("file: --set k=v: key: ...") and
// line() is 0. An empty key means the problem concerns the file as a whole.
class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(std::string file, int line, std::string key, std::string expected,
                std::string found, std::string override_text = {});

  const std::string& file() const { return file_; }
  int line() const { return line_; }               // 1-based, 0 if unknown or from an override
  const std::string& key() const { return key_; }  // e.g. "targets[2].path.points[1]"
  const std::string& expected() const { return expected_; }
  const std::string& found() const { return found_; }             // empty: nothing was there
  const std::string& override_text() const { return override_; }  // "k=v", or empty

 private:
  std::string file_;
  int line_;
  std::string key_;
  std::string expected_;
  std::string found_;
  std::string override_;
};

// overrides are "dotted.key=value" strings from --set; value is parsed as YAML (so [1,2] works);
// a numeric path component indexes a sequence (team.1.position=[3,4]). They are applied in order
// to the YAML tree before validation, so an override is validated exactly like the file.
Scenario load_scenario_file(const std::string& path,
                            const std::vector<std::string>& overrides = {});

// source_name is used in messages, as Scenario::source_path and as the folder that relative
// terrain files are resolved against.
Scenario load_scenario_text(const std::string& yaml, const std::string& source_name,
                            const std::vector<std::string>& overrides = {});

}  // namespace uavcov
