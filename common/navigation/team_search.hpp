#pragma once
// The team joins a search (issue 20): when a UAV searches for its lost pursuit target, a teammate
// whose own targets can wait flies a second search for it. The searcher keeps the lost target as
// its pursuit (no one else takes it); the helper drops its own pursuit while it helps.
//
// The rule is a pure function of what every UAV holds alike: the team's states of one tick (its
// own included) and the belief's ages and predictions, so each UAV names the same helper
// without a message of its own. (Beliefs differ between UAVs only by the sightings of the last
// tick, so near the age bound two UAVs can disagree for about a tick.)
#include "types.hpp"

#include <limits>
#include <vector>

namespace uavcov {

// How long a search goes on alone before a teammate joins, s: most searches end within seconds
// near the prediction (median 2-4 s at Z = 20), and a helper called to those only leaves its own
// targets (docs/results.md, "Unknown paths").
inline constexpr double kSearchHelpAfter = 20.0;

struct SearchTeamMember {
  UavId id = 0;
  Vec2 position = Vec2::Zero();
  // Mode `searching`: with a pursuit target, the UAV searches for its own lost target; without
  // one (pursuit 0), it helps another's search.
  bool searching = false;
  TargetId pursuit = 0;
  double searched_for = 0.0;  // s: how long a searcher has searched for its target so far
};

struct SearchTargetView {
  TargetId id = 0;
  Vec2 position = Vec2::Zero();  // predicted now
  double age = 0.0;              // s since anyone saw it
};

struct SearchHelp {
  UavId helper = 0;
  UavId searcher = 0;
  TargetId target = 0;
  bool operator==(const SearchHelp&) const = default;
};

// Who helps whom. A search gets a helper once it has gone on for `help_after` seconds (most end
// within seconds, near the prediction, and a helper would only have left its own targets), or at
// once when its target had gone unseen for `stale_after` seconds or more when the search began
// (age - searched_for): then the prediction is too stale for the searcher alone to be near.
// Searches are served stalest lost target first (ties: smaller searcher id);
// each gets at most one helper, each UAV helps at most one search. A UAV can help when it is
// not searching for a target of its own and every one of its own targets is younger than
// `help_age`: its own targets are its pursuit target and the targets of its Voronoi cell (the
// nearest UAV of the whole team to the prediction, ties to the smaller id) that nobody searches
// for. Among those, the nearest to the lost target's prediction helps (ties: smaller id).
// Input order does not matter. Unknown target ids in `team` are ignored.
std::vector<SearchHelp> assign_search_help(const std::vector<SearchTeamMember>& team,
                                           const std::vector<SearchTargetView>& targets,
                                           double help_age,
                                           double help_after = kSearchHelpAfter,
                                           double stale_after = std::numeric_limits<double>::infinity());

}  // namespace uavcov
