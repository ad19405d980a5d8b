#include "memory_bus.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace uavcov::bus {

namespace {

enum class Topic : std::size_t { mission, terrain, clock, truth, state, belief, count };

// How many samples of each writer and instance a late reader still gets: the durable topics'
// latest, and about the history a DDS writer of the per-tick topics keeps.
constexpr std::size_t durable_depth(Topic t) {
  return (t == Topic::clock || t == Topic::truth) ? static_cast<std::size_t>(kLockstepWindow) : 1;
}

// The instance a sample belongs to: the UAV on the keyed topics.
std::int64_t key_of(const MissionSample&) { return 0; }
std::int64_t key_of(const TerrainSample&) { return 0; }
std::int64_t key_of(const ClockSample&) { return 0; }
std::int64_t key_of(const TruthSample&) { return 0; }
std::int64_t key_of(const StateSample& s) { return s.state.uav; }
std::int64_t key_of(const BeliefSample& s) { return s.snapshot.uav; }

struct Participant {
  std::string name;
  bool connected = true;
  std::uint32_t index = 0;  // from 1: the upper half of its writers' ids (bus.hpp)
};

struct ReaderRecord {
  virtual ~ReaderRecord() = default;
  // `sample` is the delivery's own reference, handed on (no count taken and dropped again).
  virtual void deliver(std::shared_ptr<const void> sample, WriterId writer) = 0;
  Participant* participant = nullptr;
  Topic topic{};
  bool on_arrival = false;
  bool alive = true;
  LostHandler on_lost;
};

template <typename Sample>
struct TypedReader final : ReaderRecord {
  Handler<Sample> handler;
  void deliver(std::shared_ptr<const void> sample, WriterId writer) override {
    handler(std::static_pointer_cast<const Sample>(std::move(sample)), writer);
  }
};

struct Kept {
  std::int64_t key = 0;
  std::shared_ptr<const void> sample;
};

struct WriterRecord {
  WriterId id = 0;
  Participant* participant = nullptr;
  Topic topic{};
  bool liveliness = false;  // the state topic: lost when its lease lapses
  bool lost = false;
  double last_alive = 0.0;
  // For late readers: a ring of the last durable_depth samples, the oldest at `oldest`.
  std::vector<Kept> kept;
  std::size_t oldest = 0;
};

struct Delivery {
  ReaderRecord* reader;  // kept alive by Detail::readers or Detail::retired until delivered
  std::shared_ptr<const void> sample;  // null: the writer was lost
  WriterId writer = 0;
};

}  // namespace

struct MemoryBus::Detail {
  Detail(const nodes::Timebase& t, double l) : time(t), lease(l) {}

  const nodes::Timebase& time;
  double lease;
  std::vector<std::unique_ptr<Participant>> participants;
  std::array<std::vector<std::shared_ptr<ReaderRecord>>, static_cast<std::size_t>(Topic::count)> readers;
  std::array<std::vector<WriterRecord*>, static_cast<std::size_t>(Topic::count)> writers;
  // Deliveries in order, from `queue_front`; the vector is emptied (its capacity kept) once all
  // are delivered, so that queueing allocates nothing once the queue has its usual length.
  std::vector<Delivery> queue;
  std::size_t queue_front = 0;
  bool queue_empty() const { return queue_front == queue.size(); }
  // Readers destroyed while deliveries to them may still be queued.
  std::vector<std::shared_ptr<ReaderRecord>> retired;
  WriterId next_writer = 1;
  bool in_arrival_handler = false;
  std::string violation;  // what an on-arrival handler did that it may not

  std::vector<std::shared_ptr<ReaderRecord>>& readers_of(Topic t) {
    return readers[static_cast<std::size_t>(t)];
  }
  std::vector<WriterRecord*>& writers_of(Topic t) { return writers[static_cast<std::size_t>(t)]; }

  void refuse_in_arrival_handler(const char* what) {
    if (in_arrival_handler) {
      throw std::logic_error(std::string(what) + " inside an on-arrival handler (bus.hpp)");
    }
  }

  // A participant always reaches itself (DDS delivers inside a process without a network).
  static bool reaches(const Participant* from, const Participant* to) {
    return from == to || (from->connected && to->connected);
  }

  void enqueue(const std::shared_ptr<ReaderRecord>& reader, std::shared_ptr<const void> sample,
               WriterId writer) {
    queue.push_back({reader.get(), std::move(sample), writer});
  }

