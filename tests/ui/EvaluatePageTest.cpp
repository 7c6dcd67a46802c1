// The Evaluate page on the tiny synthetic preset's dataset with a forest trained here:
// its AP, confusion matrix, chart and histogram are the engine's evaluation; Export writes
// the bytes `hf predict` writes (report.json's measured seconds_per_frame aside); the run
// happens off the GUI thread (a timer keeps firing), can be cancelled, and an engine error
// is shown, not thrown.

#include <QApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QTimer>
#include <fstream>
#include <sstream>

#include "UiTestSupport.h"
#include "hf/forest/ForestFile.h"
#include "hf/forest/Trainer.h"
#include "hf/session/EvaluationJob.h"
#include "ui/evaluate/ConfusionTable.h"
#include "ui/evaluate/EvaluatePage.h"
#include "ui/evaluate/EvaluationSummaryTable.h"
#include "ui/evaluate/OrientationHistogram.h"
#include "ui/evaluate/PrecisionRecallChart.h"

using namespace hf;
using namespace hf::ui;

namespace {

forest::TrainingParameters tinyParameters() {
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

std::string readBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string withoutTiming(const std::string& json) {
  std::istringstream in(json);
  std::string line, kept;
  while (std::getline(in, line))
    if (line.find("seconds_per_frame") == std::string::npos) kept += line + "\n";
  return kept;
}

const char* const kFiles[] = {"performance.data", "precision_recall.data", "confusion_matrix.data",
                              "precision_recall.png"};

}  // namespace

class EvaluatePageTest : public QObject {
  Q_OBJECT

 private:
  std::filesystem::path dataset_, forest_, root_;

  void fill(EvaluatePage& page, int start, int max) {
    page.setDataset(QString::fromStdString(dataset_.string()));
    page.setForest(QString::fromStdString(forest_.string()));
    page.setDepthRange(start, max);
    page.setDevice(QStringLiteral("cpu"));
  }

  session::EvaluationOutcome engineOutcome(int start, int max) {
    session::EvaluationJobSettings s;
    s.testFolder = dataset_.string();
    s.trees = {forest_.string()};
    s.options.startDepth = start;
    s.options.maxDepth = max;
    s.device = Device::cpu();
    return session::EvaluationJob(s).run();
  }

  EvaluationResultPtr runToEnd(EvaluatePage& page, int* longestGapMs = nullptr) {
    QSignalSpy finished(&page, &EvaluatePage::finished);
    QSignalSpy failed(&page, &EvaluatePage::failed);
    // The GUI thread's responsiveness: the longest wait between 10 ms timer ticks.
    QElapsedTimer sinceTick;
    qint64 longest = 0;
    QTimer tick;
    tick.setInterval(10);
    connect(&tick, &QTimer::timeout, [&] {
      longest = std::max(longest, sinceTick.restart());
    });
    page.run();
    sinceTick.start();
    tick.start();
    [&] { QVERIFY(page.isRunning()); }();
    test::waitForCount(finished, 1);
    tick.stop();
    if (longestGapMs) *longestGapMs = int(longest);
    if (!failed.isEmpty()) qWarning() << "failed:" << failed.first().at(1).toString();
    return finished.isEmpty() ? nullptr : finished.first().at(0).value<EvaluationResultPtr>();
  }

 private slots:
  void initTestCase() {
    const test::TinySynthetic tiny = test::writeTinySynthetic("evaluate", 3, 160, 120);
    dataset_ = tiny.dataset;
    root_ = dataset_.parent_path().parent_path().parent_path();
    forest_ = root_ / "forest";
    forest::writeForest(forest_, forest::trainForest(dataset_, tinyParameters(), Device::cpu()));
  }

  void resultWidgetsShowTheEnginesEvaluation() {
    EvaluatePage page;
    page.resize(1280, 800);
    page.show();
    fill(page, 5, 6);
    int longestGap = 0;
    const EvaluationResultPtr result = runToEnd(page, &longestGap);
    QVERIFY(result);
    QCOMPARE(page.result(), result);
    QVERIFY2(longestGap < 100, qPrintable(QStringLiteral("the GUI thread stalled %1 ms").arg(longestGap)));

    const session::EvaluationOutcome expected = engineOutcome(5, 6);
    QCOMPARE(result->outcome.depths.size(), expected.depths.size());
    QCOMPARE(page.summaryTable()->rowCount(), 2);
    QCOMPARE(page.chart()->seriesCount(), 2);
    for (int i = 0; i < 2; ++i) {
      const eval::DepthEvaluation& e = expected.depths[std::size_t(i)];
      QVERIFY(e.objects > 0);
      QCOMPARE(page.summaryTable()->value(i, EvaluationSummaryTable::Depth), double(e.depth));
      QCOMPARE(page.summaryTable()->value(i, EvaluationSummaryTable::AveragePrecision), e.curve.averagePrecision);
      QCOMPARE(page.summaryTable()->value(i, EvaluationSummaryTable::ClassAware), e.averagePrecisionClassAware);
      QCOMPARE(page.summaryTable()->value(i, EvaluationSummaryTable::ClassAgnostic),
               e.averagePrecisionClassAgnostic);
      QCOMPARE(page.summaryTable()->value(i, EvaluationSummaryTable::Accuracy), e.confusion.accuracy());
      QCOMPARE(page.chart()->pointCount(i), int(e.curve.points.size()));
    }
    // The deepest depth is shown: its confusion matrix cell by cell, its orientation errors.
    const eval::DepthEvaluation& deepest = expected.depths.back();
    const int classes = std::max(deepest.confusion.classCount(), 2);
    QCOMPARE(page.confusionTable()->rowCount(), classes - 1);
    for (int t = 1; t < classes; ++t)
      for (int p = 0; p < classes; ++p) QCOMPARE(page.confusionTable()->shownCount(t, p), deepest.confusion.count(t, p));
    const std::vector<long>& bins = page.histogram()->counts();
    QCOMPARE(long(std::accumulate(bins.begin(), bins.end(), 0L)), deepest.orientation.count());

    if (const char* shot = std::getenv("HF_EVALUATE_SCREENSHOT")) {
      QTest::qWait(200);
      QVERIFY(page.grab().save(QString::fromLocal8Bit(shot)));
    }
  }

