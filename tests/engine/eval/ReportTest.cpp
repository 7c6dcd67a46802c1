#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "TestSupport.h"
#include "hf/eval/PrecisionRecallPlot.h"
#include "hf/eval/Raster.h"
#include "hf/eval/Report.h"
#include "hf/io/AtomicFile.h"
#include "hf/io/Json.h"
#include "hf/io/Png.h"

namespace hf::eval {
namespace {

DepthEvaluation sample(int depth) {
  DepthEvaluation r;
  r.depth = depth;
  r.curve.points = {{0.0, 1.0, 0.001, 10, 9990}, {0.002, 0.998, 0.012, 9, 741}, {0.004, 0.001, 1.0, 1, 0}};
  r.curve.averagePrecision = 0.59824;
  r.confusion.add(1, 1);
  r.confusion.add(1, 1);
  r.confusion.add(1, 1);
  r.confusion.add(2, 1);
  r.orientation.add(63.34 * std::numbers::pi / 180.0);
  r.frames = 2;
  r.objects = 4;
  return r;
}

TEST(Report, PerformanceDataInTheThesisFormat) {
  const std::string text = formatPerformanceData({sample(15), sample(16)});
  EXPECT_EQ(text,
            "# Avg_Precision Avg_Accuracy Avg_Orientation_Error(Degrees)\n"
            "15 0.5982 0.7500 63.34\n"
            "16 0.5982 0.7500 63.34\n");
}

TEST(Report, PrecisionRecallDataInTheThesisFormat) {
  const std::string text = formatPrecisionRecallData({sample(15)});
  EXPECT_EQ(text, "# Recall Precision\n15 1.000 0.001\n15 0.998 0.012\n15 0.001 1.000\n");
}

TEST(Report, ConfusionMatrixRowsPerDepthAndTrueClass) {
  const std::string text = formatConfusionMatrixData({sample(15)});
  EXPECT_EQ(text,
            "# Depth True_Class Predicted_0 Predicted_1 Predicted_2\n"
            "15 1 0 3 0\n"
            "15 2 0 1 0\n");
}

TEST(Report, EmptyResultsAreZerosNotNaN) {
  DepthEvaluation empty;
  empty.depth = 3;
  EXPECT_EQ(formatPerformanceData({empty}),
            "# Avg_Precision Avg_Accuracy Avg_Orientation_Error(Degrees)\n3 0.0000 0.0000 0.00\n");
  const std::string json = formatReportJson({empty}, {});
  EXPECT_EQ(json.find("nan"), std::string::npos);
  io::JsonDocument::parse(json, "report.json");  // valid JSON
}

TEST(Report, WritesAllFilesAndAReadablePlot) {
  const std::filesystem::path dir = test::freshTempDir("stats") / "nested";
  ReportContext context;
  context.testFolder = "/data/test";
  context.trees = {"tree-0.json.gz"};
  writeEvaluationFiles(dir, {sample(15)}, context);
  for (const char* name : {"performance.data", "precision_recall.data", "confusion_matrix.data", "report.json",
                           "precision_recall.png"})
    EXPECT_TRUE(std::filesystem::exists(dir / name)) << name;
  const io::JsonDocument doc = io::JsonDocument::readFile(dir / "report.json");
  const io::JsonValue depth = doc.root().field("depths").at(0);
  EXPECT_EQ(depth.field("depth").int32(), 15);
  EXPECT_NEAR(depth.field("classification_accuracy").number(), 0.75, 1e-12);
  EXPECT_EQ(depth.field("precision_recall").size(), 3u);
  const Image<Rgb8> plot = io::readPngRgb(dir / "precision_recall.png");
  EXPECT_EQ(plot.width(), 640);
  EXPECT_EQ(plot.height(), 480);
}

// One object of class 1, guessed right but as class 2: any class may take it
// class-agnostically (AP 1), none class-aware (AP 0); the curve follows `classAware`.
TEST(Report, PrecisionRecallIsSetBothWaysAndTheCurveFollowsClassAwareness) {
  GroundTruthObject object;
  object.classId = 1;
  object.centre = {0.0f, 0.0f, 2.0f};
  const std::vector<FrameCandidates> frames{{{object}, {ScoredPrediction{2, {0.05f, 0.0f, 2.0f}, 0.5f}}}};
  MatchOptions match;
  match.radius = 0.3f;
  DepthEvaluation r;
  setPrecisionRecall(r, frames, match, true);
  EXPECT_DOUBLE_EQ(r.averagePrecisionClassAgnostic, 1.0);
  EXPECT_DOUBLE_EQ(r.averagePrecisionClassAware, 0.0);
  EXPECT_TRUE(r.classAware);
  EXPECT_DOUBLE_EQ(r.curve.averagePrecision, 0.0);
  setPrecisionRecall(r, frames, match, false);
  EXPECT_FALSE(r.classAware);
  EXPECT_DOUBLE_EQ(r.curve.averagePrecision, 1.0);
  match.radius = 0.01f;  // the radius is the one passed
  setPrecisionRecall(r, frames, match, false);
  EXPECT_DOUBLE_EQ(r.averagePrecisionClassAgnostic, 0.0);
}

TEST(Report, SummaryFieldsAreTheReportJsonOnes) {
  io::JsonWriter w;
  w.beginObject();
  writeEvaluationSummary(w, sample(15));
  w.endObject();
  const io::JsonDocument doc = io::JsonDocument::parse(w.text(), "summary");
  const io::JsonValue root = doc.root();
  root.requireOnlyKeys({"frames", "objects", "class_aware", "average_precision", "average_precision_class_agnostic",
                        "average_precision_class_aware", "classification_accuracy", "orientation_error_deg",
                        "orientation_error_median_deg", "orientation_error_p90_deg", "orientation_within_30deg",
                        "orientation_objects", "detections", "detections_correct"});
  EXPECT_EQ(root.field("objects").int32(), 4);
  EXPECT_NEAR(root.field("average_precision").number(), 0.59824, 1e-9);
  EXPECT_NEAR(root.field("orientation_error_deg").number(), 63.34, 1e-9);
  EXPECT_NEAR(root.field("orientation_error_median_deg").number(), 63.34, 1e-9);  // one object
  EXPECT_EQ(root.field("orientation_within_30deg").number(), 0.0);
}

TEST(Raster, PlotDrawsTheCurveInColour) {
  DepthEvaluation r;
  r.depth = 15;
  r.curve.points = {{0.0, 1.0, 0.5}, {0.1, 0.5, 0.5}};
  const Image<Rgb8> plot = renderPrecisionRecallPlot({r});
  // The curve is a horizontal line at precision 0.5 from recall 0.5 to 1, in the first colour.
  int coloured = 0;
  const int y = 30 + (480 - 45 - 30) / 2;
  for (int x = 0; x < plot.width(); ++x)
    for (int dy = -1; dy <= 1; ++dy)
      if (plot(x, y + dy) == Rgb8{31, 119, 180}) ++coloured;
  EXPECT_GT(coloured, 200);
}

TEST(Raster, LinesAreClippedAndTextIsDrawn) {
  Image<Rgb8> image(20, 10, Rgb8{0, 0, 0});
  drawLine(image, -1e9f, 5.0f, 1e9f, 5.0f, Rgb8{255, 0, 0});
  for (int x = 0; x < 20; ++x) EXPECT_EQ(image(x, 5), (Rgb8{255, 0, 0}));
  EXPECT_EQ(image(0, 4), (Rgb8{0, 0, 0}));
  drawLine(image, 100, 100, 200, 200, Rgb8{0, 255, 0});  // entirely outside: nothing
  drawText(image, 0, 0, "1", Rgb8{0, 0, 255});
  EXPECT_EQ(image(2, 0), (Rgb8{0, 0, 255}));  // top of the "1"
  EXPECT_EQ(image(0, 0), (Rgb8{0, 0, 0}));
  EXPECT_EQ(textWidth("AB"), 12);
}

}  // namespace
}  // namespace hf::eval
