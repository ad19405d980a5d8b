// libFuzzer target for the scenario loader: any text must give a Scenario or one ScenarioError,
// never a crash, a hang or another exception type (run by tests/fuzz/fuzz_test.sh).
#include "scenario_loader.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)uavcov::load_scenario_text(text, "fuzz.yaml");
  } catch (const uavcov::ScenarioError&) {
    // The documented way to refuse a file.
  }
  return 0;
}
