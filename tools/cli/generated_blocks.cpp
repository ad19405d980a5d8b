#include "generated_blocks.hpp"

#include <map>
#include <set>
#include <sstream>
#include <string_view>

namespace uavcov::tools {

namespace {

constexpr std::string_view kBegin = "<!-- BEGIN uavcov paper: ";
constexpr std::string_view kEnd = "<!-- END uavcov paper: ";
constexpr std::string_view kClose = " -->";

// The id of a marker line of the given kind, or empty.
std::string marker_id(const std::string& line, std::string_view kind) {
  if (line.rfind(kind, 0) != 0 || line.size() < kind.size() + kClose.size() ||
      line.compare(line.size() - kClose.size(), kClose.size(), kClose) != 0) {
    return "";
  }
  return line.substr(kind.size(), line.size() - kind.size() - kClose.size());
}

}  // namespace

std::string replace_generated_blocks(const std::string& document, const std::string& name,
                                     const std::vector<GeneratedBlock>& blocks) {
  std::map<std::string, const GeneratedBlock*> by_id;
  for (const GeneratedBlock& b : blocks) by_id[b.id] = &b;
  std::set<std::string> seen;
  std::ostringstream out;
  std::istringstream in(document);
  std::string line;
  std::string open;  // id of the block being replaced
  std::size_t open_line = 0, number = 0;
  const auto fail = [&](std::size_t at, const std::string& what) {
    throw GeneratedBlockError(name + ":" + std::to_string(at) + ": " + what);
  };
  while (std::getline(in, line)) {
    ++number;
    const std::string begin = marker_id(line, kBegin);
    const std::string end = marker_id(line, kEnd);
    if (!begin.empty()) {
      if (!open.empty()) fail(number, "block '" + begin + "' begins inside block '" + open + "'");
      if (!by_id.contains(begin)) {
        fail(number, "block '" + begin + "' is not one uavcov paper generates");
      }
      if (!seen.insert(begin).second) fail(number, "block '" + begin + "' appears twice");
      open = begin;
      open_line = number;
      out << line << '\n' << by_id[begin]->markdown;
    } else if (!end.empty()) {
      if (end != open) {
        fail(number, "END of '" + end + "' without its BEGIN" +
                         (open.empty() ? "" : " (open: '" + open + "')"));
      }
      open.clear();
      out << line << '\n';
    } else if (open.empty()) {
      out << line << '\n';
    }
  }
  if (!open.empty()) fail(open_line, "block '" + open + "' has no END marker");
  for (const GeneratedBlock& b : blocks) {
    if (!seen.contains(b.id)) {
      throw GeneratedBlockError(name + ": no markers for block '" + b.id + "' (" +
                                std::string(kBegin) + b.id + std::string(kClose) + " ... " +
                                std::string(kEnd) + b.id + std::string(kClose) + ")");
    }
  }
  return out.str();
}

}  // namespace uavcov::tools
