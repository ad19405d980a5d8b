#include "checkpoint.hpp"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string_view>

namespace uavcov {

namespace {

// Numbers as the shortest text that reads back to the same double: a replayed tick is the tick.
void put(std::string& out, double x) {
  char buffer[32];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, x);
  out += ' ';
  out.append(buffer, error == std::errc() ? end : buffer);
}

void put(std::string& out, std::int64_t x) {
  char buffer[24];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, x);
  out += ' ';
  out.append(buffer, error == std::errc() ? end : buffer);
}

void put(std::string& out, const Vec2& v) {
  put(out, v.x());
  put(out, v.y());
}

// Reads the words of one line in order; any failure names the line.
class Words {
 public:
  Words(std::string_view line, std::size_t number) : rest_(line), number_(number) {}

  std::string_view word() {
    while (!rest_.empty() && rest_.front() == ' ') rest_.remove_prefix(1);
    const std::size_t end = std::min(rest_.find(' '), rest_.size());
    const std::string_view w = rest_.substr(0, end);
    rest_.remove_prefix(end);
    if (w.empty()) fail("the line ends too early");
    return w;
  }
  double number() {
    const std::string_view w = word();
    double x = 0.0;
    const auto [end, error] = std::from_chars(w.data(), w.data() + w.size(), x);
    if (error != std::errc() || end != w.data() + w.size()) fail_at(w, "no number");
    return x;
  }
  std::int64_t integer(std::int64_t most) {
    const std::string_view w = word();
    std::int64_t x = 0;
    const auto [end, error] = std::from_chars(w.data(), w.data() + w.size(), x);
    if (error != std::errc() || end != w.data() + w.size() || x < 0 || x > most) {
      fail_at(w, "no count in the range");
    }
    return x;
  }
  Vec2 vec2() {
    const double x = number();
    return {x, number()};
  }
  void done() {
    while (!rest_.empty() && rest_.front() == ' ') rest_.remove_prefix(1);
    if (!rest_.empty()) fail("more on the line than expected");
  }
  // (Built in steps: GCC 12 warns of a bogus overlap in a chain of string additions.)
  [[noreturn]] void fail_at(std::string_view w, const char* what) const {
    std::string text = "'";
    text += w;
    text += "' is ";
    text += what;
    fail(text);
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("line " + std::to_string(number_) + ": " + what);
  }

 private:
  std::string_view rest_;
  std::size_t number_;
};

constexpr std::int64_t kMaxTick = std::numeric_limits<std::int32_t>::max();
constexpr std::int64_t kMaxRows = 1 << 20;

CheckpointTick read_tick(Words& w) {
  CheckpointTick t;
  t.tick = w.integer(kMaxTick);
  const double time = w.number();
  const std::int64_t targets = w.integer(kMaxRows);
  for (std::int64_t j = 0; j < targets; ++j) {
    TargetTruth row;
    row.target = static_cast<TargetId>(w.integer(kMaxTick));
    row.tick = t.tick;
    row.time = time;
    const double x = w.number();
    const double y = w.number();
    row.position = Vec3(x, y, w.number());
    row.velocity = w.vec2();
    t.truth.push_back(row);
  }
  const std::int64_t states = w.integer(kMaxRows);
  for (std::int64_t i = 0; i < states; ++i) {
    UavState s;
    s.uav = static_cast<UavId>(w.integer(kMaxTick));
    s.tick = w.integer(kMaxTick);
    s.time = w.number();
    s.position = w.vec2();
    s.heading = w.vec2();
    s.speed = w.number();
    s.turn_rate = w.number();
    s.pursuit = static_cast<TargetId>(w.integer(kMaxTick));
    s.pursuit_since = w.number();
    const auto mode = enum_from_number<UavMode>(static_cast<std::uint8_t>(w.integer(255)));
    if (!mode) w.fail("a UAV mode out of range");
    s.mode = *mode;
    const std::int64_t seen = w.integer(kMaxRows);
    for (std::int64_t k = 0; k < seen; ++k) {
      Observation o;
      o.target = static_cast<TargetId>(w.integer(kMaxTick));
      o.time = w.number();
      o.position = w.vec2();
      o.velocity = w.vec2();
      s.observed.push_back(o);
    }
    t.states.push_back(std::move(s));
  }
  w.done();
  return t;
}

// Large for a long mission of a big team, but bounded as every input is.
constexpr std::uintmax_t kMaxCheckpointBytes = std::uintmax_t{8} << 30;

std::string read_whole(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw std::runtime_error(file.string() + ": not a regular file");
  }
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec || size > kMaxCheckpointBytes) {
    throw std::runtime_error(file.string() + ": unreadable, or larger than a checkpoint may be");
  }
  std::ifstream in(file, std::ios::binary);
  std::string text(static_cast<std::size_t>(size), '\0');
  if (!in.read(text.data(), static_cast<std::streamsize>(size))) {
    throw std::runtime_error(file.string() + ": cannot read it");
  }
  return text;
}

