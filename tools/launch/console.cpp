#include "console.hpp"

#include <sys/ioctl.h>
#include <unistd.h>

#include <cerrno>

namespace uavcov::tools {

namespace {

// Off a terminal, how often a progress update may become a line of the log.
constexpr std::chrono::seconds kProgressPeriod{5};

void write_all(int fd, std::string_view text) {
  while (!text.empty()) {
    const ssize_t n = ::write(fd, text.data(), text.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;  // a closed stdout (EPIPE) must not stop the launcher
    text.remove_prefix(static_cast<std::size_t>(n));
  }
}

// Columns of the terminal on stderr; a live line wider than that would wrap, and '\r' would
// then redraw only its last row.
std::size_t terminal_width() {
  winsize size{};
  if (::ioctl(STDERR_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_col > 0) return size.ws_col;
  return 80;
}

// The first `columns` characters of UTF-8 text (one column per code point: good enough for a
// progress line).
std::string_view first_columns(std::string_view text, std::size_t columns) {
  std::size_t count = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const bool continuation = (static_cast<unsigned char>(text[i]) & 0xc0) == 0x80;
    if (!continuation && count++ == columns) return text.substr(0, i);
  }
  return text;
}

}  // namespace

Console::Console(bool quiet) : quiet_(quiet), terminal_(::isatty(STDERR_FILENO) == 1) {}

Console::~Console() {
  if (live_drawn_) write_err("\n");
}

void Console::write_err(std::string_view text) { write_all(STDERR_FILENO, text); }

void Console::clear_live() {
  if (live_drawn_) write_err("\r\033[K");
  live_drawn_ = false;
}

void Console::draw_live() {
  if (live_source_.empty() || live_text_.empty()) return;
  const std::string text = live_source_ + " " + live_text_;
  std::string out = "\r\033[K";
  out += first_columns(text, terminal_width() - 1);
  write_err(out);
  live_drawn_ = true;
}

void Console::line(const std::string& source, std::string_view text) {
  if (quiet_) return;
  clear_live();
  // A line from the live line's own source overwrites it, as on a terminal; the next update
  // brings it back.
  if (source == live_source_) live_text_.clear();
  // Likewise, an update held back by the rate limit is out of date once the source moved on.
  if (const auto it = throttles_.find(source); it != throttles_.end()) it->second.held.clear();
  std::string out = source + " ";
  out += text;
  out += '\n';
  write_err(out);
  draw_live();
}

void Console::note(std::string_view text) {
  if (quiet_) return;
  error(text);
}

void Console::error(std::string_view text) {
  clear_live();
  std::string out(text);
  out += '\n';
  write_err(out);
  draw_live();
}

void Console::summary(std::string_view text) {
  clear_live();
  write_all(STDOUT_FILENO, text);
  draw_live();
}

void Console::progress(const std::string& source, std::string_view text, bool complete,
                       bool may_be_live) {
  if (quiet_) return;
  if (terminal_ && may_be_live && (live_source_.empty() || live_source_ == source)) {
    live_source_ = source;
    live_text_ = text;
    draw_live();
    return;
  }
  if (!complete) return;  // a half-written update is not worth a line of the log
  Throttle& t = throttles_[source];
  const Clock::time_point now = Clock::now();
  if (t.printed && now - *t.printed < kProgressPeriod) {
    t.held = text;
    return;
  }
  t.printed = now;
  t.held.clear();
  line(source, text);
}

void Console::end_progress(const std::string& source) {
  if (source == live_source_) {
    if (live_drawn_) write_err("\n");
    live_drawn_ = false;
    live_source_.clear();
    live_text_.clear();
  }
  const auto it = throttles_.find(source);
  if (it != throttles_.end() && !it->second.held.empty()) {
    const std::string held = std::move(it->second.held);
    throttles_.erase(it);
    line(source, held);
  }
}

}  // namespace uavcov::tools
