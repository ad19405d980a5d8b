#include "pursuit_selection.hpp"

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
  std::vector<const UavView*> rows;
  for (const UavView& u : problem.uavs) {
    if (u.id == problem.self || u.committed == kNoTarget) rows.push_back(&u);
  }
  std::vector<Candidate> elements;
  for (const TargetView& t : problem.targets) {
    if (!t.eligible || committed_elsewhere(problem, t.id)) continue;
    for (const UavView* u : rows) elements.push_back(make_candidate(*u, t));
  }
  std::sort(elements.begin(), elements.end(), better);
  std::vector<UavId> assigned_rows;
  std::vector<TargetId> assigned_columns;
  for (const Candidate& c : elements) {
    if (std::find(assigned_rows.begin(), assigned_rows.end(), c.uav) != assigned_rows.end()) continue;
    if (std::find(assigned_columns.begin(), assigned_columns.end(), c.target) !=
        assigned_columns.end())
      continue;
    if (c.uav == problem.self) return c.target;
    assigned_rows.push_back(c.uav);
    assigned_columns.push_back(c.target);
  }
  return kNoTarget;
}

std::vector<int> voronoi_owners(const std::vector<UavView>& uavs,
                                const std::vector<TargetView>& targets) {
  std::vector<int> owners(targets.size(), -1);
  for (std::size_t j = 0; j < targets.size(); ++j) {
    double best = 0.0;
    for (std::size_t i = 0; i < uavs.size(); ++i) {
      const double d = (targets[j].position - uavs[i].position).squaredNorm();
      const int current = owners[j];
      if (current < 0 || d < best ||
          (d == best && uavs[i].id < uavs[static_cast<std::size_t>(current)].id)) {
        owners[j] = static_cast<int>(i);
        best = d;
      }
    }
  }
  return owners;
}

TargetId select_voronoi(const SelectionProblem& problem) {
  const UavView* self = find_self(problem);
  if (self == nullptr) return kNoTarget;
  const auto self_index = static_cast<int>(self - problem.uavs.data());
  const std::vector<int> owners = voronoi_owners(problem.uavs, problem.targets);
  std::vector<const TargetView*> cell;
  for (std::size_t j = 0; j < problem.targets.size(); ++j) {
    const TargetView& t = problem.targets[j];
    if (owners[j] == self_index && t.eligible && !committed_elsewhere(problem, t.id)) {
      cell.push_back(&t);
    }
  }
  if (cell.empty()) return select_gamma_matrix(problem);
  return best_for(*self, cell);
}

}  // namespace uavcov