  void keep(WriterRecord& w, std::int64_t key, const std::shared_ptr<const void>& sample) {
    const std::size_t depth = durable_depth(w.topic);
    if (depth == 1) {  // the latest of each instance
      const auto it = std::find_if(w.kept.begin(), w.kept.end(),
                                   [key](const Kept& k) { return k.key == key; });
      if (it != w.kept.end()) {
        it->sample = sample;
      } else {
        w.kept.push_back({key, sample});
      }
    } else if (w.kept.size() < depth) {
      w.kept.push_back({key, sample});
    } else {
      w.kept[w.oldest] = {key, sample};
      w.oldest = (w.oldest + 1) % depth;
    }
  }

  void publish(WriterRecord& w, std::int64_t key, std::shared_ptr<const void> sample) {
    keep(w, key, sample);
    alive(w);
    for (const auto& r : readers_of(w.topic)) {
      if (r->alive && reaches(w.participant, r->participant)) enqueue(r, sample, w.id);
    }
  }

  void alive(WriterRecord& w) {
    if (!w.liveliness || !w.participant->connected) return;
    w.last_alive = time.now();
    w.lost = false;
  }

  // Every reader notices a lapsed lease on its own, cut off from the writer or not.
  void lose(WriterRecord& w) {
    if (!w.liveliness || w.lost) return;
    w.lost = true;
    for (const auto& r : readers_of(w.topic)) {
      if (r->alive && r->on_lost) enqueue(r, nullptr, w.id);
    }
  }

  void check_leases() {
    const double now = time.now();
    for (WriterRecord* w : writers_of(Topic::state)) {
      if (!w->lost && now >= w->last_alive + lease) lose(*w);
    }
  }

  // A reader made late, or reconnected, gets what each writer kept, oldest first.
  void replay(const std::shared_ptr<ReaderRecord>& r, const WriterRecord& w) {
    if (!reaches(w.participant, r->participant)) return;
    for (std::size_t i = 0; i < w.kept.size(); ++i) {
      enqueue(r, w.kept[(w.oldest + i) % w.kept.size()].sample, w.id);
    }
  }

  void add_reader(const std::shared_ptr<ReaderRecord>& r) {
    refuse_in_arrival_handler("making a reader");
    for (const WriterRecord* w : writers_of(r->topic)) replay(r, *w);
    readers_of(r->topic).push_back(r);
  }

  void remove_reader(const std::shared_ptr<ReaderRecord>& r) {
    if (in_arrival_handler && violation.empty()) {
      violation = "destroying a reader inside an on-arrival handler (bus.hpp)";
    }
    r->alive = false;
    auto& list = readers_of(r->topic);
    list.erase(std::remove(list.begin(), list.end(), r), list.end());
    if (!queue_empty()) retired.push_back(r);
  }

  void add_writer(WriterRecord* w) {
    refuse_in_arrival_handler("making a writer");
    w->id = (static_cast<WriterId>(w->participant->index) << 32) | next_writer++;
    w->last_alive = time.now();
    writers_of(w->topic).push_back(w);
  }

  void remove_writer(WriterRecord* w) {
    if (in_arrival_handler && violation.empty()) {
      violation = "destroying a writer inside an on-arrival handler (bus.hpp)";
    }
    lose(*w);
    auto& list = writers_of(w->topic);
    list.erase(std::remove(list.begin(), list.end(), w), list.end());
  }

  std::int32_t matched_readers(const WriterRecord& w) {
    std::int32_t n = 0;
    for (const auto& r : readers_of(w.topic)) n += reaches(w.participant, r->participant) ? 1 : 0;
    return n;
  }

  std::int32_t matched_writers(const ReaderRecord& r) {
    std::int32_t n = 0;
    for (const WriterRecord* w : writers_of(r.topic)) {
      n += reaches(w->participant, r.participant) ? 1 : 0;
    }
    return n;
  }
};

namespace {

using Detail = MemoryBus::Detail;

// A writer's samples, each reused once nothing else holds it (no reader, delivery or late
// readers' history): a sample written every tick, with its vectors, is allocated a few dozen
// times in a mission instead of every tick (a loaned one is filled in place, bus.hpp). The bus
// is single-threaded, so a sample whose only reference is the pool's cannot be taken meanwhile:
// one that a reader still holds is never written into, and keeps its value.
template <typename Sample>
class SamplePool {
 public:
  // More than a writer's history for late readers (kLockstepWindow) and the windows its readers
  // keep (a world keeps 16 states of each UAV): the slot after the newest is nearly always free.
  static constexpr std::size_t kDepth = 2 * static_cast<std::size_t>(kLockstepWindow);

