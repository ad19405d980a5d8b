#include "team_search.hpp"

#include "nearest.hpp"

#include <algorithm>
#include <map>
#include <set>

namespace uavcov {

std::vector<SearchHelp> assign_search_help(const std::vector<SearchTeamMember>& team,
                                           const std::vector<SearchTargetView>& targets,
                                           double help_age, double help_after,
                                           double stale_after) {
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
    const double unseen_at_start = t->second->age - m.searched_for;
    if (m.searched_for >= help_after || unseen_at_start >= stale_after) {
      searches.push_back({m.id, t->second});
    }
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
    const UavId owner = members[static_cast<std::size_t>(nearest_by_id(members, t.position))].id;
    stalest[owner] = std::max(stalest[owner], t.age);
  }
  for (const SearchTeamMember& m : members) {
    const auto t = by_id.find(m.pursuit);
    if (m.pursuit != 0 && t != by_id.end()) stalest[m.id] = std::max(stalest[m.id], t->second->age);
  }

  std::vector<SearchHelp> out;
  std::set<UavId> busy;
  for (const Search& s : searches) {
    const int helper = nearest_by_id(members, s.target->position, [&](const SearchTeamMember& m) {
      const bool own_search = m.searching && m.pursuit != 0;
      return !own_search && busy.count(m.id) == 0 && stalest[m.id] < help_age;
    });
    if (helper < 0) continue;
    const UavId helper_id = members[static_cast<std::size_t>(helper)].id;
    busy.insert(helper_id);
    out.push_back({helper_id, s.searcher, s.target->id});
  }
  return out;
}

}  // namespace uavcov
