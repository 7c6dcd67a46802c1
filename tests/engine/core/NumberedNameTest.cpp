#include "hf/core/NumberedName.h"

#include <gtest/gtest.h>

namespace hf {
namespace {

TEST(NumberInName, ReadsTheNumberBetweenPrefixAndSuffix) {
  EXPECT_EQ(numberInName("tree-3.json.gz", "tree-", ".json.gz"), 3);
  EXPECT_EQ(numberInName("frame-000012.pose.txt", "frame-", ".pose.txt"), 12);
  EXPECT_EQ(numberInName("tree-0.json.gz", "tree-", ".json.gz"), 0);
}

TEST(NumberInName, RejectsEverythingElse) {
  EXPECT_FALSE(numberInName("tree-.json.gz", "tree-", ".json.gz"));      // no digits
  EXPECT_FALSE(numberInName("tree-3a.json.gz", "tree-", ".json.gz"));    // not only digits
  EXPECT_FALSE(numberInName("tree--3.json.gz", "tree-", ".json.gz"));    // no sign
  EXPECT_FALSE(numberInName("tree-3.json", "tree-", ".json.gz"));        // other suffix
  EXPECT_FALSE(numberInName("xtree-3.json.gz", "tree-", ".json.gz"));    // other prefix
  EXPECT_FALSE(numberInName("tree-3.json.gz~", "tree-", ".json.gz"));    // trailing text
  EXPECT_FALSE(numberInName("tree-99999999999999999999.json.gz", "tree-", ".json.gz"));  // too large
  EXPECT_FALSE(numberInName("", "tree-", ".json.gz"));
}

}  // namespace
}  // namespace hf
