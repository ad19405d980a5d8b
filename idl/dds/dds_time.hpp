#pragma once
// Seconds as a Fast DDS duration (for QoS), and the wall-clock helper every node uses.
#include <fastdds/rtps/common/Time_t.h>

#include <algorithm>
#include <chrono>
#include <cstdint>

namespace uavcov::wire {

inline eprosima::fastrtps::Duration_t to_duration(double seconds) {
  const double clamped = std::clamp(seconds, 0.0, 1e6);
  const auto whole = static_cast<std::int32_t>(clamped);
  return {whole, static_cast<std::uint32_t>((clamped - whole) * 1e9)};
}

using SteadyClock = std::chrono::steady_clock;

inline double seconds_since(SteadyClock::time_point start) {
  return std::chrono::duration<double>(SteadyClock::now() - start).count();
}

}  // namespace uavcov::wire
