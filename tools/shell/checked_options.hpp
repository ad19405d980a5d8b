#pragma once
// Numbers on the command line, checked as strictly as the scenario file: the whole argument must
// be the number, with no sign on a count (Boost would read "-1" as 18446744073709551615), and
// every double finite and within its range (Boost reads "nan" and "inf" without complaint).
// Used by every executable's options.
#include <boost/program_options.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace uavcov::options {

// Bounds of the counts every tool takes: worker threads, seeds of a batch.
inline constexpr std::uint64_t kMaxJobs = 1024;
inline constexpr std::uint64_t kMaxSeeds = 100000;

// An unsigned count or seed, digits only. Bind with po::value<Unsigned>().
struct Unsigned {
  std::uint64_t value = 0;
};

// Boost.Program_options' hook for Unsigned (found by argument-dependent lookup).
void validate(boost::any& out, const std::vector<std::string>& values, Unsigned*, int);

// A notifier for po::value<double>: refuses NaN, infinities and values outside [lo, hi] (lo
// excluded when `lo_open`), with the option's name and the range in the message.
std::function<void(double)> finite_in(std::string option, double lo, double hi, bool lo_open);
// Seconds >= 0, and seconds > 0.
std::function<void(double)> seconds_at_least_zero(std::string option);
std::function<void(double)> positive(std::string option);
// A notifier for po::value<Unsigned>: refuses values outside [lo, hi].
std::function<void(const Unsigned&)> count_in(std::string option, std::uint64_t lo,
                                              std::uint64_t hi);

// The same check for a number kept as text (uavcov run passes --rate and --barrier-timeout on
// to the world as typed): whether `text` is a finite number > 0.
bool is_positive_number(const std::string& text);

}  // namespace uavcov::options