  void exportWritesTheFilesHfPredictWrites() {
    EvaluatePage page;
    fill(page, 5, 6);
    QVERIFY(!page.exportTo(QString::fromStdString((root_ / "nothing").string())));  // no result yet
    QVERIFY(runToEnd(page));
    const std::filesystem::path exported = root_ / "export";
    std::filesystem::remove_all(exported);
    QSignalSpy done(&page, &EvaluatePage::exported);
    QVERIFY(page.exportTo(QString::fromStdString(exported.string())));
    QCOMPARE(done.count(), 1);

    // The engine's writer on its own evaluation: every byte but the measured time.
    const std::filesystem::path engine = root_ / "engine";
    std::filesystem::remove_all(engine);
    session::writeEvaluationFiles(engine, engineOutcome(5, 6));
    for (const char* name : kFiles) QVERIFY2(readBytes(exported / name) == readBytes(engine / name), name);
    QCOMPARE(withoutTiming(readBytes(exported / "report.json")), withoutTiming(readBytes(engine / "report.json")));

    // hf predict itself, the built CLI beside this test's build folder.
    const QString hf = QCoreApplication::applicationDirPath() + "/../../app/hf/hf";
    if (!QFile::exists(hf)) QSKIP("the hf program is not built; the engine comparison above passed");
    const std::filesystem::path cli = root_ / "cli";
    std::filesystem::remove_all(cli);
    QProcess predict;
    predict.start(hf, {"predict", "5", "6", QString::fromStdString(dataset_.string()),
                       QString::fromStdString(cli.string()), QString::fromStdString(forest_.string()), "--device",
                       "cpu"});
    QVERIFY(predict.waitForFinished(300000));
    QVERIFY2(predict.exitCode() == 0, predict.readAllStandardError().constData());
    for (const char* name : kFiles) QVERIFY2(readBytes(exported / name) == readBytes(cli / name), name);
    QCOMPARE(withoutTiming(readBytes(exported / "report.json")), withoutTiming(readBytes(cli / "report.json")));
  }

  void cancelStopsTheRunAndKeepsThePreviousResult() {
    EvaluatePage page;
    fill(page, 1, 6);
    QSignalSpy cancelled(&page, &EvaluatePage::cancelled);
    QSignalSpy finished(&page, &EvaluatePage::finished);
    QSignalSpy progressed(&page, &EvaluatePage::progressed);
    connect(&page, &EvaluatePage::progressed, &page, [&page](double fraction) {
      if (fraction > 0.0) page.cancel();
    });
    page.run();
    QVERIFY(test::waitForCount(cancelled, 1));
    QVERIFY(!page.isRunning());
    QCOMPARE(finished.count(), 0);
    QVERIFY(!page.result());
    QVERIFY(progressed.count() >= 1);
    const double last = progressed.last().at(0).toDouble();
    QVERIFY2(last < 0.5, "cancelled long before the end");
    QVERIFY(page.statusText().contains("Cancelled"));
    // A new run after a cancel runs to its end.
    page.disconnect(&page);
    page.setDepthRange(6, 6);
    QVERIFY(runToEnd(page));
  }

  void engineErrorsAreShownNotThrown() {
    EvaluatePage page;
    fill(page, 5, 40);  // the trees are 6 deep
    QSignalSpy failed(&page, &EvaluatePage::failed);
    page.run();
    QVERIFY(test::waitForCount(failed, 1));
    QVERIFY(!page.isRunning());
    QCOMPARE(failed.first().at(0).value<ErrorKind>(), ErrorKind::BadInput);
    QVERIFY2(page.statusText().contains(failed.first().at(1).toString()), qPrintable(page.statusText()));

    page.setForest(QString::fromStdString((root_ / "no-forest").string()));
    page.setDepthRange(5, 5);
    page.run();
    QVERIFY(test::waitForCount(failed, 2));
    QVERIFY(page.statusText().contains("no-forest"));
  }

  void histogramBinsCountEveryError() {
    eval::OrientationErrors errors;
    for (double degrees : {0.0, 5.0, 10.0, 10.5, 95.0, 180.0}) errors.add(degrees * M_PI / 180.0);
    const std::vector<long> bins = orientationHistogram(errors, 10.0);
    QCOMPARE(bins.size(), std::size_t(18));
    QCOMPARE(bins[0], 3L);   // 0, 5, 10
    QCOMPARE(bins[1], 1L);   // 10.5
    QCOMPARE(bins[9], 1L);   // 95
    QCOMPARE(bins[17], 1L);  // 180
    QCOMPARE(long(std::accumulate(bins.begin(), bins.end(), 0L)), 6L);
  }
};

QTEST_MAIN(EvaluatePageTest)
#include "EvaluatePageTest.moc"
