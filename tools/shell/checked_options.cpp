#include "checked_options.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

namespace po = boost::program_options;

namespace uavcov::options {

namespace {

std::string text_of(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

}  // namespace

void validate(boost::any& out, const std::vector<std::string>& values, Unsigned*, int) {
  po::validators::check_first_occurrence(out);
  const std::string& text = po::validators::get_single_string(values);
  Unsigned result;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  const auto [end, error] = std::from_chars(first, last, result.value);
  // from_chars takes no sign and no space: "-1", "+1", " 1" and "1x" are all refused.
  if (text.empty() || error != std::errc() || end != last) {
    throw po::invalid_option_value(text);
  }
  out = result;
}

std::function<void(double)> finite_in(std::string option, double lo, double hi, bool lo_open) {
  return [option = std::move(option), lo, hi, lo_open](double x) {
    const bool above = lo_open ? x > lo : x >= lo;
    if (!std::isfinite(x) || !above || !(x <= hi)) {
      std::string range = std::string(lo_open ? "(" : "[") + text_of(lo) + ", " +
                          (std::isfinite(hi) ? text_of(hi) + "]" : "inf)");
      throw po::error(option + " must be a finite number in " + range + ", got " + text_of(x));
    }
  };
}

std::function<void(double)> seconds_at_least_zero(std::string option) {
  return finite_in(std::move(option), 0.0, HUGE_VAL, false);
}

std::function<void(double)> positive(std::string option) {
  return finite_in(std::move(option), 0.0, HUGE_VAL, true);
}

std::function<void(const Unsigned&)> count_in(std::string option, std::uint64_t lo,
                                              std::uint64_t hi) {
  return [option = std::move(option), lo, hi](const Unsigned& n) {
    if (n.value < lo || n.value > hi) {
      throw po::error(option + " must be an integer in [" + std::to_string(lo) + ", " +
                      std::to_string(hi) + "], got " + std::to_string(n.value));
    }
  };
}

bool is_positive_number(const std::string& text) {
  double value = 0.0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (first != last && *first == '+') ++first;
  const auto [end, error] = std::from_chars(first, last, value);
  return first != last && error == std::errc() && end == last && std::isfinite(value) &&
         value > 0.0;
}

}  // namespace uavcov::options
