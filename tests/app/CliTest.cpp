#include "Cli.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ArgParser.h"
#include "TestSupport.h"
#include "hf/Config.h"
#include "hf/core/Error.h"

namespace hf::cli {
namespace {

struct HfRun {
  int code = -1;
  std::string out, err;
};

HfRun hf(const std::vector<std::string>& args) {
  std::ostringstream out, err;
  HfRun run;
  run.code = runCli(args, out, err, false);
  run.out = out.str();
  run.err = err.str();
  return run;
}

int lines(const std::string& text) { return int(std::count(text.begin(), text.end(), '\n')); }

TEST(Cli, VersionNamesTheBackendsOfThisBuild) {
  const HfRun run = hf({"--version"});
  EXPECT_EQ(run.code, kExitOk);
  EXPECT_EQ(run.out.rfind("hf " HF_VERSION, 0), 0u) << run.out;
  EXPECT_NE(run.out.find(HF_HAVE_OPENNI2 ? "OpenNI2 yes" : "OpenNI2 no"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find(HF_HAVE_CUDA ? "CUDA yes" : "CUDA no"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find(HF_HAVE_JPEG ? "JPEG yes" : "JPEG no"), std::string::npos) << run.out;
}

TEST(Cli, HelpListsEveryVerb) {
  const HfRun run = hf({"--help"});
  EXPECT_EQ(run.code, kExitOk);
  EXPECT_NE(run.out.find("  info "), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("  convert "), std::string::npos) << run.out;
}

TEST(Cli, VerbHelpGoesToStdoutAndSucceeds) {
  const HfRun run = hf({"convert", "--help"});
  EXPECT_EQ(run.code, kExitOk);
  EXPECT_NE(run.out.find("Usage: hf convert SOURCE DATASET"), std::string::npos) << run.out;
  EXPECT_TRUE(run.err.empty());
}

TEST(Cli, NoVerbIsAUsageError) {
  const HfRun run = hf({});
  EXPECT_EQ(run.code, kExitUsage);
  EXPECT_NE(run.err.find("Usage: hf"), std::string::npos);
}

TEST(Cli, UnknownVerbSuggestsTheClosest) {
  const HfRun run = hf({"covnert", "a", "b"});
  EXPECT_EQ(run.code, kExitUsage);
  EXPECT_NE(run.err.find("did you mean convert?"), std::string::npos) << run.err;
  EXPECT_EQ(lines(run.err), 1) << run.err;
}

TEST(Cli, UnknownFlagOfAVerbIsAOneLineUsageError) {
  const HfRun run = hf({"info", "x", "--jsn"});
  EXPECT_EQ(run.code, kExitUsage);
  EXPECT_EQ(run.err.rfind("hf info: unknown option '--jsn' (did you mean --json?); valid options: --json", 0), 0u)
      << run.err;
  EXPECT_EQ(lines(run.err), 1) << run.err;
}

TEST(Cli, DeviceIsParsedBeforeOrAfterTheVerb) {
  EXPECT_EQ(hf({"--device", "cpu", "info", "/nonexistent"}).code, kExitFailure);  // got as far as the source
  EXPECT_EQ(hf({"info", "--device=cpu", "/nonexistent"}).code, kExitFailure);
  const HfRun bad = hf({"--device", "gpu", "info", "/nonexistent"});
  EXPECT_EQ(bad.code, kExitUsage);
  EXPECT_NE(bad.err.find("'gpu' is not a device"), std::string::npos) << bad.err;
}

TEST(Cli, AskingForCudaWithoutItIsARuntimeErrorFromTheEngine) {
  if (cudaDeviceCount() > 0) GTEST_SKIP() << "a CUDA GPU is present";
  const HfRun run = hf({"info", "--device", "cuda", "/nonexistent"});
  EXPECT_EQ(run.code, kExitFailure);
  EXPECT_EQ(lines(run.err), 1) << run.err;
  EXPECT_NE(run.err.find("cuda"), std::string::npos) << run.err;
}

TEST(Cli, ParseDeviceOptionRejectsMalformedNames) {
  EXPECT_TRUE(parseDeviceOption("cpu").isCpu());
  EXPECT_THROW(parseDeviceOption("cuda:"), UsageError);
  EXPECT_THROW(parseDeviceOption("cuda:x"), UsageError);
  EXPECT_THROW(parseDeviceOption("CPU"), UsageError);
}

TEST(Cli, ANonexistentSourceFailsWithOneLineNamingIt) {
  const HfRun run = hf({"info", "/nonexistent/source"});
  EXPECT_EQ(run.code, kExitFailure);
  EXPECT_EQ(lines(run.err), 1) << run.err;
  EXPECT_EQ(run.err.rfind("hf info: ", 0), 0u) << run.err;
  EXPECT_NE(run.err.find("/nonexistent/source"), std::string::npos) << run.err;
}

TEST(Cli, NoLiveSensorIsAOneLineError) {
  const HfRun run = hf({"info", "openni"});
  if (run.code == kExitOk) GTEST_SKIP() << "a live OpenNI2 device is connected";
  EXPECT_EQ(run.code, kExitFailure);
  EXPECT_EQ(lines(run.err), 1) << run.err;
  EXPECT_NE(run.err.find(HF_HAVE_OPENNI2 ? "no OpenNI2 device found" : "without OpenNI2"), std::string::npos)
      << run.err;
}

// A models folder with one of the preset's files (a unit cube as OBJ): the summary says
// how many models came from files, a warning names the missing ones, and a build that
// cannot read them refuses --models instead of rendering procedural stand-ins under the
// folder's name.
TEST(Cli, SynthSaysHowManyModelsCameFromFiles) {
  const std::filesystem::path dir = test::freshTempDir("cli-synth-models");
  const std::filesystem::path mesh = dir / "models/chair1_office_OfficeChairBlack/meshes/OfficeChairBlack.obj";
  std::filesystem::create_directories(mesh.parent_path());
  std::ofstream(mesh) << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                         "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\n"
                         "f 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";
  const HfRun run = hf({"synth", "--preset", "chairs-test", "--frames", "1", "--width", "64", "--height", "48",
                        "--models", (dir / "models").string(), "--out", (dir / "out").string()});
  if (HF_HAVE_ASSIMP) {
    EXPECT_EQ(run.code, kExitOk) << run.err;
    EXPECT_NE(run.out.find("models from " + (dir / "models").string() + ": 1 of "), std::string::npos) << run.out;
    // The other eleven files are named, so that a partial copy is seen at once.
    EXPECT_NE(run.err.find("lacks 11 of the preset's model files"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("chair2_dining_WoodenChair/meshes/WoodenChair.obj"), std::string::npos) << run.err;
    EXPECT_EQ(run.err.find("OfficeChairBlack.obj"), std::string::npos) << run.err;
  } else {
    EXPECT_EQ(run.code, kExitUsage);
    EXPECT_NE(run.err.find("cannot read mesh files"), std::string::npos) << run.err;
  }
  const HfRun procedural = hf({"synth", "--preset", "chairs-test", "--frames", "1", "--width", "64", "--height",
                               "48", "--procedural", "--out", (dir / "out-procedural").string()});
  EXPECT_EQ(procedural.code, kExitOk) << procedural.err;
  EXPECT_NE(procedural.out.find("(procedural models)"), std::string::npos) << procedural.out;
}

TEST(Cli, InfoOfTheOniRecording) {
  if (!HF_HAVE_OPENNI2) GTEST_SKIP() << "built without OpenNI2";
  HF_REQUIRE_SHARED_DATA(oni, "oni/bin/data/test.oni");
  const HfRun run = hf({"info", oni.string()});
  ASSERT_EQ(run.code, kExitOk) << run.err;
  EXPECT_NE(run.out.find("frames        12\n"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("resolution    640x480\n"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("ground truth  no\n"), std::string::npos) << run.out;
}

TEST(Cli, ConvertKeepsEveryKthFrameUpToN) {
  if (!HF_HAVE_OPENNI2) GTEST_SKIP() << "built without OpenNI2";
  HF_REQUIRE_SHARED_DATA(oni, "oni/bin/data/test.oni");
  const std::string dataset = (test::freshTempDir("every") / "dataset").string();
  const HfRun run = hf({"convert", oni.string(), dataset, "--every", "2", "--frames", "4"});
  ASSERT_EQ(run.code, kExitOk) << run.err;
  EXPECT_NE(run.out.find("wrote 4 frames"), std::string::npos) << run.out;
  EXPECT_NE(run.err.find("convert: 100%"), std::string::npos) << "plain progress lines: " << run.err;

  const HfRun info = hf({"info", "--json", dataset});
  ASSERT_EQ(info.code, kExitOk) << info.err;
  EXPECT_NE(info.out.find("\"kind\":\"dataset\""), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("\"frames\":4,"), std::string::npos) << info.out;

  // A second convert into the same folder appends only when asked.
  EXPECT_EQ(hf({"convert", oni.string(), dataset, "--frames", "1"}).code, kExitFailure);
  ASSERT_EQ(hf({"convert", oni.string(), dataset, "--frames", "1", "--append"}).code, kExitOk);
  EXPECT_NE(hf({"info", "--json", dataset}).out.find("\"frames\":5,"), std::string::npos);
}

TEST(Cli, ConvertOfALiveSourceNeedsAFrameCount) {
  // Whether a source is live is known only once it is open: without a sensor this is the
  // missing-device error, with one the missing --frames usage error; one line either way.
  const HfRun run = hf({"convert", "openni", (test::freshTempDir("live") / "d").string()});
  EXPECT_NE(run.code, kExitOk);
  EXPECT_EQ(lines(run.err), 1) << run.err;
}

}  // namespace
}  // namespace hf::cli
