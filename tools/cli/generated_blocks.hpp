#pragma once
// Generated blocks of a Markdown document: the text between
//   <!-- BEGIN uavcov paper: ID -->  and  <!-- END uavcov paper: ID -->
// is a block's, rewritten whole by whoever generates it (`uavcov paper` for docs/results.md), so
// that a table is never typed by hand.
#include <stdexcept>
#include <string>
#include <vector>

namespace uavcov::tools {

struct GeneratedBlock {
  std::string id;
  std::string markdown;  // ends with a newline
};

class GeneratedBlockError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// `document` with the text between each pair of markers replaced by the block of that id.
// Every block must have its markers, and every marker pair a block; markers must pair up.
// @throws GeneratedBlockError naming the document and its line.
std::string replace_generated_blocks(const std::string& document, const std::string& document_name,
                                     const std::vector<GeneratedBlock>& blocks);

}  // namespace uavcov::tools
