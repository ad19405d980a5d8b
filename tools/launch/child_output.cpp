#include "child_output.hpp"

namespace uavcov::tools {

namespace {

// A child that writes without ever ending a line must not grow the launcher's memory.
constexpr std::size_t kMaxLine = 16 * 1024;

}  // namespace

std::string strip_controls(std::string_view text) {
  std::string clean;
  clean.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == 0x1b) {
      if (i + 1 < text.size() && text[i + 1] == '[') {
        // CSI: parameters and intermediates, then one final byte in 0x40-0x7e.
        i += 2;
        while (i < text.size() && (static_cast<unsigned char>(text[i]) < 0x40 ||
                                   static_cast<unsigned char>(text[i]) > 0x7e)) {
          ++i;
        }
      } else if (i + 1 < text.size() && text[i + 1] == ']') {
        // OSC (window titles): up to BEL or ESC backslash.
        i += 2;
        while (i < text.size() && text[i] != '\a' &&
               !(text[i] == 0x1b && i + 1 < text.size() && text[i + 1] == '\\')) {
          ++i;
        }
        if (i < text.size() && text[i] == 0x1b) ++i;
      } else {
        ++i;  // a two-byte escape
      }
      continue;
    }
    if ((c < 0x20 && c != '\t') || c == 0x7f) continue;
    clean.push_back(static_cast<char>(c));
  }
  return clean;
}

namespace {

// Trailing blanks are padding that overwrites a longer previous progress line; leading blanks
// of a progress line are the same, but a normal line's indentation is kept (tables, traces).
std::optional<std::string> trimmed(std::string text, bool progress) {
  const std::size_t last = text.find_last_not_of(" \t");
  if (last == std::string::npos) return std::nullopt;
  text.erase(last + 1);
  if (progress) text.erase(0, text.find_first_not_of(" \t"));
  return text;
}

}  // namespace

std::optional<OutputSplitter::Piece> OutputSplitter::take(bool progress) {
  // A line typed after '\r' is a progress line even when '\n' ends it (the last update).
  std::optional<std::string> text =
      trimmed(strip_controls(current_), progress || after_carriage_return_);
  current_.clear();
  if (!text) return std::nullopt;
  return Piece{std::move(*text), progress};
}

std::vector<OutputSplitter::Piece> OutputSplitter::feed(std::string_view bytes) {
  std::vector<Piece> pieces;
  for (const char c : bytes) {
    if (c == '\n' || c == '\r') {
      if (auto piece = take(c == '\r')) pieces.push_back(std::move(*piece));
      after_carriage_return_ = c == '\r';
      continue;
    }
    current_.push_back(c);
    if (current_.size() >= kMaxLine) {
      if (auto piece = take(after_carriage_return_)) pieces.push_back(std::move(*piece));
    }
  }
  return pieces;
}

std::optional<std::string> OutputSplitter::pending_progress() const {
  if (!after_carriage_return_ || current_.empty()) return std::nullopt;
  return trimmed(strip_controls(current_), true);
}

std::optional<OutputSplitter::Piece> OutputSplitter::finish() {
  after_carriage_return_ = false;
  return take(false);
}

void LineTail::push(std::string line) {
  lines_.push_back(std::move(line));
  while (lines_.size() > capacity_) lines_.pop_front();
}

}  // namespace uavcov::tools
