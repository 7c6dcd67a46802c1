// The Train page running real training: a tiny synthetic dataset trained from the Train
// action on the page's worker thread, with progress that arrives and never goes back, a
// chart of every level, a summary and forestReady(); Cancel mid-run leaves no forest;
// and the GUI thread answers a 10 ms timer within 100 ms throughout.

#include <QAction>
#include <QElapsedTimer>
#include <QTimer>
#include <QTreeWidget>
#include <QtTest>
#include <filesystem>

#include "UiTestSupport.h"
#include "ui/app/Resources.h"
#include "ui/train/TrainPage.h"
#include "ui/train/TrainingChart.h"
#include "ui/train/TrainingForm.h"

using namespace hf;
using namespace hf::ui;
namespace fs = std::filesystem;

namespace {

constexpr int kResponsiveMs = 100;

// The worst gap between ticks of a 10 ms timer on the GUI thread while it is alive.
class GapMeter : public QObject {
 public:
  GapMeter() {
    timer_.setInterval(10);
    connect(&timer_, &QTimer::timeout, this, [this] {
      if (!clock_.isValid()) {
        clock_.start();
        return;
      }
      const qint64 gap = clock_.restart();
      if (gap > 50 && qEnvironmentVariableIsSet("HF_TRACE_GAPS")) qInfo() << "gap" << gap << "ms";
      worst_ = std::max(worst_, gap);
    });
    timer_.start();
  }
  qint64 worstMs() const { return worst_; }

 private:
  QTimer timer_;
  QElapsedTimer clock_;
  qint64 worst_ = 0;
};

int treeFiles(const fs::path& folder) {
  int n = 0;
  if (!fs::exists(folder)) return 0;
  for (const auto& e : fs::directory_iterator(folder))
    n += e.path().filename().string().rfind("tree-", 0) == 0 ? 1 : 0;
  return n;
}

bool stagingLeft(const fs::path& folder) {
  for (const auto& e : fs::directory_iterator(folder.parent_path()))
    if (e.path().filename().string().find(".staging") != std::string::npos) return true;
  return false;
}

// The page's first paint (a form of two dozen rows, the chart) is the window's own work,
// done before training starts; what is measured is the GUI thread while training runs.
void showAndSettle(QWidget& page) {
  page.show();
  QVERIFY(QTest::qWaitForWindowExposed(&page));
  QTest::qWait(50);
}

void setForm(TrainPage& page, const std::vector<std::pair<const char*, const char*>>& values) {
  for (const auto& [name, value] : values) QVERIFY2(page.form()->enterText(name, value).isEmpty(), name);
}

}  // namespace

class TrainRunTest : public QObject {
  Q_OBJECT

  test::TinySynthetic data_;

 private slots:
  void initTestCase() {
    initResources();
    data_ = test::writeTinySynthetic("train-run", 12, 160, 120);
    QVERIFY(fs::exists(data_.dataset));
  }

  void trainsFromTheTrainActionWithLiveProgressAndASummary() {
    const fs::path out = test::freshTempDir("train-run-out") / "forest";
    TrainPage page;
    page.resize(1200, 800);
    showAndSettle(page);
    QVERIFY(!page.trainAction()->isEnabled());  // no dataset yet
    page.setSuggestedDataset(QString::fromStdString(data_.dataset.string()));
    QCOMPARE(page.dataset(), QString::fromStdString(data_.dataset.string()));
    page.setOutputFolder(QString::fromStdString(out.string()));
    QVERIFY(page.setDevice("cpu"));
    QVERIFY(page.applyPreset("fast"));
    // Small, yet a few seconds long, so the timer is watched over many levels.
    setForm(page, {{"trees", "2"}, {"maxDepth", "8"}, {"featureCount", "300"}, {"numThresholds", "10"},
                   {"samplesPerImage", "1500"}, {"minSampleCount", "5"}});
    QVERIFY(page.trainAction()->isEnabled());

    QSignalSpy ready(&page, &TrainPage::forestReady);
    QSignalSpy stopped(&page, &TrainPage::trainingStopped);
    std::vector<session::TrainingProgress> reports;
    connect(&page, &TrainPage::progressed, this, [&](const session::TrainingProgress& p) { reports.push_back(p); });
    GapMeter gaps;
    page.trainAction()->trigger();
    QVERIFY(page.running());
    QVERIFY(!page.trainAction()->isEnabled());
    QVERIFY(page.cancelAction()->isEnabled());
    QVERIFY(test::waitForCount(stopped, 1, 300000));
    QCOMPARE(ready.count(), 1);
    QCOMPARE(stopped.first().first().toBool(), true);
    QCOMPARE(ready.first().first().toString(), QString::fromStdString(out.string()));
    qInfo() << "trained in" << page.summaryText() << "worst GUI gap" << gaps.worstMs() << "ms over"
            << reports.size() << "reports";
    QVERIFY2(gaps.worstMs() < kResponsiveMs, qPrintable(QString::number(gaps.worstMs())));

    QCOMPARE(treeFiles(out), 2);
    QVERIFY(!stagingLeft(out));
    // Progress arrived, never went back, saw both trees and ended at 1.
    QVERIFY(reports.size() >= 4);
    for (std::size_t i = 1; i < reports.size(); ++i) {
      QVERIFY(reports[i].fraction >= reports[i - 1].fraction);
      QVERIFY(reports[i].elapsedSeconds >= reports[i - 1].elapsedSeconds);
    }
    QCOMPARE(reports.back().fraction, 1.0);
    QCOMPARE(reports.back().stage, std::string("done"));
    // One chart point per level split, in tree order, levels from the root.
    const std::vector<LevelRecord>& levels = page.levels();
    QVERIFY(!levels.empty());
    QCOMPARE(levels.front().tree, 1);
    QCOMPARE(levels.front().level, 1);
    QCOMPARE(levels.back().tree, 2);
    for (const LevelRecord& l : levels) {
      QVERIFY(l.seconds >= 0.0);  // every level ended
      QVERIFY(l.nodesOpen >= 1);
      QVERIFY(l.level >= 1 && l.level <= 8);
    }
    QCOMPARE(page.chart()->nodePoints(), int(levels.size()));
    QCOMPARE(page.chart()->secondPoints(), int(levels.size()));
    QVERIFY(page.summaryText().contains("Trained 2 trees"));
    // The stage times, from the trainer's own timers, end with writing the forest.
    auto* stages = page.findChild<QTreeWidget*>("stages");
    QVERIFY(stages && stages->topLevelItemCount() >= 3);
    QCOMPARE(stages->topLevelItem(stages->topLevelItemCount() - 1)->text(0), QStringLiteral("writing"));
    QVERIFY(!stages->findItems("image loading", Qt::MatchExactly).isEmpty());
    QVERIFY(page.trainAction()->isEnabled());  // ready for the next run
    QVERIFY(!page.running());
  }