  // The sample to write next: the ring's oldest, with the buffers of what it held, when it is
  // free; otherwise a new one in its place (the held one lives on with its holders).
  const std::shared_ptr<Sample>& next() {
    if (ring_.size() < kDepth) return ring_.emplace_back(std::make_shared<Sample>());
    std::shared_ptr<Sample>& slot = ring_[next_];
    next_ = (next_ + 1) % kDepth;
    if (slot.use_count() != 1) slot = std::make_shared<Sample>();
    return slot;
  }

 private:
  std::vector<std::shared_ptr<Sample>> ring_;
  std::size_t next_ = 0;
};

template <typename Sample>
class MemoryWriter final : public Writer<Sample> {
 public:
  MemoryWriter(Detail& d, Participant* p, Topic topic, bool liveliness) : d_(d) {
    record_.participant = p;
    record_.topic = topic;
    record_.liveliness = liveliness;
    d_.add_writer(&record_);
  }
  ~MemoryWriter() override { d_.remove_writer(&record_); }

  // Into a recycled sample: copied, its vectors keep their capacity.
  void write(const Sample& sample) override {
    const std::shared_ptr<Sample>& slot = pool_.next();
    *slot = sample;
    d_.publish(record_, key_of(*slot), slot);
  }
  void write(Sample&& sample) override {
    const std::shared_ptr<Sample>& slot = pool_.next();
    *slot = std::move(sample);
    d_.publish(record_, key_of(*slot), slot);
  }
  // The recycled sample itself, filled in place.
  Sample& loan() override {
    lent_ = pool_.next();
    return *lent_;
  }
  void write_loaned() override {
    if (!lent_) throw std::logic_error("write_loaned without a loan");
    const std::int64_t key = key_of(*lent_);
    d_.publish(record_, key, std::move(lent_));  // lent_ is empty again
  }
  std::int32_t matched_readers() const override { return d_.matched_readers(record_); }
  void assert_alive() override { d_.alive(record_); }
  void flush(double) override { d_.refuse_in_arrival_handler("flushing a writer"); }

 private:
  Detail& d_;
  WriterRecord record_;
  SamplePool<Sample> pool_;
  std::shared_ptr<Sample> lent_;  // loan()'s, until write_loaned()
};

class MemoryReader final : public Reader {
 public:
  MemoryReader(Detail& d, std::shared_ptr<ReaderRecord> r) : d_(d), record_(std::move(r)) {
    d_.add_reader(record_);
  }
  ~MemoryReader() override { d_.remove_reader(record_); }
  std::int32_t matched_writers() const override { return d_.matched_writers(*record_); }
  std::map<std::string, std::int64_t> dropped() const override { return {}; }

 private:
  Detail& d_;
  std::shared_ptr<ReaderRecord> record_;
};

class MemoryParticipant final : public Bus {
 public:
  MemoryParticipant(Detail& d, Participant* p) : d_(d), participant_(p) {}

  Participant* participant() const { return participant_; }

  std::unique_ptr<Writer<MissionSample>> mission_writer() override {
    return writer<MissionSample>(Topic::mission);
  }
  std::unique_ptr<Writer<TerrainSample>> terrain_writer() override {
    return writer<TerrainSample>(Topic::terrain);
  }
  std::unique_ptr<Writer<ClockSample>> clock_writer(TimeMode) override {
    return writer<ClockSample>(Topic::clock);
  }
  std::unique_ptr<Writer<TruthSample>> truth_writer(TimeMode) override {
    return writer<TruthSample>(Topic::truth);
  }
  // Every sample is delivered here, however the radio would treat it.
  std::unique_ptr<Writer<StateSample>> state_writer(TimeMode, RadioDelivery) override {
    return writer<StateSample>(Topic::state, true);
  }
  std::unique_ptr<Writer<BeliefSample>> belief_writer() override {
    return writer<BeliefSample>(Topic::belief);
  }

