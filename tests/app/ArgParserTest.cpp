#include "ArgParser.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace hf::cli {
namespace {

// The thesis's annotation tool and CURFIL's trainer, as `hf` verbs would declare them.
ArgParser annotateParser() {
  ArgParser parser("hf annotate", "boxes into a dataset folder");
  parser.option({"--input-file", "-if"}, "SOURCE", "recording to annotate")
      .requiredOption({"--write-training-data", "-wtd"}, "DIR", "dataset folder to write")
      .option({"--model-size", "-ms"}, "M", "edge of the TSDF cube, metres", "2")
      .option({"--volumetric-size", "-vs"}, "V", "voxels per edge", "256")
      .list({"--input-forest", "-ifo"}, "TREE", "forest files")
      .flag({"--verbose", "-v"}, "say more")
      .option({"--useCIELab"}, "BOOL", "CURFIL's colour space switch", "false");
  return parser;
}

std::string usageErrorOf(const ArgParser& parser, const std::vector<std::string>& args) {
  try {
    parser.parse(args);
  } catch (const UsageError& error) {
    return error.what();
  }
  return "no error";
}

TEST(ArgParser, ReadsThesisStyleOneDashMultiLetterFlags) {
  const ParsedArgs args = annotateParser().parse({"-if", "video.oni", "-wtd", "/data/train", "-ms", "3", "-vs", "512"});
  EXPECT_EQ(args.value("--input-file"), "video.oni");
  EXPECT_EQ(args.value("-wtd"), "/data/train");
  EXPECT_DOUBLE_EQ(args.number("model-size"), 3.0);
  EXPECT_EQ(args.integer("-vs"), 512);
}

TEST(ArgParser, LongNamesAndTheEqualsFormGiveTheSameValues) {
  const ParsedArgs args = annotateParser().parse({"--write-training-data=/data/train", "--model-size", "1.5",
                                                  "-vs=128"});
  EXPECT_EQ(args.value("-wtd"), "/data/train");
  EXPECT_DOUBLE_EQ(args.number("-ms"), 1.5);
  EXPECT_EQ(args.integer("--volumetric-size"), 128);
}

TEST(ArgParser, AbsentOptionsTakeTheirDefaults) {
  const ParsedArgs args = annotateParser().parse({"-wtd", "out"});
  EXPECT_FALSE(args.given("-ms"));
  EXPECT_DOUBLE_EQ(args.number("-ms"), 2.0);
  EXPECT_FALSE(args.optionalValue("-if").has_value());
  EXPECT_FALSE(args.flag("--verbose"));
  EXPECT_FALSE(args.boolean("--useCIELab"));
}

TEST(ArgParser, AnUnknownFlagListsTheValidOnesAndSuggestsTheClosest) {
  const std::string message = usageErrorOf(annotateParser(), {"-wtd", "out", "--modelsize", "3"});
  EXPECT_NE(message.find("unknown option '--modelsize'"), std::string::npos) << message;
  EXPECT_NE(message.find("did you mean --model-size?"), std::string::npos) << message;
  for (const char* name : {"--input-file", "-if", "-wtd", "-ms", "-vs", "-ifo", "--help"})
    EXPECT_NE(message.find(name), std::string::npos) << name << " not listed in: " << message;
}

TEST(ArgParser, AOneDashSpellingOfALongNameIsANearMiss) {
  const std::string message = usageErrorOf(annotateParser(), {"-wtd", "out", "-model-size", "3"});
  EXPECT_NE(message.find("did you mean --model-size?"), std::string::npos) << message;
}

TEST(ArgParser, AFarMissSuggestsNothing) {
  const std::string message = usageErrorOf(annotateParser(), {"-wtd", "out", "--colour-balance"});
  EXPECT_EQ(message.find("did you mean"), std::string::npos) << message;
  EXPECT_NE(message.find("valid options:"), std::string::npos) << message;
}

TEST(ArgParser, AMissingValueIsAnError) {
  EXPECT_NE(usageErrorOf(annotateParser(), {"-wtd"}).find("option -wtd needs a value (DIR)"), std::string::npos);
  const std::string message = usageErrorOf(annotateParser(), {"-wtd", "out", "-ms", "-vs", "3"});
  EXPECT_NE(message.find("option -ms needs a value (M), got option -vs"), std::string::npos) << message;
}

TEST(ArgParser, AMissingRequiredOptionIsAnError) {
  const std::string message = usageErrorOf(annotateParser(), {"-if", "video.oni"});
  EXPECT_NE(message.find("missing option --write-training-data or -wtd"), std::string::npos) << message;
}

TEST(ArgParser, BadNumbersAreClearErrors) {
  const ParsedArgs args = annotateParser().parse({"-wtd", "out", "-vs", "12x", "-ms", "big"});
  try {
    args.integer("-vs");
    FAIL();
  } catch (const UsageError& error) {
    EXPECT_STREQ(error.what(), "--volumetric-size: '12x' is not a whole number");
  }
  try {
    args.number("-ms");
    FAIL();
  } catch (const UsageError& error) {
    EXPECT_STREQ(error.what(), "--model-size: 'big' is not a number");
  }
  const ParsedArgs small = annotateParser().parse({"-wtd", "out", "-vs", "0"});
  try {
    small.integer("-vs", 1, 4096);
    FAIL();
  } catch (const UsageError& error) {
    EXPECT_STREQ(error.what(), "--volumetric-size must be between 1 and 4096, got 0");
  }
}

TEST(ArgParser, NegativeNumbersAreValuesNotOptions) {
  const ParsedArgs args = annotateParser().parse({"-wtd", "out", "-ms", "-2.5"});
  EXPECT_DOUBLE_EQ(args.number("-ms"), -2.5);
}

TEST(ArgParser, AListOptionTakesEveryArgumentUpToTheNextOption) {
  // What the shell makes of  -ifo trees/tree-*.json.gz
  const ParsedArgs args =
      annotateParser().parse({"-if", "v.oni", "-ifo", "tree-0.json.gz", "tree-1.json.gz", "tree-2.json.gz", "-wtd", "d"});
  EXPECT_EQ(args.values("-ifo"), (std::vector<std::string>{"tree-0.json.gz", "tree-1.json.gz", "tree-2.json.gz"}));
  EXPECT_EQ(args.value("-wtd"), "d");
  EXPECT_NE(usageErrorOf(annotateParser(), {"-wtd", "d", "-ifo"}).find("needs at least one value"), std::string::npos);
}

TEST(ArgParser, CurfilBooleansTakeAValue) {
  const ParsedArgs args = annotateParser().parse({"-wtd", "d", "--useCIELab", "true"});
  EXPECT_TRUE(args.boolean("--useCIELab"));
  const ParsedArgs bad = annotateParser().parse({"-wtd", "d", "--useCIELab", "maybe"});
  EXPECT_THROW(bad.boolean("--useCIELab"), UsageError);
}

TEST(ArgParser, FlagsTakeNoValueButAcceptAnExplicitBoolean) {
  EXPECT_TRUE(annotateParser().parse({"-wtd", "d", "-v"}).flag("--verbose"));
  EXPECT_FALSE(annotateParser().parse({"-wtd", "d", "--verbose=false"}).flag("--verbose"));
  EXPECT_NE(usageErrorOf(annotateParser(), {"-wtd", "d", "--verbose=perhaps"}).find("not true or false"),
            std::string::npos);
}

TEST(ArgParser, TheLastOfARepeatedOptionWins) {
  EXPECT_EQ(annotateParser().parse({"-wtd", "a", "-wtd", "b"}).value("-wtd"), "b");
}

TEST(ArgParser, PositionalsAreAssignedInOrder) {
  ArgParser parser("hf predict", "evaluate a forest");
  parser.positional("START", "first depth").positional("MAX", "last depth").positionalList("TREE", "forest files");
  const ParsedArgs args = parser.parse({"15", "16", "t0.json.gz", "t1.json.gz"});
  EXPECT_EQ(args.positional("START"), "15");
  EXPECT_EQ(args.positional("MAX"), "16");
  EXPECT_EQ(args.positionals("TREE"), (std::vector<std::string>{"t0.json.gz", "t1.json.gz"}));
  try {
    parser.parse({"15", "16"});
    FAIL();
  } catch (const UsageError& error) {
    EXPECT_NE(std::string(error.what()).find("missing TREE"), std::string::npos) << error.what();
  }
}

TEST(ArgParser, TooManyPositionalsIsAnError) {
  ArgParser parser("hf info", "about a source");
  parser.positional("SOURCE", "the source");
  const std::string message = usageErrorOf(parser, {"a", "b"});
  EXPECT_NE(message.find("unexpected argument 'b'"), std::string::npos) << message;
  EXPECT_NE(message.find("hf info SOURCE"), std::string::npos) << message;
}

TEST(ArgParser, DoubleDashEndsTheOptions) {
  ArgParser parser("hf info", "about a source");
  parser.positional("SOURCE", "the source").flag({"--json"}, "json");
  const ParsedArgs args = parser.parse({"--", "--json"});
  EXPECT_EQ(args.positional("SOURCE"), "--json");
  EXPECT_FALSE(args.flag("--json"));
}

TEST(ArgParser, HelpWinsOverOtherMistakes) {
  EXPECT_TRUE(annotateParser().parse({"--no-such-flag", "-h"}).helpRequested());
  EXPECT_TRUE(annotateParser().parse({"--help"}).helpRequested());
}

TEST(ArgParser, HelpListsEveryNameDefaultAndTheUsage) {
  const std::string help = annotateParser().help();
  EXPECT_NE(help.find("Usage: hf annotate --write-training-data DIR [options]"), std::string::npos) << help;
  EXPECT_NE(help.find("-ms, --model-size M"), std::string::npos) << help;
  EXPECT_NE(help.find("(default: 256)"), std::string::npos) << help;
  EXPECT_NE(help.find("-ifo, --input-forest TREE..."), std::string::npos) << help;
  EXPECT_NE(help.find("-h, --help"), std::string::npos) << help;
}

TEST(ArgParser, DeclaringANameTwiceIsABugCaughtAtOnce) {
  ArgParser parser("hf x", "x");
  parser.flag({"--json"}, "json");
  EXPECT_THROW(parser.flag({"--json"}, "again"), std::logic_error);
  EXPECT_THROW(parser.flag({"--help"}, "reserved"), std::logic_error);
  EXPECT_THROW(parser.flag({"json"}, "no dash"), std::logic_error);
}

TEST(ArgParser, AskingForAnUndeclaredOptionIsABug) {
  const ParsedArgs args = annotateParser().parse({"-wtd", "d"});
  EXPECT_THROW(args.given("--nothing"), std::logic_error);
}

TEST(ClosestMatch, FindsTyposButNotStrangers) {
  const std::vector<std::string> verbs{"info", "convert", "fuse", "train"};
  EXPECT_EQ(closestMatch("inf", verbs), "info");
  EXPECT_EQ(closestMatch("conver", verbs), "convert");
  EXPECT_EQ(closestMatch("detect", verbs), "");
}

}  // namespace
}  // namespace hf::cli
