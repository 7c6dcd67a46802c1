#include "Verb.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace hf::cli {
namespace {

TEST(VerbTable, HasInfoAndConvert) {
  ASSERT_NE(findVerb("info"), nullptr);
  ASSERT_NE(findVerb("convert"), nullptr);
  EXPECT_EQ(findVerb("no-such-verb"), nullptr);
}

TEST(VerbTable, EveryVerbHasAUniqueNameASummaryAndFunctions) {
  std::set<std::string> names;
  for (const Verb& verb : verbTable()) {
    EXPECT_TRUE(names.insert(std::string(verb.name)).second) << "duplicate verb " << verb.name;
    EXPECT_FALSE(verb.summary.empty()) << verb.name;
    EXPECT_EQ(verb.summary.find('\n'), std::string_view::npos) << verb.name << ": summary must be one line";
    EXPECT_NE(verb.declare, nullptr) << verb.name;
    EXPECT_NE(verb.run, nullptr) << verb.name;
  }
}

TEST(VerbTable, EveryVerbDeclaresItsOptionsWithoutClashes) {
  for (const Verb& verb : verbTable()) {
    ArgParser parser("hf " + std::string(verb.name), std::string(verb.summary));
    ASSERT_NO_THROW(verb.declare(parser)) << verb.name;
    // The global option the command line adds to every verb must still fit.
    ASSERT_NO_THROW(parser.group("Global options").option({"--device"}, "D", "device", "auto")) << verb.name;
    EXPECT_NE(parser.help().find("--device D"), std::string::npos) << verb.name;
  }
}

}  // namespace
}  // namespace hf::cli
