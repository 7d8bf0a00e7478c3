// The part list of a CAD export (`gerotor export --parts`, the GUI's export): names and parsing.
#include <gtest/gtest.h>

#include <string>

#include "gerotor/part_set.hpp"

namespace gerotor {
namespace {

TEST(PartSet, ParsesEachNameAndAnyOrder) {
  EXPECT_EQ(parse_part_set("inner").value(), (PartSet{true, false, false, false}));
  EXPECT_EQ(parse_part_set("outer").value(), (PartSet{false, true, false, false}));
  EXPECT_EQ(parse_part_set("ports").value(), (PartSet{false, false, true, false}));
  EXPECT_EQ(parse_part_set("housing").value(), (PartSet{false, false, false, true}));
  EXPECT_EQ(parse_part_set("housing,inner").value(), (PartSet{true, false, false, true}));
  EXPECT_EQ(parse_part_set("outer,inner,outer").value(), (PartSet{true, true, false, false}));
  EXPECT_EQ(parse_part_set("inner,outer,ports,housing").value(), PartSet::all());
}

TEST(PartSet, DefaultListIsBothRotors) {
  EXPECT_EQ(parse_part_set(default_part_list).value(), (PartSet{true, true, false, false}));
  EXPECT_FALSE(parse_part_set(default_part_list)->needs_housing_parts());
  EXPECT_TRUE(parse_part_set("ports")->needs_housing_parts());
  EXPECT_TRUE(parse_part_set("housing")->needs_housing_parts());
}

TEST(PartSet, UnknownOrEmptyItemIsRefusedWithTheFirstOne) {
  struct Case {
    const char* text;
    const char* item;
  };
  for (const Case c : {Case{"bogus", "bogus"}, Case{"", ""}, Case{"inner,", ""}, Case{",inner", ""},
                       Case{"inner,Outer", "Outer"}, Case{"in ner", "in ner"}, Case{"inner, outer", " outer"},
                       Case{"x,y", "x"}}) {
    SCOPED_TRACE(c.text);
    const Result<PartSet> parsed = parse_part_set(c.text);
    ASSERT_FALSE(parsed);
    ASSERT_EQ(parsed.diagnostics().size(), 1U);
    EXPECT_EQ(parsed.diagnostics().front().rule, rule::unknown_part);
    EXPECT_EQ(parsed.diagnostics().front().message,
              std::string("unknown part '") + c.item + "' (parts: inner, outer, ports, housing)");
  }
}

}  // namespace
}  // namespace gerotor
