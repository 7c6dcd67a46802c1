// The window from training to detection, headless (issue: "open the tiny synthetic
// preset, train from the Train button's action with a small form, switch to Detect, and
// a detection appears within 10 cm of the ground-truth object in at least 8 of 10
// frames"): the tiny preset is written with the generator's exact annotations, the
// Train page trains on it from its action, its forestReady hands the forest to Detect,
// and the Detect mode detects in 10 frames of the same sequence; the ground truth is
// the dataset's frame JSON (T_camera_object and box size). A second run does the whole
// card in one window: it annotates the video itself, and trains and detects on that.
#include <QDockWidget>
#include <QSettings>
#include <QSignalSpy>
#include <QTextStream>
#include <QtTest>

#include "UiTestSupport.h"
#include "hf/detect/Evaluation.h"
#include "hf/io/DatasetReader.h"
#include "ui/app/CommandLine.h"
#include "ui/app/HeadlessRun.h"
#include "ui/app/MainWindow.h"
#include "ui/app/Modes.h"
#include "ui/detect/DetectMode.h"
#include "ui/detect/DetectPanel.h"
#include "ui/detect/DetectionController.h"
#include "ui/engine/EngineController.h"
#include "ui/train/TrainPage.h"
#include "ui/train/TrainingForm.h"

using namespace hf;
using namespace hf::ui;

namespace {

constexpr int kFrames = 10;
constexpr double kMaxDistance = 0.10;  // metres

// The engine's tiny end-to-end form (tests/engine/detect/EndToEndTest.cpp).
forest::TrainingParameters smallForm() {
  forest::TrainingParameters p;
  p.trees = 2;
  p.maxTrainingSamples = 50;
  p.featureCount = 60;
  p.numThresholds = 10;
  p.samplesPerImage = 1500;
  p.maxDepth = 10;
  p.minSampleCount = 20;
  p.boxRadius = 20;
  p.regionSize = 3;
  p.percentageUsageOfDispersion = 50;
  p.trainAllDepths = true;
  p.randomSeed = 7;
  return p;
}

}  // namespace

class DetectEndToEndTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { registerEngineTypes(); }

  void aForestTrainedFromTheTrainPageDetectsTheObjectInTheDetectMode() {
    const test::TinySynthetic tiny = test::writeTinySynthetic("detect-e2e", kFrames, 160, 120);
    const std::filesystem::path root = tiny.dataset.parent_path();  // both sequences
    QSettings settings(QString::fromStdString((std::filesystem::path(HF_TEST_TMP) / "detect-e2e" / "s.ini").string()),
                       QSettings::IniFormat);
    EngineController engine;
    MainWindow window(engine, settings, false);
    window.show();
    window.trainPage()->setDataset(QString::fromStdString(root.string()));
    trainThenDetect(window, tiny, std::filesystem::path(HF_TEST_TMP) / "detect-e2e" / "forest");
  }

  // The whole design card in one window: the Annotate mode writes training data (the
  // benchmark's boxes, ground-truth poses), the written folder goes to the Train page by
  // itself, the forest trained there to Detect.
  void aWindowDetectsWithAForestTrainedOnDataItAnnotatedItself() {
    const test::TinySynthetic tiny = test::writeTinySynthetic("own-data-e2e", kFrames, 160, 120);
    const std::filesystem::path written = std::filesystem::path(HF_TEST_TMP) / "own-data-e2e" / "written";
    QSettings settings(
        QString::fromStdString((std::filesystem::path(HF_TEST_TMP) / "own-data-e2e" / "s.ini").string()),
        QSettings::IniFormat);
    EngineController engine;
    MainWindow window(engine, settings, false);
    window.show();
    CommandLineOptions options;
    options.open = QString::fromStdString(tiny.tum.string());
    options.boxes = QString::fromStdString((tiny.tum / "boxes.json").string());
    options.play = kFrames;
    options.writeTrainingData = QString::fromStdString(written.string());
    options.groundTruthPoses = true;
    OpenRequest request;
    request.location = options.open;
    request.boxesPath = options.boxes;
    request.groundTruthPoses = true;
    request.device = QStringLiteral("cpu");
    QString outText, errText;
    QTextStream out(&outText), err(&errText);
    HeadlessRun run(window, engine, options, request, out, err);
    QSignalSpy finished(&run, &HeadlessRun::finished);
    run.start();
    QVERIFY(test::waitForCount(finished, 1, 600000));
    QVERIFY2(finished.front().front().toInt() == 0, qPrintable(errText));
    QCOMPARE(io::DatasetReader(written).frameCount(), std::int64_t(kFrames));
    QCOMPARE(std::filesystem::path(window.trainPage()->dataset().toStdString()).lexically_normal(),
             written.lexically_normal());
    trainThenDetect(window, tiny, std::filesystem::path(HF_TEST_TMP) / "own-data-e2e" / "forest");
  }

 private:
  // Trains from the Train page's action on the dataset it holds, then detects in the
  // generator's frames of `tiny` in the Detect mode; 8 of 10 frames need a detection
  // within 10 cm of the object.
  void trainThenDetect(MainWindow& window, const test::TinySynthetic& tiny, const std::filesystem::path& forestFolder) {
    window.modes()->setMode(Mode::Train);
    TrainPage* train = window.trainPage();
    QVERIFY(window.docks().byName("train")->isVisible());
    train->setOutputFolder(QString::fromStdString(forestFolder.string()));
    QVERIFY(train->setDevice(QStringLiteral("cpu")));
    train->form()->setValues(smallForm());
    QSignalSpy ready(train, &TrainPage::forestReady);
    QSignalSpy stopped(train, &TrainPage::trainingStopped);
    QVERIFY2(train->trainAction()->isEnabled(), qPrintable(train->messageText()));
    train->trainAction()->trigger();
    QVERIFY2(test::waitForCount(stopped, 1, 300000), "training did not finish in 5 minutes");
    QVERIFY2(ready.count() == 1, qPrintable(train->messageText()));

    // Detect: the forest came over; the docks are the Detect mode's.
    window.modes()->setMode(Mode::Detect);
    DetectMode* detect = window.detectMode();
    QVERIFY(window.docks().byName("hough")->isVisible());
    QVERIFY(!window.docks().byName("train")->isVisible());
    QCOMPARE(detect->panel()->forest(), ready.first().at(0).toString());
    detect->panel()->setSource(QString::fromStdString(tiny.dataset.string()));
    detect->panel()->setDevice(QStringLiteral("cpu"));
    DetectionController* detection = detect->controller();
    QSignalSpy frames(detection, &DetectionController::frameReady);
    QSignalSpy played(detection, &DetectionController::playbackStopped);
    QSignalSpy failed(detection, &DetectionController::failed);
    detect->panel()->openNow();
    detection->setSpeed(0.0);
    detection->play(kFrames);
    QVERIFY(test::waitForCount(played, 1, 300000));
    QVERIFY2(failed.isEmpty(), failed.isEmpty() ? "" : qPrintable(failed.first().at(1).toString()));

    // Every frame the display got is compared; the display may skip frames, so step the
    // rest one at a time (the worker never drops one it is asked to show).
    std::map<std::int64_t, DetectionFramePtr> byIndex;
    for (const QList<QVariant>& args : frames) {
      const DetectionFramePtr f = args.at(0).value<DetectionFramePtr>();
      byIndex[f->snapshot.frameIndex] = f;
    }
    for (std::int64_t i = 0; i < kFrames; ++i) {
      if (byIndex.count(i)) continue;
      QSignalSpy one(detection, &DetectionController::frameReady);
      detection->seek(i);
      QVERIFY(test::waitForCount(one, 1));
      byIndex[i] = one.last().at(0).value<DetectionFramePtr>();
    }

    const io::DatasetReader reader(tiny.dataset);
    QCOMPARE(reader.frameCount(), std::int64_t(kFrames));
    int hits = 0;
    QStringList lines;
    for (std::int64_t i = 0; i < kFrames; ++i) {
      const io::DatasetFrame truth = reader.read(i);
      const DetectionFramePtr& seen = byIndex.at(i);
      QCOMPARE(seen->snapshot.frameIndex, i);
      bool hit = false;
      double nearest = 1e9;
      for (const io::ObjectAnnotation& object : truth.objects) {
        const Eigen::Vector3f centre = detect::groundTruthOf(object).centre;
        for (const detect::Detection& d : seen->snapshot.found.detections) {
          const double distance = (d.centre - centre).norm();
          nearest = std::min(nearest, distance);
          hit = hit || distance < kMaxDistance;
        }
      }
      hits += hit;
      lines << QStringLiteral("frame %1: nearest %2 m").arg(i).arg(nearest, 0, 'f', 3);
    }
    qInfo().noquote() << lines.join("; ");
    QVERIFY2(hits >= 8, qPrintable(QStringLiteral("%1 of %2 frames with a detection within 10 cm: %3")
                                       .arg(hits)
                                       .arg(kFrames)
                                       .arg(lines.join("; "))));
    QCOMPARE(detection->info()->treeUploads, 1);
  }
};

QTEST_MAIN(DetectEndToEndTest)
#include "DetectEndToEndTest.moc"
