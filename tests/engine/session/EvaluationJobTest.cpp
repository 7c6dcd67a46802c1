// EvaluationJob: what detect::evaluateForest finds, with the facts report.json names;
// hf predict's files written from it; progress per frame of every depth; cancellation.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "TestSupport.h"
#include "TinyWorld.h"
#include "hf/core/Error.h"
#include "hf/session/EvaluationJob.h"

namespace hf::session {
namespace {

forest::TrainingParameters worldParameters() {
  forest::TrainingParameters p;
  p.trees = 2;
  p.featureCount = 30;
  p.numThresholds = 8;
  p.samplesPerImage = 600;
  p.maxDepth = 6;
  p.minSampleCount = 20;
  p.boxRadius = 20;
  p.trainAllDepths = true;
  return p;
}

const test::TinyWorld& world() {
  static const test::TinyWorld w = test::makeTinyWorld("evaluation-job-world", 2, worldParameters());
  return w;
}

EvaluationJobSettings settings(int start, int max) {
  EvaluationJobSettings s;
  s.testFolder = world().dataset.string();
  s.trees = {world().forest.string()};
  s.options.startDepth = start;
  s.options.maxDepth = max;
  s.device = Device::cpu();
  return s;
}

std::string readBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// report.json without its measured seconds_per_frame lines.
std::string withoutTiming(const std::string& json) {
  std::istringstream in(json);
  std::string line, kept;
  while (std::getline(in, line))
    if (line.find("seconds_per_frame") == std::string::npos) kept += line + "\n";
  return kept;
}

TEST(EvaluationJob, FindsWhatEvaluateForestFinds) {
  EvaluationJob job(settings(5, 6));
  const EvaluationOutcome outcome = job.run();
  const EvaluationJobSettings s = settings(5, 6);
  const auto expected = detect::evaluateForest(world().trees, world().dataset, s.options, Device::cpu());
  ASSERT_EQ(outcome.depths.size(), 2u);
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const eval::DepthEvaluation& a = outcome.depths[i];
    const eval::DepthEvaluation& b = expected[i];
    EXPECT_EQ(a.depth, b.depth);
    EXPECT_EQ(a.frames, b.frames);
    EXPECT_EQ(a.objects, b.objects);
    EXPECT_GT(a.objects, 0);
    EXPECT_DOUBLE_EQ(a.curve.averagePrecision, b.curve.averagePrecision);
    EXPECT_DOUBLE_EQ(a.averagePrecisionClassAware, b.averagePrecisionClassAware);
    EXPECT_DOUBLE_EQ(a.averagePrecisionClassAgnostic, b.averagePrecisionClassAgnostic);
    EXPECT_EQ(a.confusion.counts(), b.confusion.counts());
    EXPECT_EQ(a.curve.points.size(), b.curve.points.size());
    EXPECT_DOUBLE_EQ(a.orientation.meanDegrees(), b.orientation.meanDegrees());
  }
  EXPECT_EQ(outcome.report.testFolder, world().dataset.string());
  EXPECT_EQ(outcome.report.trees, std::vector<std::string>{world().forest.string()});
  EXPECT_EQ(outcome.report.device, Device::cpu().describe());
  EXPECT_EQ(outcome.report.stride, 1);
  EXPECT_GT(outcome.seconds, 0.0);
}

TEST(EvaluationJob, WritesHfPredictsFilesTheSameAsTheReportWriter) {
  EvaluationJob job(settings(6, 6));
  const EvaluationOutcome outcome = job.run();
  const std::filesystem::path root = test::freshTempDir("evaluation-job-files");
  writeEvaluationFiles(root / "job", outcome);
  const EvaluationJobSettings s = settings(6, 6);
  eval::ReportContext context;
  context.testFolder = s.testFolder;
  context.trees = s.trees;
  context.device = Device::cpu().describe();
  context.stride = 1;
  eval::writeEvaluationFiles(root / "direct",
                             detect::evaluateForest(world().trees, world().dataset, s.options, Device::cpu()), context);
  for (const char* name : {"performance.data", "precision_recall.data", "confusion_matrix.data",
                           "precision_recall.png"}) {
    ASSERT_TRUE(std::filesystem::exists(root / "job" / name)) << name;
    EXPECT_EQ(readBytes(root / "job" / name), readBytes(root / "direct" / name)) << name;
  }
  EXPECT_EQ(withoutTiming(readBytes(root / "job" / "report.json")),
            withoutTiming(readBytes(root / "direct" / "report.json")));
}

TEST(EvaluationJob, ReportsEveryFrameOfEveryDepthInOrder) {
  EvaluationJob job(settings(4, 6));
  std::vector<EvaluationProgress> reports;
  job.onProgress([&](const EvaluationProgress& p) { reports.push_back(p); });
  const EvaluationOutcome outcome = job.run();
  const std::int64_t frames = outcome.depths.front().frames;
  ASSERT_GE(reports.size(), std::size_t(3 * frames));
  for (std::size_t i = 1; i < reports.size(); ++i) {
    EXPECT_GE(reports[i].fraction, reports[i - 1].fraction);
    EXPECT_GE(reports[i].depth, reports[i - 1].depth);
  }
  for (const EvaluationProgress& p : reports) {
    EXPECT_EQ(p.frames, frames);
    EXPECT_GE(p.frame, 0);
    EXPECT_LE(p.frame, frames);
    EXPECT_GE(p.depth, 4);
    EXPECT_LE(p.depth, 6);
  }
  // Each depth's last frame is reported (the first report of a depth k+1 may read as k's end).
  for (int depth = 4; depth <= 5; ++depth)
    EXPECT_TRUE(std::any_of(reports.begin(), reports.end(), [&](const EvaluationProgress& p) {
      return (p.depth == depth && p.frame == frames) || (p.depth == depth + 1 && p.frame == 0);
    })) << depth;
  EXPECT_DOUBLE_EQ(reports.back().fraction, 1.0);
  EXPECT_EQ(reports.back().depth, 6);
  EXPECT_EQ(reports.back().frame, frames);
}

TEST(EvaluationJob, CancelledBeforeOrDuringRunThrowsCancelled) {
  EvaluationJob before(settings(5, 6));
  before.cancel();
  EXPECT_THROW(before.run(), Cancelled);

  EvaluationJob during(settings(5, 6));
  double cancelledAt = -1.0, last = -1.0;
  during.onProgress([&](const EvaluationProgress& p) {
    last = p.fraction;
    if (p.frame >= 1 && cancelledAt < 0.0) {
      cancelledAt = p.fraction;
      during.cancel();
    }
  });
  EXPECT_THROW(during.run(), Cancelled);
  ASSERT_GE(cancelledAt, 0.0);
  EXPECT_EQ(last, cancelledAt) << "no frame is evaluated after the cancel";
  EXPECT_LT(last, 0.5);
}

TEST(EvaluationJob, RefusesDepthsTheTreesDoNotHave) {
  EvaluationJob job(settings(6, 40));
  EXPECT_THROW(job.run(), Error);
}

TEST(EvaluationJob, DepthSummaryIsHfPredictsLine) {
  eval::DepthEvaluation r;
  r.depth = 15;
  r.frames = 4;
  r.objects = 8;
  r.secondsPerFrame = 0.0125;
  EXPECT_EQ(formatDepthSummary(r),
            "depth 15: AP 0.0000 (class-agnostic 0.0000, class-aware 0.0000), accuracy 0.0000, orientation error "
            "0.00 deg (median 0.0), 8 objects in 4 frames, 12.5 ms/frame\n");
}

}  // namespace
}  // namespace hf::session
