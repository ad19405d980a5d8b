#include "run_summary.hpp"

#include "report_files.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace uavcov::tools {

namespace {

using Json = nlohmann::json;

// The scalar fields a report must have; the error names the first one that is wrong.
const Json& field(const Json& object, const char* key) {
  const auto it = object.find(key);
  if (it == object.end()) throw std::runtime_error(std::string("no '") + key + "'");
  return *it;
}

double number(const Json& object, const char* key) {
  const Json& v = field(object, key);
  if (!v.is_number()) throw std::runtime_error(std::string("'") + key + "' is not a number");
  return v.get<double>();
}

std::string text(const Json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

std::string summary_of(const Json& r) {
  if (!r.is_object()) throw std::runtime_error("not a JSON object");
  const Json& schema = field(r, "schema");
  if (!schema.is_string() || schema.get<std::string>() != kReportSchema) {
    throw std::runtime_error("schema is " + schema.dump() + ", expected \"" + kReportSchema +
                             "\"");
  }
  std::ostringstream out;
  out << text(field(r, "scenario")) << " (" << text(field(r, "algorithm")) << ", seed "
      << text(field(r, "seed")) << ", " << text(field(r, "runner")) << ", "
      << fixed(number(r, "observed_from_s"), 0) << "-" << fixed(number(r, "observed_to_s"), 0)
      << " s)\n";
  out << "  target  visits  first(s)  mean gap(s)  max gap(s)\n";
  const Json& targets = field(r, "targets");
  if (!targets.is_array()) throw std::runtime_error("'targets' is not an array");
  for (const Json& t : targets) {
    const Json& first = field(t, "first_visit_s");
    const std::string first_text = first.is_number() ? fixed(first.get<double>(), 1) : "never";
    char line[160];
    std::snprintf(line, sizeof line, "  %6d  %6d  %8s  %11.1f  %10.1f\n",
                  static_cast<int>(number(t, "id")), static_cast<int>(number(t, "visits")),
                  first_text.c_str(), number(t, "mean_gap_s"), number(t, "max_gap_s"));
    out << line;
  }
  out << "  max revisit time tau = " << fixed(number(r, "max_revisit_s"), 1) << " s";
  const auto separation = r.find("min_separation_m");
  if (separation != r.end() && separation->is_number()) {
    out << ", smallest separation " << fixed(separation->get<double>(), 2) << " m";
  }
  out << '\n';
  // Lost targets, as print_summary says them (only when the UAVs search: unknown paths).
  const auto search = r.find("search");
  if (search != r.end() && search->is_object() && search->value("paths_known", true) == false) {
    out << "  targets lost " << text(field(*search, "losses")) << ", found again "
        << text(field(*search, "found_again")) << ", never found "
        << text(field(*search, "never_found")) << "; search time median "
        << fixed(number(*search, "median_search_s"), 1) << " s, max "
        << fixed(number(*search, "max_search_s"), 1) << " s\n";
  }
  // The distributed monitor can miss ticks (the in-process runner cannot); say so beside tau.
  const auto missed = r.find("ticks_missed");
  if (missed != r.end() && missed->is_number() && missed->get<double>() > 0) {
    out << "  the monitor missed " << text(*missed) << " ticks of the world's clock\n";
  }
  return out.str();
}

}  // namespace

std::string report_summary(const std::filesystem::path& report_json) {
  std::ifstream in(report_json);
  if (!in) throw std::runtime_error("cannot read " + report_json.string());
  try {
    return summary_of(Json::parse(in));
  } catch (const Json::exception& e) {
    throw std::runtime_error(report_json.string() + ": " + e.what());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(report_json.string() + ": " + e.what());
  }
}

}  // namespace uavcov::tools
