#include "team_search.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <set>

namespace uavcov {

std::vector<SearchHelp> assign_search_help(const std::vector<SearchTeamMember>& team,
                                           const std::vector<SearchTargetView>& targets,
                                           double help_age, double help_after) {
  std::vector<SearchTeamMember> members = team;
  std::sort(members.begin(), members.end(),
            [](const SearchTeamMember& a, const SearchTeamMember& b) { return a.id < b.id; });
  std::map<TargetId, const SearchTargetView*> by_id;
  for (const SearchTargetView& t : targets) by_id[t.id] = &t;

  struct Search {
    UavId searcher;
    const SearchTargetView* target;
  };
  std::vector<Search> searches;
  std::set<TargetId> lost;
  for (const SearchTeamMember& m : members) {
    if (!m.searching || m.pursuit == 0) continue;
    const auto t = by_id.find(m.pursuit);
    if (t == by_id.end() || !lost.insert(m.pursuit).second) continue;
    if (m.searched_for >= help_after) searches.push_back({m.id, t->second});
  }
  std::sort(searches.begin(), searches.end(), [](const Search& a, const Search& b) {
    if (a.target->age != b.target->age) return a.target->age > b.target->age;
    return a.searcher < b.searcher;
  });
  if (searches.empty() || members.empty()) return {};

  // The age of the stalest of each UAV's own targets.
  std::map<UavId, double> stalest;
  for (const SearchTeamMember& m : members) stalest[m.id] = 0.0;
  for (const SearchTargetView& t : targets) {
    if (lost.count(t.id) != 0) continue;
    const SearchTeamMember* owner = nullptr;
    double best = std::numeric_limits<double>::infinity();
    for (const SearchTeamMember& m : members) {
      const double d = (m.position - t.position).squaredNorm();
      if (d < best) {  // strict: ties stay with the smaller id (members are sorted)
        best = d;
        owner = &m;
      }
    }
    stalest[owner->id] = std::max(stalest[owner->id], t.age);
  }
  for (const SearchTeamMember& m : members) {
    const auto t = by_id.find(m.pursuit);
    if (m.pursuit != 0 && t != by_id.end()) stalest[m.id] = std::max(stalest[m.id], t->second->age);
  }

  std::vector<SearchHelp> out;
  std::set<UavId> busy;
  for (const Search& s : searches) {
    const SearchTeamMember* helper = nullptr;
    double best = std::numeric_limits<double>::infinity();
    for (const SearchTeamMember& m : members) {
      const bool own_search = m.searching && m.pursuit != 0;
      if (own_search || busy.count(m.id) != 0 || stalest[m.id] >= help_age) continue;
      const double d = (m.position - s.target->position).squaredNorm();
      if (d < best) {
        best = d;
        helper = &m;
      }
    }
    if (helper == nullptr) continue;
    busy.insert(helper->id);
    out.push_back({helper->id, s.searcher, s.target->id});
  }
  return out;
}

}  // namespace uavcov
