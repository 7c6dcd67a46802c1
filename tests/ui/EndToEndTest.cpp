// The window writes training data as `hf annotate` would, and its masks agree with the
// generator's exact masks (IoU >= 0.8 on every frame; 0.82-0.86 at 320x240, CPU):
//   - a scripted run with the benchmark's boxes.json, 20 frames played and written;
//   - Appendix A by hand: n, one click on the chair in the RGB view places a box fitted
//     to it (a draft), r marks it ready, 20 frames played and written.
#include <QDockWidget>
#include <QSettings>
#include <QSignalSpy>
#include <QtTest>

#include "UiTestSupport.h"
#include "hf/annotate/BoxesFile.h"
#include "hf/io/DatasetReader.h"
#include "ui/annotation/BoxDocument.h"
#include "ui/app/AnnotationController.h"
#include "ui/app/CommandLine.h"
#include "ui/app/HeadlessRun.h"
#include "ui/app/MainWindow.h"
#include "ui/engine/EngineController.h"
#include "ui/engine/PlaybackClock.h"
#include "ui/views/RgbView.h"

using namespace hf;
using namespace hf::ui;

namespace {

constexpr int kFrames = 20;
constexpr double kMinIoU = 0.8;

// Pixels labelled with the same id in both, over pixels labelled in either.
double maskIoU(const Image<std::uint16_t>& a, const Image<std::uint16_t>& b) {
  std::int64_t both = 0, either = 0;
  for (std::int64_t i = 0; i < a.pixelCount(); ++i) {
    const int x = a.data()[i], y = b.data()[i];
    both += x != 0 && x == y;
    either += x != 0 || y != 0;
  }
  return either == 0 ? 1.0 : double(both) / double(either);
}

// Pixels labelled `a` in the first and `b` in the second, over pixels labelled so in either.
double objectIoU(const Image<std::uint16_t>& first, int a, const Image<std::uint16_t>& second, int b) {
  std::int64_t both = 0, either = 0;
  for (std::int64_t i = 0; i < first.pixelCount(); ++i) {
    const bool x = first.data()[i] == a, y = second.data()[i] == b;
    both += x && y;
    either += x || y;
  }
  return either == 0 ? 1.0 : double(both) / double(either);
}

}  // namespace

class EndToEndTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { registerEngineTypes(); }

  void aScriptedRunWritesFramesWhoseMasksMatchTheGenerators() {
    const test::TinySynthetic tiny = test::writeTinySynthetic("e2e", kFrames, 320, 240);
    const std::filesystem::path written = std::filesystem::path(HF_TEST_TMP) / "e2e" / "written";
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

    QSettings settings(QString::fromStdString((std::filesystem::path(HF_TEST_TMP) / "e2e" / "settings.ini").string()),
                       QSettings::IniFormat);
    EngineController engine;
    MainWindow window(engine, settings, false);
    window.show();
    QString outText, errText;
    QTextStream out(&outText), err(&errText);
    HeadlessRun run(window, engine, options, request, out, err);
    QSignalSpy finished(&run, &HeadlessRun::finished);
    run.start();
    QVERIFY(test::waitForCount(finished, 1, 600000));
    QVERIFY2(finished.front().front().toInt() == 0, qPrintable(errText));
    QVERIFY2(outText.contains(QStringLiteral("played %1 frames").arg(kFrames)), qPrintable(outText));
    QVERIFY2(outText.contains(QStringLiteral("wrote %1 frames").arg(kFrames)), qPrintable(outText));

    const io::DatasetReader mine(written), truth(tiny.dataset);
    QCOMPARE(mine.frameCount(), std::int64_t(kFrames));
    double worst = 1.0;
    for (std::int64_t i = 0; i < kFrames; ++i) {
      const io::DatasetFrame a = mine.read(i), b = truth.read(i);
      QVERIFY(!a.mask.empty());
      QVERIFY(a.mask.sameSize(b.mask));
      const double iou = maskIoU(a.mask, b.mask);
      worst = std::min(worst, iou);
      QVERIFY2(iou >= kMinIoU, qPrintable(QStringLiteral("frame %1: IoU %2").arg(i).arg(iou)));
    }
    qInfo("worst mask IoU over %d frames: %.3f", kFrames, worst);
  }

  void oneClickAndRMakeABoxWhoseFramesMatchTheGenerators() {
    const test::TinySynthetic tiny = test::writeTinySynthetic("click", kFrames + 1, 320, 240);
    const std::filesystem::path written = std::filesystem::path(HF_TEST_TMP) / "click" / "written";
    QSettings settings(QString::fromStdString((std::filesystem::path(HF_TEST_TMP) / "click" / "settings.ini").string()),
                       QSettings::IniFormat);
    EngineController engine;
    MainWindow window(engine, settings, false);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QSignalSpy snapshots(&engine, &EngineController::snapshotReady);
    QSignalSpy failed(&engine, &EngineController::failed);
    OpenRequest request;
    request.location = QString::fromStdString(tiny.tum.string());
    request.groundTruthPoses = true;
    request.device = QStringLiteral("cpu");
    engine.setSpeed(kFastestSpeed);
    engine.open(request);
    engine.step();
    QVERIFY(test::waitForCount(snapshots, 1));

    // The dining chair (box 1 of the benchmark): click the middle of it in the RGB view,
    // as a person would: the pixel whose surface point is nearest the chair's vertical axis.
    const annotate::WorldBox chair = annotate::readBoxesFile(tiny.tum / "boxes.json").front();
    const auto& frame = *engine.current();
    const Eigen::Vector2f axis = chair.worldFromObject.translation().head<2>();
    float u = -1, v = -1, best = 1e9f;
    for (int y = 0; y < frame.depth.height(); ++y)
      for (int x = 0; x < frame.depth.width(); ++x) {
        const float z = frame.depth(x, y);
        if (!(z > 0)) continue;
        float cx = 0, cy = 0;
        frame.intrinsics.backProject(float(x), float(y), z, cx, cy);
        const Eigen::Vector3f p = frame.worldFromCamera * Eigen::Vector3f(cx, cy, z);
        const float off = (p.head<2>() - axis).norm();
        if (p.z() > 0.1f && off < best) best = off, u = float(x), v = float(y);
      }
    QVERIFY(best < 0.05f);
    RgbView* rgb = window.docks().rgb;
    const QPoint click = rgb->imageToWidget().map(QPointF(u, v)).toPoint();

    QSignalSpy placed(&engine, &EngineController::placementFound);
    QTest::keyClick(&window, Qt::Key_N);  // new object: the next click places a box
    QTest::mouseClick(rgb, Qt::LeftButton, Qt::NoModifier, click);
    QVERIFY2(test::waitForCount(placed, 1, 60000), failed.isEmpty() ? "" : qPrintable(failed.front().at(1).toString()));
    BoxDocument* document = window.annotation()->document();
    QCOMPARE(int(document->boxes().size()), 1);
    QVERIFY(!document->boxes().front().ready);  // a draft until r

    // The draft is fitted to the chair: its footprint, height and place, from one click.
    const annotate::WorldBox& draft = document->boxes().front().box;
    QVERIFY2((draft.size - chair.size).cwiseAbs().maxCoeff() < 0.05f,
             qPrintable(QStringLiteral("fitted size %1 %2 %3").arg(draft.size.x()).arg(draft.size.y()).arg(draft.size.z())));
    QVERIFY((draft.worldFromObject.translation() - chair.worldFromObject.translation()).norm() < 0.05f);

    QSignalSpy applied(&engine, &EngineController::editApplied);
    QTest::keyClick(&window, Qt::Key_R);  // object ready
    QVERIFY(test::waitForCount(applied, 1));
    QVERIFY(document->boxes().front().ready);
    QCOMPARE(int(engine.current()->boxes.size()), 1);
    const int myId = engine.current()->boxes.front().id;

    QSignalSpy stopped(&engine, &EngineController::playbackStopped);
    QSignalSpy writer(&engine, &EngineController::writerChanged);
    engine.startWriting(QString::fromStdString(written.string()));
    engine.play(kFrames);
    QVERIFY(test::waitForCount(stopped, 1, 600000));
    engine.stopWriting();
    QVERIFY(test::waitForCount(writer, 2));
    QVERIFY(failed.isEmpty());
    QCOMPARE(writer.last().front().value<session::WriterStatus>().written, std::int64_t(kFrames));

    // Frames 1..20 of the source were written as 0..19.
    const io::DatasetReader mine(written), truth(tiny.dataset);
    QCOMPARE(mine.frameCount(), std::int64_t(kFrames));
    double worst = 1.0;
    for (std::int64_t i = 0; i < kFrames; ++i) {
      const io::DatasetFrame a = mine.read(i), b = truth.read(i + 1);
      const double iou = objectIoU(a.mask, myId, b.mask, chair.id);
      worst = std::min(worst, iou);
      QVERIFY2(iou >= kMinIoU, qPrintable(QStringLiteral("frame %1: IoU %2").arg(i + 1).arg(iou)));
    }
    qInfo("worst mask IoU of the clicked chair over %d frames: %.3f", kFrames, worst);
  }
};

QTEST_MAIN(EndToEndTest)
#include "EndToEndTest.moc"