  std::unique_ptr<Reader> read_missions(Handler<MissionSample> h) override {
    return reader(Topic::mission, {}, std::move(h), {});
  }
  std::unique_ptr<Reader> read_terrain(Handler<TerrainSample> h) override {
    return reader(Topic::terrain, {}, std::move(h), {});
  }
  std::unique_ptr<Reader> read_clock(const ReaderOptions& o, Handler<ClockSample> h) override {
    return reader(Topic::clock, o, std::move(h), {});
  }
  std::unique_ptr<Reader> read_truth(const ReaderOptions& o, Handler<TruthSample> h) override {
    return reader(Topic::truth, o, std::move(h), {});
  }
  std::unique_ptr<Reader> read_states(const ReaderOptions& o, Handler<StateSample> h,
                                      LostHandler lost) override {
    return reader(Topic::state, o, std::move(h), std::move(lost));
  }
  std::unique_ptr<Reader> read_beliefs(const ReaderOptions& o, Handler<BeliefSample> h) override {
    return reader(Topic::belief, o, std::move(h), {});
  }

 private:
  template <typename Sample>
  std::unique_ptr<Writer<Sample>> writer(Topic t, bool liveliness = false) {
    return std::make_unique<MemoryWriter<Sample>>(d_, participant_, t, liveliness);
  }

  template <typename Sample>
  std::unique_ptr<Reader> reader(Topic t, const ReaderOptions& o, Handler<Sample> h,
                                 LostHandler lost) {
    auto r = std::make_shared<TypedReader<Sample>>();
    r->handler = std::move(h);
    r->participant = participant_;
    r->topic = t;
    r->on_arrival = o.on_arrival;
    r->on_lost = std::move(lost);
    return std::make_unique<MemoryReader>(d_, std::move(r));
  }

  Detail& d_;
  Participant* participant_;
};

}  // namespace

MemoryBus::MemoryBus(const nodes::Timebase& time, double lease)
    : detail_(std::make_unique<Detail>(time, lease)) {}

MemoryBus::~MemoryBus() = default;

std::unique_ptr<Bus> MemoryBus::join(const std::string& name) {
  const auto index = static_cast<std::uint32_t>(detail_->participants.size() + 1);
  detail_->participants.push_back(std::make_unique<Participant>(Participant{name, true, index}));
  return std::make_unique<MemoryParticipant>(*detail_, detail_->participants.back().get());
}

std::size_t MemoryBus::deliver(std::size_t most) {
  Detail& d = *detail_;
  std::size_t delivered = 0;
  for (;;) {
    while (!d.queue_empty()) {
      if (delivered == most) return delivered;
      // Moved out before the handler runs: it may queue more (and the vector move).
      Delivery next = std::move(d.queue[d.queue_front++]);
      if (d.queue_empty()) {
        d.queue.clear();
        d.queue_front = 0;
      } else if (d.queue_front >= 1024 && 2 * d.queue_front >= d.queue.size()) {
        // A queue that is never emptied (deliver(1) while handlers write) keeps its length.
        d.queue.erase(d.queue.begin(), d.queue.begin() + static_cast<std::ptrdiff_t>(d.queue_front));
        d.queue_front = 0;
      }
      ReaderRecord& r = *next.reader;
      if (!r.alive) continue;
      ++delivered;
      d.in_arrival_handler = r.on_arrival;
      if (next.sample) {
        r.deliver(std::move(next.sample), next.writer);
      } else {
        r.on_lost(next.writer);
      }
      d.in_arrival_handler = false;
      if (!d.violation.empty()) throw std::logic_error(std::exchange(d.violation, {}));
    }
    d.retired.clear();
    d.check_leases();
    if (d.queue_empty()) return delivered;
  }
}

void MemoryBus::set_connected(const Bus& participant, bool connected) {
  Detail& d = *detail_;
  Participant* p = static_cast<const MemoryParticipant&>(participant).participant();
  if (p->connected == connected) return;
  p->connected = connected;
  if (!connected) return;
  // Both directions resume: the reconnected participant's readers get everyone's history, and
  // everyone's readers get the reconnected participant's.
  for (std::size_t t = 0; t < static_cast<std::size_t>(Topic::count); ++t) {
    for (const auto& r : d.readers[t]) {
      for (WriterRecord* w : d.writers[t]) {
        if ((r->participant == p) != (w->participant == p)) d.replay(r, *w);
      }
    }
  }
  for (WriterRecord* w : d.writers_of(Topic::state)) {
    if (w->participant == p) d.alive(*w);
  }
}

}  // namespace uavcov::bus