  void cancelMidRunLeavesNoForestAndTheWindowResponsive() {
    const fs::path out = test::freshTempDir("train-cancel-out") / "forest";
    TrainPage page;
    showAndSettle(page);
    page.setDataset(QString::fromStdString(data_.dataset.string()));
    page.setOutputFolder(QString::fromStdString(out.string()));
    QVERIFY(page.setDevice("cpu"));
    QVERIFY(page.applyPreset("fast"));
    // Big enough to run for a while on a CPU.
    setForm(page, {{"trees", "5"}, {"maxDepth", "15"}, {"featureCount", "2000"}, {"samplesPerImage", "3000"},
                   {"minSampleCount", "5"}});
    QSignalSpy progressed(&page, &TrainPage::progressed);
    if (qEnvironmentVariableIsSet("HF_TRACE_GAPS"))
      connect(&page, &TrainPage::progressed, this,
              [](const session::TrainingProgress& p) { qInfo() << p.stage.c_str() << p.elapsedSeconds; });
    QSignalSpy cancelled(&page, &TrainPage::cancelled);
    QSignalSpy ready(&page, &TrainPage::forestReady);
    GapMeter gaps;
    QElapsedTimer clock;
    QVERIFY(page.startTraining());
    // Cancel once training is inside the levels of the first tree.
    while (clock.elapsed() < 120000 && (page.levels().empty() || !page.running())) {
      if (!clock.isValid()) clock.start();
      QTest::qWait(5);
    }
    QVERIFY(!page.levels().empty());
    QElapsedTimer toStop;
    toStop.start();
    page.cancelAction()->trigger();
    QVERIFY(test::waitForCount(cancelled, 1, 120000));
    qInfo() << "stopped" << toStop.elapsed() << "ms after Cancel; worst GUI gap" << gaps.worstMs() << "ms";
    QCOMPARE(ready.count(), 0);
    QVERIFY2(gaps.worstMs() < kResponsiveMs, qPrintable(QString::number(gaps.worstMs())));
    QVERIFY(!fs::exists(out) || treeFiles(out) == 0);
    QVERIFY(!stagingLeft(out));
    QVERIFY(!page.running());
    QVERIFY(page.messageText().contains("cancelled"));
    QVERIFY(page.trainAction()->isEnabled());
  }

  void aFolderThatIsNoDatasetIsRefusedWithAMessage() {
    const fs::path empty = test::freshTempDir("train-not-a-dataset");
    TrainPage page;
    page.setDataset(QString::fromStdString(empty.string()));
    QVERIFY(page.dataset().isEmpty());
    QVERIFY(page.messageText().contains("not a dataset"));
    QVERIFY(!page.trainAction()->isEnabled());
    // A folder of datasets is one.
    page.setDataset(QString::fromStdString(data_.dataset.parent_path().string()));
    QCOMPARE(page.dataset(), QString::fromStdString(data_.dataset.parent_path().string()));
  }
};

QTEST_MAIN(TrainRunTest)
#include "TrainRunTest.moc"
