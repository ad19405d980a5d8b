#include "report_html.hpp"

#include "report_files.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace uavcov {

namespace {

using Json = nlohmann::json;
namespace fs = std::filesystem;

// One style sheet for every page uavcov writes, inline so that the page needs no other file.
constexpr const char* kStyle = R"css(
body { font-family: system-ui, sans-serif; margin: 2em auto; max-width: 72em; padding: 0 1em;
       color: #1a1a1a; line-height: 1.4; }
h1 { font-size: 1.6em; margin-bottom: 0.2em; }
h2 { font-size: 1.2em; margin-top: 1.8em; border-bottom: 1px solid #ddd; }
.sub { color: #555; margin-top: 0; }
table { border-collapse: collapse; margin: 0.6em 0; }
th, td { padding: 0.25em 0.8em; border-bottom: 1px solid #e4e4e4; text-align: right; }
th { background: #f4f4f4; }
td:first-child, th:first-child { text-align: left; }
tr.worst td { background: #fff1f0; font-weight: 600; }
.tau { font-size: 1.3em; }
.note { color: #555; font-size: 0.9em; }
img { max-width: 100%; border: 1px solid #eee; }
details { margin: 0.4em 0; }
code { background: #f4f4f4; padding: 0 0.2em; }
)css";

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Rows of a CSV the report writer produced (no quoting: its fields never hold commas), without
// the header. A missing file gives no rows: the page then says so rather than failing.
std::vector<std::vector<std::string>> read_csv_rows(const fs::path& path) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) return rows;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<std::string> fields;
    std::string field;
    std::istringstream s(line);
    while (std::getline(s, field, ',')) fields.push_back(field);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    rows.push_back(std::move(fields));
  }
  return rows;
}

double number_or(const Json& j, const char* key, double fallback) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : fallback;
}

std::string seconds(const Json& j, const char* key, int decimals = 1) {
  const auto it = j.find(key);
  if (it == j.end() || it->is_null()) return "&ndash;";
  return fixed(it->get<double>(), decimals);
}

struct Interval {
  double start = 0.0;
  double end = 0.0;
};

// A timeline of coverage: one row per target, a bar per visit, the longest gap outlined in red.
// Inline SVG, so that the page shows when every target was seen without any plotting tool.
std::string coverage_timeline(const std::vector<int>& targets, double from, double to,
                              const std::map<int, std::vector<Interval>>& visits,
                              const std::map<int, Interval>& worst_gap) {
  const double left = 70.0, width = 760.0, row = 24.0, top = 10.0;
  const double span = std::max(to - from, 1e-9);
  const auto x = [&](double t) { return left + width * (t - from) / span; };
  const double height = top + row * static_cast<double>(targets.size()) + 30.0;
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << fixed(left + width + 20, 0)
      << "\" height=\"" << fixed(height, 0) << "\" role=\"img\" aria-label=\"coverage timeline\">\n";
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const double y = top + row * static_cast<double>(i);
    svg << "<text x=\"" << fixed(left - 8, 0) << "\" y=\"" << fixed(y + row * 0.65, 1)
        << "\" font-size=\"12\" text-anchor=\"end\">target " << targets[i] << "</text>\n";
    svg << "<rect x=\"" << fixed(left, 1) << "\" y=\"" << fixed(y + 4, 1) << "\" width=\""
        << fixed(width, 1) << "\" height=\"" << fixed(row - 8, 1) << "\" fill=\"#f2f2f2\"/>\n";
    if (const auto g = worst_gap.find(targets[i]); g != worst_gap.end()) {
      svg << "<rect x=\"" << fixed(x(g->second.start), 1) << "\" y=\"" << fixed(y + 4, 1)
          << "\" width=\"" << fixed(std::max(x(g->second.end) - x(g->second.start), 1.0), 1)
          << "\" height=\"" << fixed(row - 8, 1)
          << "\" fill=\"none\" stroke=\"#d62728\" stroke-width=\"1.5\"><title>longest gap "
          << fixed(g->second.end - g->second.start, 1) << " s</title></rect>\n";
    }
    if (const auto v = visits.find(targets[i]); v != visits.end()) {
      for (const Interval& iv : v->second) {
        // A visit of one tick still gets a visible mark.
        svg << "<rect x=\"" << fixed(x(iv.start), 1) << "\" y=\"" << fixed(y + 6, 1)
            << "\" width=\"" << fixed(std::max(x(iv.end) - x(iv.start), 1.5), 1) << "\" height=\""
            << fixed(row - 12, 1) << "\" fill=\"#1f77b4\"><title>" << fixed(iv.start, 1) << "&ndash;"
            << fixed(iv.end, 1) << " s</title></rect>\n";
      }
    }
  }
  const double axis_y = top + row * static_cast<double>(targets.size()) + 4;
  svg << "<line x1=\"" << fixed(left, 1) << "\" y1=\"" << fixed(axis_y, 1) << "\" x2=\""
      << fixed(left + width, 1) << "\" y2=\"" << fixed(axis_y, 1) << "\" stroke=\"#888\"/>\n";
  for (int i = 0; i <= 5; ++i) {
    const double t = from + span * i / 5.0;
    svg << "<text x=\"" << fixed(x(t), 1) << "\" y=\"" << fixed(axis_y + 16, 1)
        << "\" font-size=\"11\" text-anchor=\"middle\">" << fixed(t, 0) << " s</text>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace

std::string html_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string html_page(std::string_view title, std::string_view body) {
  std::string page = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  page += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  page += "<title>" + html_escape(title) + "</title>\n<style>" + kStyle + "</style>\n";
  // An inline favicon: without one the browser asks file:// for favicon.ico and logs an error.
  page += "<link rel=\"icon\" href=\"data:,\">\n</head>\n<body>\n";
  page += body;
  page += "</body>\n</html>\n";
  return page;
}

std::string run_report_html(const fs::path& folder) {
  const fs::path json_path = folder / "report.json";
  Json r;
  try {
    r = Json::parse(read_text(json_path));
  } catch (const Json::exception& e) {
    throw std::runtime_error(json_path.string() + ": " + e.what());
  }
  const std::string scenario = r.value("scenario", std::string("?"));
  const double tau = number_or(r, "max_revisit_s", 0.0);
  const double from = number_or(r, "observed_from_s", 0.0);
  const double to = number_or(r, "observed_to_s", 0.0);

  std::ostringstream b;
  b << "<h1>" << html_escape(scenario) << "</h1>\n<p class=\"sub\">algorithm "
    << html_escape(r.value("algorithm", std::string("?"))) << " &middot; seed "
    << r.value("seed", 0ULL) << " &middot; " << html_escape(r.value("runner", std::string("?")))
    << " run &middot; observed " << fixed(from, 1) << "&ndash;" << fixed(to, 1) << " s</p>\n";

  b << "<h2>Revisit time</h2>\n<table id=\"tau-table\">\n"
    << "<tr><th>quantity</th><th>value</th></tr>\n"
    << "<tr class=\"tau\"><td>max revisit time &tau; (ground truth, eq. 6)</td><td id=\"tau\">"
    << fixed(tau, 1) << " s</td></tr>\n"
    << "<tr><td>&tau; the UAVs claim</td><td>" << seconds(r, "max_claimed_revisit_s")
    << " s</td></tr>\n"
    << "<tr><td>ticks recorded / missed</td><td>" << r.value("ticks_recorded", 0LL) << " / "
    << r.value("ticks_missed", 0LL) << "</td></tr>\n"
    << "<tr><td>smallest UAV separation</td><td>"
    << (r.contains("min_separation_m") && !r["min_separation_m"].is_null()
            ? fixed(r["min_separation_m"].get<double>(), 2) + " m"
            : std::string("n/a (one UAV)"))
    << "</td></tr>\n</table>\n";

  // Per target, with the row of the target that sets tau marked.
  std::vector<int> target_ids;
  b << "<h2>Targets (ground truth)</h2>\n<table id=\"targets\">\n<tr><th>target</th><th>visits</th>"
       "<th>first visit (s)</th><th>mean gap (s)</th><th>p95 gap (s)</th><th>max gap &tau;<sub>j</sub> (s)</th>"
       "<th>gaps</th><th>occluded ticks</th><th>claimed visits</th><th>claimed max gap (s)</th></tr>\n";
  for (const Json& t : r.value("targets", Json::array())) {
    const int id = t.value("id", 0);
    target_ids.push_back(id);
    const bool worst = std::abs(number_or(t, "max_gap_s", -1.0) - tau) < 1e-9;
    const Json claimed = t.value("claimed", Json::object());
    b << "<tr" << (worst ? " class=\"worst\"" : "") << "><td>" << id << "</td><td>"
      << t.value("visits", 0) << "</td><td>" << seconds(t, "first_visit_s") << "</td><td>"
      << seconds(t, "mean_gap_s") << "</td><td>" << seconds(t, "p95_gap_s") << "</td><td>"
      << seconds(t, "max_gap_s") << "</td><td>" << t.value("gaps", 0) << "</td><td>"
      << t.value("occluded_ticks", 0) << "</td><td>" << claimed.value("visits", 0) << "</td><td>"
      << seconds(claimed, "max_gap_s") << "</td></tr>\n";
  }
  b << "</table>\n<p class=\"note\">A gap runs from the last covered tick of one visit to the first "
       "of the next; the stretch before the first visit and after the last count too.</p>\n";

  std::map<int, std::vector<Interval>> visits;
  for (const auto& row : read_csv_rows(folder / "visits.csv")) {
    if (row.size() >= 3) visits[std::stoi(row[0])].push_back({std::stod(row[1]), std::stod(row[2])});
  }
  std::map<int, Interval> worst_gap;
  std::map<int, std::vector<std::vector<std::string>>> gaps;
  for (const auto& row : read_csv_rows(folder / "gaps.csv")) {
    if (row.size() < 5) continue;
    const int id = std::stoi(row[0]);
    const Interval g{std::stod(row[1]), std::stod(row[2])};
    const auto w = worst_gap.find(id);
    if (w == worst_gap.end() || g.end - g.start > w->second.end - w->second.start) worst_gap[id] = g;
    gaps[id].push_back(row);
  }
  b << "<h2>Coverage over time</h2>\n"
    << coverage_timeline(target_ids, from, to, visits, worst_gap)
    << "<p class=\"note\">Blue: the target is inside some UAV's footprint and in sight. Red outline: "
       "its longest gap.</p>\n";
  for (const auto& [id, rows] : gaps) {
    b << "<details><summary>gaps of target " << id << " (" << rows.size() << ")</summary>\n"
      << "<table><tr><th>from (s)</th><th>to (s)</th><th>length (s)</th><th>kind</th></tr>\n";
    for (const auto& g : rows) {
      b << "<tr><td>" << html_escape(g[1]) << "</td><td>" << html_escape(g[2]) << "</td><td>"
        << html_escape(g[3]) << "</td><td>" << html_escape(g[4]) << "</td></tr>\n";
    }
    b << "</table></details>\n";
  }

  // Unknown paths: every loss, when it was found again and by whom (losses.csv).
  if (const Json search = r.value("search", Json::object());
      !search.empty() && !search.value("paths_known", true)) {
    const int losses = search.value("losses", 0);
    b << "<h2>Lost targets and search</h2>\n<table id=\"search\">\n"
      << "<tr><th>quantity</th><th>value</th></tr>\n"
      << "<tr><td>losses</td><td id=\"losses-count\">" << losses << "</td></tr>\n"
      << "<tr><td>found again / never found</td><td>" << search.value("found_again", 0) << " / "
      << search.value("never_found", 0) << "</td></tr>\n"
      << "<tr><td>search time, median / max (found again)</td><td>"
      << seconds(search, "median_search_s") << " / " << seconds(search, "max_search_s")
      << " s</td></tr>\n</table>\n";
    const auto rows = read_csv_rows(folder / "losses.csv");
    if (!rows.empty()) {
      b << "<table id=\"losses\">\n<tr><th>target</th><th>searcher</th><th>lost (s)</th>"
           "<th>found (s)</th><th>found by</th><th>search (s)</th></tr>\n";
      for (const auto& row : rows) {
        if (row.size() < 6) continue;
        const bool open = row[3].empty();
        b << "<tr" << (open ? " class=\"worst\"" : "") << "><td>" << html_escape(row[0])
          << "</td><td>" << html_escape(row[1]) << "</td><td>" << html_escape(row[2])
          << "</td><td>" << (open ? std::string("never") : html_escape(row[3])) << "</td><td>"
          << (open ? std::string("&ndash;") : html_escape(row[4])) << "</td><td>"
          << html_escape(row[5]) << "</td></tr>\n";
      }
      b << "</table>\n<p class=\"note\">A loss runs from the searcher's first searching state to "
           "the first sighting of the target after it; one never found counts until the end.</p>\n";
    }
  }

  b << "<h2>Team</h2>\n<table id=\"uavs\">\n<tr><th>UAV</th><th>distance (m)</th>"
       "<th>holding (s)</th><th>idle (s)</th><th>pursuit switches</th><th>states</th></tr>\n";
  for (const Json& u : r.value("uavs", Json::array())) {
    b << "<tr><td>" << u.value("id", 0) << "</td><td>" << seconds(u, "distance_m") << "</td><td>"
      << seconds(u, "hold_s") << "</td><td>" << seconds(u, "idle_s") << "</td><td>"
      << u.value("pursuit_switches", 0) << "</td><td>" << u.value("states", 0LL) << "</td></tr>\n";
  }
  b << "</table>\n";

  if (const Json topics = r.value("topics", Json::object()); !topics.empty()) {
    b << "<h2>Bus accounting</h2>\n<table id=\"topics\">\n<tr><th>topic</th><th>expected</th>"
         "<th>received</th><th>received (%)</th><th>malformed dropped</th></tr>\n";
    for (const auto& [name, a] : topics.items()) {
      const double expected = number_or(a, "expected", 0.0);
      const double received = number_or(a, "received", 0.0);
      b << "<tr><td>" << html_escape(name) << "</td><td>" << fixed(expected, 0) << "</td><td>"
        << fixed(received, 0) << "</td><td>"
        << (expected > 0 ? fixed(100.0 * received / expected, 1) : std::string("&ndash;"))
        << "</td><td>" << fixed(number_or(a, "dropped_malformed", 0.0), 0) << "</td></tr>\n";
    }
    b << "</table>\n";
  }
  if (const Json counters = r.value("counters", Json::object()); !counters.empty()) {
    b << "<h2>Counters</h2>\n<table id=\"counters\">\n<tr><th>counter</th><th>value</th></tr>\n";
    for (const auto& [name, value] : counters.items()) {
      b << "<tr><td>" << html_escape(name) << "</td><td>"
        << (value.is_number() ? fixed(value.get<double>(), 3) : html_escape(value.dump()))
        << "</td></tr>\n";
    }
    b << "</table>\n";
  }

  // Only plots that exist are linked, so the page never shows a broken image.
  const std::string plot = kRunPlotName;
  if (fs::exists(folder / (plot + ".png"))) {
    b << "<h2>Trajectories</h2>\n<p><a href=\"" << plot << ".svg\"><img src=\"" << plot
      << ".png\" alt=\"trajectory snapshots and revisit gaps\"></a></p>\n";
  } else {
    b << "<p class=\"note\">No plots in this folder yet: <code>uavcov report "
      << html_escape(folder.string()) << "</code> draws them.</p>\n";
  }
  b << "<h2>Files</h2>\n<ul>\n";
  for (const char* f :
       {"report.json", "report.md", "visits.csv", "gaps.csv", "losses.csv", "trajectories.csv"}) {
    if (fs::exists(folder / f)) b << "<li><a href=\"" << f << "\">" << f << "</a></li>\n";
  }
  b << "</ul>\n";
  return html_page("uavcov report: " + scenario, b.str());
}

void write_run_report_html(const fs::path& folder) {
  const std::string page = run_report_html(folder);
  const fs::path path = folder / "report.html";
  const fs::path temporary = path.string() + ".partial";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << page;
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + temporary.string());
  }
  std::error_code ec;
  fs::rename(temporary, path, ec);
  if (ec) throw std::runtime_error("cannot rename " + temporary.string() + ": " + ec.message());
}

}  // namespace uavcov
