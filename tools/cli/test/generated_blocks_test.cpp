// The generated blocks of a Markdown document (uavcov paper's docs/results.md): replaced whole,
// everything outside kept, and every way the markers can be wrong refused with the line.
#include "generated_blocks.hpp"

#include <gtest/gtest.h>

#include <string>

namespace uavcov::tools {
namespace {

const std::vector<GeneratedBlock> kBlocks = {{"a", "| new a |\n"}, {"b", "new b\n\nparagraph\n"}};

std::string error_of(const std::string& doc, const std::vector<GeneratedBlock>& blocks = kBlocks) {
  try {
    replace_generated_blocks(doc, "doc.md", blocks);
  } catch (const GeneratedBlockError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted:\n" << doc;
  return "";
}

TEST(GeneratedBlocks, ReplacesEachBlockWholeAndKeepsTheRest) {
  // GIVEN a document with two blocks holding old (or no) text WHEN they are regenerated
  const std::string doc =
      "# Title\nprose 1\n<!-- BEGIN uavcov paper: a -->\n| old a |\n| old a, row 2 |\n"
      "<!-- END uavcov paper: a -->\nprose 2\n<!-- BEGIN uavcov paper: b -->\n"
      "<!-- END uavcov paper: b -->\nend\n";
  const std::string out = replace_generated_blocks(doc, "doc.md", kBlocks);
  // THEN the markers stay, their text is the blocks', and the prose is untouched.
  EXPECT_EQ(out,
            "# Title\nprose 1\n<!-- BEGIN uavcov paper: a -->\n| new a |\n<!-- END uavcov paper: a -->\n"
            "prose 2\n<!-- BEGIN uavcov paper: b -->\nnew b\n\nparagraph\n<!-- END uavcov paper: b -->\n"
            "end\n");
  // AND regenerating the result changes nothing.
  EXPECT_EQ(replace_generated_blocks(out, "doc.md", kBlocks), out);
}

TEST(GeneratedBlocks, RefusesBrokenMarkersWithTheLine) {
  const std::string a = "<!-- BEGIN uavcov paper: a -->\n<!-- END uavcov paper: a -->\n";
  const std::string b = "<!-- BEGIN uavcov paper: b -->\n<!-- END uavcov paper: b -->\n";
  EXPECT_NE(error_of("x\n<!-- BEGIN uavcov paper: a -->\n" + b).find("doc.md:3: block 'b' begins inside block 'a'"),
            std::string::npos);
  EXPECT_NE(error_of(a + "<!-- BEGIN uavcov paper: b -->\nno end\n").find("doc.md:3: block 'b' has no END marker"),
            std::string::npos);
  EXPECT_NE(error_of(a + "<!-- END uavcov paper: b -->\n" + b).find("doc.md:3: END of 'b' without its BEGIN"),
            std::string::npos);
  EXPECT_NE(error_of(a + b + a).find("doc.md:5: block 'a' appears twice"), std::string::npos);
  EXPECT_NE(error_of(a + b + "<!-- BEGIN uavcov paper: c -->\n<!-- END uavcov paper: c -->\n")
                .find("doc.md:5: block 'c' is not one uavcov paper generates"),
            std::string::npos);
  EXPECT_NE(error_of(a).find("doc.md: no markers for block 'b'"), std::string::npos);
}

}  // namespace
}  // namespace uavcov::tools
