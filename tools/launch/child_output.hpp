#pragma once
// A child's output as the launcher shows it: split into lines the way a terminal would show them,
// and the last lines kept for the error report when the child fails.
#include <cstddef>
#include <deque>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace uavcov::tools {

// '\n' ends a line; '\r' returns to the start of the line, so the text between carriage returns
// is a progress update that the next one overwrites (the monitor's live line). Escape sequences
// and other control characters are removed: the launcher draws its own live line and must know
// how wide it is. Empty lines are dropped.
class OutputSplitter {
 public:
  struct Piece {
    std::string text;
    bool progress = false;  // ended by '\r' rather than '\n'
  };

  // Bytes as read from the pipe (any chunking); returns the pieces they complete, in order.
  std::vector<Piece> feed(std::string_view bytes);
  // Text typed after the last '\r' that no terminator has ended yet: a progress update still
  // being written (a program that writes "\r" before its text rather than after).
  std::optional<std::string> pending_progress() const;
  // At the end of the output: the unterminated rest, as a final line.
  std::optional<Piece> finish();

 private:
  std::optional<Piece> take(bool progress);

  std::string current_;
  bool after_carriage_return_ = false;
};

// Removes ANSI escape sequences and control characters other than tab.
std::string strip_controls(std::string_view text);

// The last `capacity` lines of a stream.
class LineTail {
 public:
  explicit LineTail(std::size_t capacity) : capacity_(capacity) {}
  void push(std::string line);
  const std::deque<std::string>& lines() const { return lines_; }

 private:
  std::size_t capacity_;
  std::deque<std::string> lines_;
};

}  // namespace uavcov::tools