// Where the last commit ends: the byte after its "e" line, or 0 when there is none.
std::size_t committed_end(const std::string& text) {
  std::size_t end = 0;
  for (std::size_t start = 0; start < text.size();) {
    const std::size_t newline = text.find('\n', start);
    if (newline == std::string::npos) break;  // a line cut short by a crash
    if (newline == start + 1 && text[start] == 'e') end = newline + 1;
    start = newline + 1;
  }
  return end;
}

}  // namespace

std::optional<Checkpoint> read_checkpoint(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) return std::nullopt;
  std::string text = read_whole(file);
  const std::size_t end = committed_end(text);
  if (end == 0) return std::nullopt;
  text.resize(end);
  Checkpoint c;
  std::vector<CheckpointTick> block;
  CheckpointSummary summary;
  std::size_t number = 0;
  for (std::size_t start = 0; start < text.size();) {
    const std::size_t newline = text.find('\n', start);
    const std::string_view line(text.data() + start, newline - start);
    start = newline + 1;
    ++number;
    if (number == 1) {
      const std::string header = std::string(kCheckpointFormat) + " ";
      if (line.substr(0, header.size()) != header || line.size() == header.size()) {
        throw std::runtime_error(file.string() + ": not a " + kCheckpointFormat + " file");
      }
      c.mission_id = std::string(line.substr(header.size()));
      continue;
    }
    try {
      Words w(line.substr(std::min<std::size_t>(2, line.size())), number);
      switch (line.empty() ? '?' : line.front()) {
        case 't':
          block.push_back(read_tick(w));
          break;
        case 'a': {
          const std::string topic(w.word());
          TopicAccount& a = summary.topics[topic];
          a.expected = w.integer(std::numeric_limits<std::int64_t>::max());
          a.received = w.integer(std::numeric_limits<std::int64_t>::max());
          a.dropped_malformed = w.integer(std::numeric_limits<std::int64_t>::max());
          w.done();
          break;
        }
        case 'c': {
          const std::string name(w.word());
          summary.counters[name] = w.number();
          w.done();
          break;
        }
        case 'e':
          c.ticks.insert(c.ticks.end(), std::make_move_iterator(block.begin()),
                         std::make_move_iterator(block.end()));
          block.clear();
          c.summary = std::move(summary);
          summary = {};
          break;
        default:
          w.fail("a line that is none of t, a, c, e");
      }
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(file.string() + ": " + e.what());
    }
  }
  return c;
}

CheckpointWriter::CheckpointWriter(const std::filesystem::path& file, const std::string& mission_id,
                                   bool resume)
    : file_(file) {
  if (resume) {
    // What follows the last commit may be half a line: it goes, so that appending stays readable.
    std::filesystem::resize_file(file, committed_end(read_whole(file)));
  }
  out_ = std::fopen(file.c_str(), resume ? "ab" : "wb");
  if (out_ == nullptr) {
    throw std::runtime_error("cannot open " + file.string() + ": " + std::strerror(errno));
  }
  if (!resume) {
    pending_ = kCheckpointFormat;
    pending_ += ' ';
    pending_ += mission_id;
    pending_ += '\n';
  }
}

CheckpointWriter::~CheckpointWriter() {
  if (out_ != nullptr) std::fclose(out_);
}

void CheckpointWriter::tick(Tick tick, const std::vector<TargetTruth>& truth,
                            const std::vector<UavState>& states) {
  std::string& o = pending_;
  o += 't';
  put(o, static_cast<std::int64_t>(tick));
  put(o, truth.empty() ? 0.0 : truth.front().time);
  put(o, static_cast<std::int64_t>(truth.size()));
  for (const TargetTruth& t : truth) {
    put(o, static_cast<std::int64_t>(t.target));
    put(o, t.position.x());
    put(o, t.position.y());
    put(o, t.position.z());
    put(o, t.velocity);
  }
  put(o, static_cast<std::int64_t>(states.size()));
  for (const UavState& s : states) {
    put(o, static_cast<std::int64_t>(s.uav));
    put(o, static_cast<std::int64_t>(s.tick));
    put(o, s.time);
    put(o, s.position);
    put(o, s.heading);
    put(o, s.speed);
    put(o, s.turn_rate);
    put(o, static_cast<std::int64_t>(s.pursuit));
    put(o, s.pursuit_since);
    put(o, static_cast<std::int64_t>(s.mode));
    put(o, static_cast<std::int64_t>(s.observed.size()));
    for (const Observation& ob : s.observed) {
      put(o, static_cast<std::int64_t>(ob.target));
      put(o, ob.time);
      put(o, ob.position);
      put(o, ob.velocity);
    }
  }
  o += '\n';
}

void CheckpointWriter::commit(const CheckpointSummary& summary) {
  std::string& o = pending_;
  for (const auto& [topic, a] : summary.topics) {
    o += "a ";
    o += topic;
    put(o, a.expected);
    put(o, a.received);
    put(o, a.dropped_malformed);
    o += '\n';
  }
  for (const auto& [name, value] : summary.counters) {
    o += "c ";
    o += name;
    put(o, value);
    o += '\n';
  }
  o += "e\n";
  if (std::fwrite(o.data(), 1, o.size(), out_) != o.size() || std::fflush(out_) != 0) {
    throw std::runtime_error("cannot write " + file_.string() + ": " + std::strerror(errno));
  }
  pending_.clear();
}

}  // namespace uavcov
