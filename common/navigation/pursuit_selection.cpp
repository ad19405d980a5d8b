#include "pursuit_selection.hpp"

#include "nearest.hpp"
#include "uncertainty.hpp"

#include <algorithm>
#include <tuple>

namespace uavcov {

namespace {

const UavView* find_self(const SelectionProblem& problem) {
  for (const UavView& u : problem.uavs) {
    if (u.id == problem.self) return &u;
  }
  return nullptr;
}

// One element of Gamma with what breaks its ties, ordered best first.
struct Candidate {
  double gamma;
  double distance;
  UavId uav;
  TargetId target;
};

bool better(const Candidate& a, const Candidate& b) {
  return std::tie(b.gamma, a.distance, a.uav, a.target) <
         std::tie(a.gamma, b.distance, b.uav, b.target);
}

Candidate make_candidate(const UavView& uav, const TargetView& target) {
  const double d = (target.position - uav.position).norm();
  return {gamma(target.beta, d), d, uav.id, target.id};
}

bool committed_elsewhere(const SelectionProblem& problem, TargetId target) {
  for (const UavView& u : problem.uavs) {
    if (u.id != problem.self && u.committed == target) return true;
  }
  return false;
}

TargetId best_for(const UavView& self, const std::vector<const TargetView*>& targets) {
  const Candidate* best = nullptr;
  std::vector<Candidate> candidates;
  candidates.reserve(targets.size());
  for (const TargetView* t : targets) candidates.push_back(make_candidate(self, *t));
  for (const Candidate& c : candidates) {
    if (best == nullptr || better(c, *best)) best = &c;
  }
  return best == nullptr ? kNoTarget : best->target;
}

// Whether the target's Voronoi cell is the selecting UAV's: nearest_by_id's rule asked of this
// one UAV, which can stop at the first teammate nearer (or as near with a smaller id, or earlier
// in the list with the same id) where finding the owner needs the whole row.
bool in_own_cell(const SelectionProblem& problem, const UavView& self, const TargetView& target) {
  const double own = (target.position - self.position).squaredNorm();
  for (const UavView& u : problem.uavs) {
    if (&u == &self) continue;
    const double d = (target.position - u.position).squaredNorm();
    if (d < own || (d == own && (u.id < self.id || (u.id == self.id && &u < &self)))) {
      return false;
    }
  }
  return true;
}

}  // namespace

TargetId select_largest_gamma(const SelectionProblem& problem) {
  const UavView* self = find_self(problem);
  if (self == nullptr) return kNoTarget;
  std::vector<const TargetView*> eligible;
  for (const TargetView& t : problem.targets) {
    if (t.eligible) eligible.push_back(&t);
  }
  return best_for(*self, eligible);
}

TargetId select_gamma_matrix(const SelectionProblem& problem) {
  if (find_self(problem) == nullptr) return kNoTarget;
  // Rows and columns are struck by id (a repeated id is one row); each element carries the
  // index of its id's first row and column, so striking is a flag, not a search.
  std::vector<const UavView*> rows;
  std::vector<std::size_t> row_group;
  for (const UavView& u : problem.uavs) {
    if (u.id != problem.self && u.committed != kNoTarget) continue;
    std::size_t group = rows.size();
    for (std::size_t r = 0; r < rows.size(); ++r) {
      if (rows[r]->id == u.id) {
        group = r;
        break;
      }
    }
    rows.push_back(&u);
    row_group.push_back(group);
  }
  struct Element {
    Candidate candidate;
    std::size_t row;
    std::size_t column;
  };
  std::vector<const TargetView*> columns;
  for (const TargetView& t : problem.targets) {
    if (t.eligible && !committed_elsewhere(problem, t.id)) columns.push_back(&t);
  }
  std::vector<std::pair<TargetId, std::size_t>> by_id;
  for (std::size_t c = 0; c < columns.size(); ++c) by_id.emplace_back(columns[c]->id, c);
  std::sort(by_id.begin(), by_id.end());
  std::vector<std::size_t> column_group(columns.size());
  for (std::size_t k = 0; k < by_id.size(); ++k) {
    const bool repeated = k > 0 && by_id[k].first == by_id[k - 1].first;
    column_group[by_id[k].second] = repeated ? column_group[by_id[k - 1].second] : by_id[k].second;
  }
  std::vector<Element> elements;
  elements.reserve(columns.size() * rows.size());
  for (std::size_t c = 0; c < columns.size(); ++c) {
    for (std::size_t r = 0; r < rows.size(); ++r) {
      elements.push_back({make_candidate(*rows[r], *columns[c]), row_group[r], column_group[c]});
    }
  }
  // The greedy assignment takes elements best first and stops at this UAV's row, which usually
  // comes long before the end: a heap orders only the elements it reaches, where a sort ordered
  // them all. Every element is distinct (its UAV and target), so the order is the sort's.
  const auto worse = [](const Element& a, const Element& b) {
    return better(b.candidate, a.candidate);
  };
  std::make_heap(elements.begin(), elements.end(), worse);
  std::vector<char> row_taken(rows.size(), 0);
  std::vector<char> column_taken(columns.size(), 0);
  for (auto end = elements.end(); end != elements.begin(); --end) {
    std::pop_heap(elements.begin(), end, worse);
    const Element& e = *(end - 1);
    if (row_taken[e.row] || column_taken[e.column]) continue;
    if (e.candidate.uav == problem.self) return e.candidate.target;
    row_taken[e.row] = 1;
    column_taken[e.column] = 1;
  }
  return kNoTarget;
}

std::vector<int> voronoi_owners(const std::vector<UavView>& uavs,
                                const std::vector<TargetView>& targets) {
  std::vector<int> owners(targets.size(), -1);
  for (std::size_t j = 0; j < targets.size(); ++j) {
    owners[j] = nearest_by_id(uavs, targets[j].position);
  }
  return owners;
}

TargetId select_voronoi(const SelectionProblem& problem) {
  const UavView* self = find_self(problem);
  if (self == nullptr) return kNoTarget;
  std::vector<const TargetView*> cell;
  for (const TargetView& t : problem.targets) {
    if (t.eligible && in_own_cell(problem, *self, t) && !committed_elsewhere(problem, t.id)) {
      cell.push_back(&t);
    }
  }
  if (cell.empty()) return select_gamma_matrix(problem);
  return best_for(*self, cell);
}

}  // namespace uavcov
