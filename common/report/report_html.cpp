#include "report_html.hpp"

#include "report_format.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <vector>

namespace uavcov {

namespace {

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

std::string run_report_html(const MissionReport& report, const RunPageFiles& files) {
  const MissionReport r = as_written_summary(report);
  namespace d = report_decimals;
  const auto seconds = [](const std::optional<double>& v) {
    return v ? fixed(*v, d::kSeconds) : std::string("&ndash;");
  };
  std::ostringstream b;
  b << "<h1>" << html_escape(r.scenario) << "</h1>\n<p class=\"sub\">algorithm "
    << html_escape(r.algorithm) << " &middot; seed " << r.seed << " &middot; "
    << html_escape(r.runner) << " run &middot; observed " << fixed(r.observed_from, 1) << "&ndash;"
    << fixed(r.observed_to, 1) << " s</p>\n";

  b << "<h2>Revisit time</h2>\n<table id=\"tau-table\">\n"
    << "<tr><th>quantity</th><th>value</th></tr>\n"
    << "<tr class=\"tau\"><td>max revisit time &tau; (ground truth, eq. 6)</td><td id=\"tau\">"
    << fixed(r.max_revisit, 1) << " s</td></tr>\n"
    << "<tr><td>&tau; the UAVs claim</td><td>" << fixed(r.max_claimed_revisit, 1)
    << " s</td></tr>\n"
    << "<tr><td>ticks recorded / missed</td><td>" << r.ticks_recorded << " / "
    << r.ticks_missed.size() << "</td></tr>\n"
    << "<tr><td>smallest UAV separation</td><td>"
    << (r.min_separation ? fixed(*r.min_separation, d::kSeparation) + " m"
                         : std::string("n/a (one UAV)"))
    << "</td></tr>\n</table>\n";

  // Per target, with the row of the target that sets tau marked.
  std::vector<int> target_ids;
  b << "<h2>Targets (ground truth)</h2>\n<table id=\"targets\">\n<tr><th>target</th><th>visits</th>"
       "<th>first visit (s)</th><th>mean gap (s)</th><th>p95 gap (s)</th><th>max gap &tau;<sub>j</sub> (s)</th>"
       "<th>gaps</th><th>occluded ticks</th><th>claimed visits</th><th>claimed max gap (s)</th></tr>\n";
  for (const TargetReport& t : r.targets) {
    target_ids.push_back(t.truth.id);
    const bool worst = t.truth.max_gap == r.max_revisit;
    b << "<tr" << (worst ? " class=\"worst\"" : "") << "><td>" << t.truth.id << "</td><td>"
      << t.truth.visits << "</td><td>" << seconds(t.truth.first_visit) << "</td><td>"
      << fixed(t.truth.mean_gap, 1) << "</td><td>" << fixed(t.truth.p95_gap, 1) << "</td><td>"
      << fixed(t.truth.max_gap, 1) << "</td><td>" << t.truth.gap_count << "</td><td>"
      << t.occluded_ticks << "</td><td>" << t.claimed.visits << "</td><td>"
      << fixed(t.claimed.max_gap, 1) << "</td></tr>\n";
  }
  b << "</table>\n<p class=\"note\">A gap runs from the last covered tick of one visit to the first "
       "of the next; the stretch before the first visit and after the last count too.</p>\n";

  std::map<int, std::vector<Interval>> visits;
  for (const Visit& v : r.visits) visits[v.target].push_back({v.start, v.end});
  std::map<int, Interval> worst_gap;
  std::map<int, std::vector<const Gap*>> gaps;
  for (const Gap& g : r.gaps) {
    const auto w = worst_gap.find(g.target);
    if (w == worst_gap.end() || g.length() > w->second.end - w->second.start) {
      worst_gap[g.target] = {g.start, g.end};
    }
    gaps[g.target].push_back(&g);
  }
  b << "<h2>Coverage over time</h2>\n"
    << coverage_timeline(target_ids, r.observed_from, r.observed_to, visits, worst_gap)
    << "<p class=\"note\">Blue: the target is inside some UAV's footprint and in sight. Red outline: "
       "its longest gap.</p>\n";
  for (const auto& [id, rows] : gaps) {
    b << "<details><summary>gaps of target " << id << " (" << rows.size() << ")</summary>\n"
      << "<table><tr><th>from (s)</th><th>to (s)</th><th>length (s)</th><th>kind</th></tr>\n";
    for (const Gap* g : rows) {
      b << "<tr><td>" << fixed(g->start, d::kCsvTime) << "</td><td>" << fixed(g->end, d::kCsvTime)
        << "</td><td>" << fixed(g->length(), d::kCsvTime) << "</td><td>" << to_string(g->kind)
        << "</td></tr>\n";
    }
    b << "</table></details>\n";
  }

  // Unknown paths: every loss, when it was found again and by whom.
  if (!r.paths_known) {
    const LossSummary& l = r.loss_summary;
    b << "<h2>Lost targets and search</h2>\n<table id=\"search\">\n"
      << "<tr><th>quantity</th><th>value</th></tr>\n"
      << "<tr><td>losses</td><td id=\"losses-count\">" << l.losses << "</td></tr>\n"
      << "<tr><td>found again / never found</td><td>" << l.found << " / " << l.never_found
      << "</td></tr>\n"
      << "<tr><td>search time, median / max (found again)</td><td>" << fixed(l.median_search, 1)
      << " / " << fixed(l.max_search, 1) << " s</td></tr>\n</table>\n";
    if (!r.losses.empty()) {
      b << "<table id=\"losses\">\n<tr><th>target</th><th>searcher</th><th>lost (s)</th>"
           "<th>found (s)</th><th>found by</th><th>search (s)</th></tr>\n";
      for (const TargetLoss& loss : r.losses) {
        const bool open = !loss.found;
        b << "<tr" << (open ? " class=\"worst\"" : "") << "><td>" << loss.target << "</td><td>"
          << loss.searcher << "</td><td>" << fixed(loss.start, d::kCsvTime) << "</td><td>"
          << (open ? std::string("never") : fixed(*loss.found, d::kCsvTime)) << "</td><td>"
          << (open ? std::string("&ndash;") : std::to_string(loss.found_by)) << "</td><td>"
          << fixed(loss.search_time, d::kCsvTime) << "</td></tr>\n";
      }
      b << "</table>\n<p class=\"note\">A loss runs from the searcher's first searching state to "
           "the first sighting of the target after it; one never found counts until the end.</p>\n";
    }
  }

  b << "<h2>Team</h2>\n<table id=\"uavs\">\n<tr><th>UAV</th><th>distance (m)</th>"
       "<th>holding (s)</th><th>idle (s)</th><th>pursuit switches</th><th>states</th></tr>\n";
  for (const UavReport& u : r.uavs) {
    b << "<tr><td>" << u.id << "</td><td>" << fixed(u.distance, d::kDistance) << "</td><td>"
      << fixed(u.hold_time, 1) << "</td><td>" << fixed(u.idle_time, 1) << "</td><td>"
      << u.pursuit_switches << "</td><td>" << u.states << "</td></tr>\n";
  }
  b << "</table>\n";

  if (!r.topics.empty()) {
    b << "<h2>Bus accounting</h2>\n<table id=\"topics\">\n<tr><th>topic</th><th>expected</th>"
         "<th>received</th><th>received (%)</th><th>malformed dropped</th></tr>\n";
    for (const auto& [name, a] : r.topics) {
      b << "<tr><td>" << html_escape(name) << "</td><td>" << a.expected << "</td><td>" << a.received
        << "</td><td>"
        << (a.expected > 0
                ? fixed(100.0 * static_cast<double>(a.received) / static_cast<double>(a.expected), 1)
                : std::string("&ndash;"))
        << "</td><td>" << a.dropped_malformed << "</td></tr>\n";
    }
    b << "</table>\n";
  }
  if (!r.links.empty()) {
    b << "<h2>Links</h2>\n<p>What each UAV received of each teammate's states, after the network "
         "and the scenario's link model.</p>\n<table id=\"links\">\n<tr><th>from</th><th>to</th>"
         "<th>sent</th><th>received</th><th>delivery (%)</th><th>longest outage (s)</th>"
         "<th>median age (s)</th></tr>\n";
    for (const LinkReport& link : r.links) {
      b << "<tr><td>" << link.from << "</td><td>" << link.to << "</td><td>" << link.sent << "</td><td>"
        << link.received << "</td><td>" << fixed(100.0 * link.delivery_ratio, 1) << "</td><td>"
        << fixed(link.longest_outage, d::kLinkSeconds) << "</td><td>"
        << fixed(link.median_age, d::kLinkSeconds) << "</td></tr>\n";
    }
    b << "</table>\n";
  }
  if (!r.counters.empty()) {
    b << "<h2>Counters</h2>\n<table id=\"counters\">\n<tr><th>counter</th><th>value</th></tr>\n";
    for (const auto& [name, value] : r.counters) {
      b << "<tr><td>" << html_escape(name) << "</td><td>"
        << fixed(value, counter_decimals(name)) << "</td></tr>\n";
    }
    b << "</table>\n";
  }

  // Only plots that exist are linked, so the page never shows a broken image.
  const std::string plot = kRunPlotName;
  if (files.snapshots_plot) {
    b << "<h2>Trajectories</h2>\n<p><a href=\"" << plot << ".svg\"><img src=\"" << plot
      << ".png\" alt=\"trajectory snapshots and revisit gaps\"></a></p>\n";
  } else {
    b << "<p class=\"note\">No plots in this folder: <code>uavcov report DIR</code> on it "
         "draws them.</p>\n";
  }
  b << "<h2>Files</h2>\n<ul>\n";
  for (const std::string& f : files.data_files) {
    b << "<li><a href=\"" << html_escape(f) << "\">" << html_escape(f) << "</a></li>\n";
  }
  b << "</ul>\n";
  return html_page("uavcov report: " + r.scenario, b.str());
}

}  // namespace uavcov
