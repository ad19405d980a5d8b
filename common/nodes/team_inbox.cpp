#include "team_inbox.hpp"

#include "trust.hpp"

#include <algorithm>
#include <cmath>

namespace uavcov::nodes {

namespace {
// Sequence numbers remembered per teammate to tell a state relayed twice from a new one.
constexpr std::uint64_t kSequencesKept = 256;
}  // namespace

bool TeamInbox::SequenceWindow::insert(std::uint64_t sequence) {
  const auto begin = sorted_.begin() + static_cast<std::ptrdiff_t>(begin_);
  // Nearly always the newest: it goes at the end.
  const auto at = sorted_.empty() || sorted_.back() < sequence
                      ? sorted_.end()
                      : std::lower_bound(begin, sorted_.end(), sequence);
  if (at != sorted_.end() && *at == sequence) return false;
  if (at == begin && sorted_.size() - begin_ == kSequencesKept) {
    return true;  // older than every one kept: a set would take it and drop it at once
  }
  sorted_.insert(at, sequence);
  if (sorted_.size() - begin_ > kSequencesKept) ++begin_;
  if (begin_ >= kSequencesKept) {  // the forgotten ones go in one move, not one at a time
    sorted_.erase(sorted_.begin(), sorted_.begin() + static_cast<std::ptrdiff_t>(begin_));
    begin_ = 0;
  }
  return true;
}

TeamInbox::TeamInbox(const Scenario& scenario, UavId self)
    : dt_(scenario.dt), region_(scenario.region), comm_(scenario.comm), self_(self) {
  if (comm_.enabled) model_.emplace(comm_, scenario.seed);
}

TeamInbox::Peer& TeamInbox::peer(UavId id) {
  const auto [it, fresh] = peers_.try_emplace(id);
  if (fresh) {
    it->second.receipt.from = id;
    it->second.receipt.age_ticks.assign(kAgeBins, 0);
    if (model_) it->second.channel.emplace(*model_, id, self_);
  }
  return it->second;
}

bool TeamInbox::offer(const UavState& state, Tick now, const Vec2& own) {
  if (state.uav == self_) return true;
  Peer& p = peer(state.uav);
  // The same state again (a clock that relays it twice, a state sent again): one message.
  if (state.sequence != 0 && !p.offered.insert(state.sequence)) return true;
  Tick due = now;
  if (p.channel) {
    const auto delivered =
        p.channel->deliver(state.tick, LinkTraffic::state, (state.position - own).norm());
    if (!delivered) return false;
    due = now + (*delivered - std::max<Tick>(state.tick, 0));
  }
  // After every one held that is due no later (a multimap's order); into a spare slot, whose
  // buffers the copy reuses.
  if (p.held_count == p.held.size()) p.held.emplace_back();
  const auto held_end = p.held.begin() + static_cast<std::ptrdiff_t>(p.held_count);
  const auto at = std::upper_bound(p.held.begin(), held_end, due,
                                   [](Tick t, const Held& h) { return t < h.due; });
  std::rotate(at, held_end, held_end + 1);
  at->due = due;
  // Without a link model the decisions take the states as they came: only the pose and the
  // sequence number are measured, so the sightings are not copied.
  if (model_) {
    at->state = state;
  } else {
    assign_pose(at->state, state);
  }
  ++p.held_count;
  return true;
}

bool TeamInbox::offer_snapshot(const BeliefSnapshot& snapshot, const Vec2& own) {
  if (!model_ || snapshot.uav == self_) return true;
  Peer& p = peer(snapshot.uav);
  const Tick tick = std::llround(snapshot.time / dt_);
  // The sender's position is that of its newest state here (the snapshot carries none).
  const Vec2 from = p.newest ? p.newest->position : own;
  return p.channel->deliver(tick, LinkTraffic::snapshot, (from - own).norm()).has_value();
}

void TeamInbox::deliver(Peer& p, const UavState& state) {
  LinkReceipt& r = p.receipt;
  if (state.sequence != 0) {
    if (r.received == 0) {
      r.first_sequence = r.newest_sequence = state.sequence;
    } else {
      r.first_sequence = std::min(r.first_sequence, state.sequence);
      r.newest_sequence = std::max(r.newest_sequence, state.sequence);
    }
    ++r.received;
  }
  if (model_) p.unmerged.insert(p.unmerged.end(), state.observed.begin(), state.observed.end());
  if (!p.newest) {
    p.newest.emplace();
    assign_pose(*p.newest, state);
    p.news = true;
  } else if (state.tick > p.newest->tick) {
    assign_pose(*p.newest, state);
    p.news = true;
  }
}

UavState TeamInbox::flown_forward(const UavState& state, Tick to) const {
  UavState s = state;
  // The teammate keeps its speed and turn rate: a unicycle flown on, one tick at a time.
  for (Tick t = state.tick; t < to; ++t) {
    const double turn = s.turn_rate * dt_;
    const Vec2 h = s.heading;
    s.heading = Vec2(h.x() * std::cos(turn) - h.y() * std::sin(turn),
                     h.x() * std::sin(turn) + h.y() * std::cos(turn))
                    .normalized();
    s.position += s.speed * dt_ * s.heading;
  }
  s.position.x() = std::clamp(s.position.x(), 0.0, region_.width);
  s.position.y() = std::clamp(s.position.y(), 0.0, region_.height);
  return s;
}

const std::vector<UavState>& TeamInbox::team_at(Tick k) {
  std::size_t members = 0;
  for (auto& [id, p] : peers_) {
    std::size_t due = 0;
    for (; due < p.held_count && p.held[due].due <= k; ++due) deliver(p, p.held[due].state);
    // The delivered ones become spare slots, behind those still held.
    const auto held_end = p.held.begin() + static_cast<std::ptrdiff_t>(p.held_count);
    std::rotate(p.held.begin(), p.held.begin() + static_cast<std::ptrdiff_t>(due), held_end);
    p.held_count -= due;
    if (!p.newest) continue;
    if (p.news) p.last_news = k;
    p.news = false;
    LinkReceipt& r = p.receipt;
    r.longest_outage = std::max<std::int64_t>(r.longest_outage, k - p.last_news);
    const Tick age = std::max<Tick>(0, k - p.newest->tick);
    ++r.age_ticks[std::min<std::size_t>(static_cast<std::size_t>(age), kAgeBins - 1)];
    if (static_cast<double>(age) * dt_ > comm_.max_age) continue;  // too old to act on
    if (!model_) continue;  // measured only (modelled())
    if (members == team_.size()) team_.emplace_back();
    UavState& s = team_[members++];
    if (comm_.dead_reckoning && age > 0) {
      s = flown_forward(*p.newest, k);
    } else {
      assign_pose(s, *p.newest);
    }
    // The sightings change hands; the buffer handed on last tick takes the next ones.
    s.observed.swap(p.unmerged);
    p.unmerged.clear();
  }
  team_.resize(members);
  return team_;
}

void TeamInbox::forget(UavId id) {
  const auto it = peers_.find(id);
  if (it == peers_.end()) return;
  it->second.held_count = 0;
  it->second.unmerged.clear();
  it->second.newest.reset();
}

bool TeamInbox::holds(UavId id) const {
  const auto it = peers_.find(id);
  return it != peers_.end() && it->second.newest.has_value();
}

std::vector<LinkReceipt> TeamInbox::receipts() const {
  std::vector<LinkReceipt> out;
  for (const auto& [id, p] : peers_) {
    if (p.receipt.received > 0) out.push_back(p.receipt);
  }
  return out;
}

}  // namespace uavcov::nodes
