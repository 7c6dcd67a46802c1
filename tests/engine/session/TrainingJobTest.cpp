// TrainingJob: the trees trainForest makes, written whole; structured progress whose
// tree and level numbers follow the training and whose fraction never goes back; and a
// cancelled or failed run that leaves no output and no staging folder.

#include <gtest/gtest.h>

#include <algorithm>
#include <thread>

#include "../forest/ForestTestData.h"
#include "TestSupport.h"
#include "hf/forest/ForestFile.h"
#include "hf/forest/Trainer.h"
#include "hf/io/AtomicFile.h"
#include "hf/session/TrainingJob.h"

namespace hf::session {
namespace {

forest::TrainingParameters jobParameters() {
  forest::TrainingParameters p;
  p.trees = 2;
  p.featureCount = 20;
  p.numThresholds = 6;
  p.samplesPerImage = 300;
  p.maxDepth = 7;
  p.minSampleCount = 10;
  p.boxRadius = 8;
  p.trainAllDepths = true;
  p.randomSeed = 11;
  return p;
}

struct JobFolders {
  std::filesystem::path root, dataset, output;
};

JobFolders folders() {
  JobFolders f;
  f.root = test::freshTempDir("job");
  f.dataset = f.root / "dataset";
  test::writeToySet(f.dataset, {.frames = 4});
  f.output = f.root / "trees";
  return f;
}

TrainingJobSettings settingsOf(const JobFolders& f) {
  TrainingJobSettings s;
  s.trainingFolder = f.dataset;
  s.outputFolder = f.output;
  s.parameters = jobParameters();
  s.device = Device::cpu();
  return s;
}

std::vector<std::string> entries(const std::filesystem::path& folder) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(folder)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(TrainingJob, WritesTheForestThatTrainForestTrains) {
  const JobFolders f = folders();
  TrainingJob job(settingsOf(f));
  const TrainingSummary summary = job.run();
  const std::vector<forest::Tree> expected = forest::trainForest(f.dataset, jobParameters(), Device::cpu());
  EXPECT_EQ(forest::readForest({f.output}), expected);
  EXPECT_EQ(entries(f.root), (std::vector<std::string>{"dataset", "trees"})) << "no staging folder left";
  ASSERT_EQ(summary.trees, 2);
  EXPECT_EQ(summary.nodes, expected[0].nodeCount() + expected[1].nodeCount());
  EXPECT_EQ(summary.depth, std::max(expected[0].depth(), expected[1].depth()));
  EXPECT_EQ(summary.classCount, 3);
  ASSERT_EQ(summary.files.size(), 2u);
  EXPECT_EQ(summary.files[1], f.output / "tree-1.json.gz");
  EXPECT_EQ(summary.fileBytes,
            std::filesystem::file_size(summary.files[0]) + std::filesystem::file_size(summary.files[1]));
  EXPECT_GT(summary.seconds, 0.0);
  const auto has = [&](const std::string& stage) {
    return std::any_of(summary.stages.begin(), summary.stages.end(),
                       [&](const StageTiming& s) { return s.name == stage; });
  };
  EXPECT_TRUE(has("histograms"));
  EXPECT_TRUE(has("writing"));
  EXPECT_EQ(job.timings().stages().size(), summary.stages.size());
  EXPECT_THROW(job.run(), Error) << "a job runs once";
}

TEST(TrainingJob, ProgressIsMonotonicAndItsTreeAndLevelNumbersAreRight) {
  const JobFolders f = folders();
  TrainingJob job(settingsOf(f));
  std::vector<TrainingProgress> seen;
  std::vector<std::string> texts;
  job.onProgress([&](const TrainingProgress& p) { seen.push_back(p); });
  job.onProgressText([&](const ProgressReport& r) { texts.push_back(r.stage); });
  job.run();
  const std::vector<forest::Tree> trees = forest::readForest({f.output});
  ASSERT_GE(seen.size(), 8u);
  std::vector<int> levelsOf(3, 0);  // tree (from 1) → its last level
  for (std::size_t i = 0; i < seen.size(); ++i) {
    const TrainingProgress& p = seen[i];
    EXPECT_GE(p.fraction, 0.0);
    EXPECT_LE(p.fraction, 1.0);
    EXPECT_EQ(p.trees, 2);
    EXPECT_EQ(p.maxDepth, 7);
    if (i > 0) {
      EXPECT_GE(p.fraction, seen[i - 1].fraction) << i;
      EXPECT_GE(p.tree, seen[i - 1].tree) << i;
      EXPECT_GE(p.elapsedSeconds, seen[i - 1].elapsedSeconds) << i;
    }
    ASSERT_GE(p.tree, 1);
    ASSERT_LE(p.tree, 2);
    if (p.level == 0) continue;
    EXPECT_EQ(p.level, levelsOf[std::size_t(p.tree)] + 1) << "tree " << p.tree;
    levelsOf[std::size_t(p.tree)] = p.level;
    EXPECT_EQ(p.stage, "tree " + std::to_string(p.tree) + "/2 / level " + std::to_string(p.level));
    EXPECT_GE(p.nodesOpen, 1);
    EXPECT_GT(p.samples, 0);
    if (p.level == 1) {
      EXPECT_EQ(p.nodesOpen, 1);
    }
  }
  EXPECT_EQ(levelsOf[1], trees[0].depth() - 1);
  EXPECT_EQ(levelsOf[2], trees[1].depth() - 1);
  EXPECT_EQ(seen.back().stage, "done");
  EXPECT_EQ(seen.back().fraction, 1.0);
  EXPECT_EQ(seen.back().etaSeconds, 0.0);
  EXPECT_EQ(seen[seen.size() - 2].stage, "writing");
  EXPECT_NE(std::find(texts.begin(), texts.end(), "tree 2/2 / level 3"), texts.end()) << "the text progress";
}

TEST(TrainingJob, CancelMidRunLeavesNoOutputAndNoStagingFolder) {
  const JobFolders f = folders();
  TrainingJob job(settingsOf(f));
  int levelsAfterCancel = 0;
  bool cancelled = false;
  job.onProgress([&](const TrainingProgress& p) {
    if (cancelled && p.level > 0) ++levelsAfterCancel;
    if (p.tree == 2 && p.level == 2) {
      job.cancel();
      cancelled = true;
    }
  });
  try {
    job.run();
    FAIL() << "the job was not cancelled";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Cancelled) << e.what();
  }
  EXPECT_TRUE(cancelled);
  EXPECT_EQ(levelsAfterCancel, 0) << "the job stops at the level after the cancel";
  EXPECT_EQ(entries(f.root), std::vector<std::string>{"dataset"});
}

TEST(TrainingJob, ACancelledOrFailedRunLeavesAnExistingForestUntouched) {
  const JobFolders f = folders();
  std::filesystem::create_directories(f.output);
  io::writeFileAtomic(f.output / "tree-0.json.gz", std::string_view("an old tree"));
  io::writeFileAtomic(f.output / "tree-7.json.gz", std::string_view("another"));
  // Cancelled from another thread, before the run starts.
  TrainingJob cancelled(settingsOf(f));
  std::thread([&] { cancelled.cancel(); }).join();
  EXPECT_THROW(cancelled.run(), Cancelled);
  // Failed: the parameters are refused.
  TrainingJobSettings bad = settingsOf(f);
  bad.parameters.numThresholds = 0;
  TrainingJob failed(bad);
  try {
    failed.run();
    FAIL() << "bad parameters were taken";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    EXPECT_NE(std::string(e.what()).find("numThresholds"), std::string::npos) << e.what();
  }
  EXPECT_EQ(entries(f.root), (std::vector<std::string>{"dataset", "trees"}));
  EXPECT_EQ(entries(f.output), (std::vector<std::string>{"tree-0.json.gz", "tree-7.json.gz"}));
  const auto text = io::readFileBytes(f.output / "tree-0.json.gz");
  EXPECT_EQ(std::string(text.begin(), text.end()), "an old tree");
  // A finished run replaces that forest, its stale tree included.
  TrainingJob(settingsOf(f)).run();
  EXPECT_EQ(entries(f.output), (std::vector<std::string>{"tree-0.json.gz", "tree-1.json.gz"}));
}

}  // namespace
}  // namespace hf::session
