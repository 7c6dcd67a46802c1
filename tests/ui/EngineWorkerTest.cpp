// The engine worker and its controller: commands go to the worker thread, snapshots come
// back; a busy display skips frames while every frame is processed and written; engine errors arrive
// as a signal with their kind and message; free-view renders come back for their request.
#include <QSignalSpy>
#include <QtTest>

#include "UiTestSupport.h"
#include "hf/io/DatasetReader.h"
#include "ui/engine/EngineController.h"
#include "ui/engine/EngineWorker.h"
#include "ui/engine/PlaybackClock.h"

using namespace hf;
using namespace hf::ui;

namespace {

OpenRequest tinyPreset(int frames) {
  OpenRequest request;
  request.location = QStringLiteral("synth:tiny");
  request.presetFrames = frames;
  request.groundTruthPoses = true;
  request.device = QStringLiteral("cpu");
  return request;
}

}  // namespace

class EngineWorkerTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { registerEngineTypes(); }

  void playsFramesOnTheWorkerThreadAndShowsTheLast() {
    EngineController engine;
    QSignalSpy opened(&engine, &EngineController::opened);
    QSignalSpy stopped(&engine, &EngineController::playbackStopped);
    QSignalSpy snapshots(&engine, &EngineController::snapshotReady);
    engine.setSpeed(kFastestSpeed);
    engine.open(tinyPreset(6));
    engine.play(4);
    QVERIFY(test::waitForCount(stopped, 1));
    QCOMPARE(opened.count(), 1);
    const SourceInfo info = opened.front().front().value<SourceInfo>();
    QCOMPARE(info.kind, QStringLiteral("synthetic"));
    QVERIFY(info.frameCount.has_value());
    QCOMPARE(stopped.front().at(0).toLongLong(), 4);
    QCOMPARE(stopped.front().at(1).toBool(), false);
    QVERIFY(engine.current());
    QCOMPARE(engine.current()->frameIndex, 3);
    QCOMPARE(engine.stats().stepped, 4);
    QVERIFY(!engine.current()->color.empty());
    QVERIFY(engine.current()->color.sameSize(engine.current()->depth));
    QVERIFY(snapshots.count() >= 1);
    QVERIFY(engine.volume().has_value());
  }

  void aBusyDisplaySkipsFramesButTheWriterWritesEveryOne() {
    const test::TinySynthetic tiny = test::writeTinySynthetic("busy", 8, 80, 60);
    const std::filesystem::path written = std::filesystem::path(HF_TEST_TMP) / "busy" / "written";
    // The worker on this thread, with a gate the "display" never opens again.
    auto gate = std::make_shared<FrameGate>();
    EngineWorker worker(gate);
    QSignalSpy snapshots(&worker, &EngineWorker::snapshotReady);
    QSignalSpy stopped(&worker, &EngineWorker::playbackStopped);
    QSignalSpy failed(&worker, &EngineWorker::failed);
    QSignalSpy writer(&worker, &EngineWorker::writerChanged);
    OpenRequest request;
    request.location = QString::fromStdString(tiny.tum.string());
    request.boxesPath = QString::fromStdString((tiny.tum / "boxes.json").string());
    request.groundTruthPoses = true;
    request.device = QStringLiteral("cpu");
    worker.setSpeed(kFastestSpeed);
    worker.open(request);
    worker.startWriting(QString::fromStdString(written.string()));
    QVERIFY2(failed.isEmpty(), failed.isEmpty() ? "" : qPrintable(failed.front().at(1).toString()));
    worker.play(5);
    QVERIFY(test::waitForCount(stopped, 1));
    // The first frame finds the display free; frames 1-4 find it busy; stopping hands
    // over the newest skipped frame so the display ends on the last one.
    QCOMPARE(snapshots.count(), 2);
    QCOMPARE(snapshots.at(0).at(0).value<SnapshotPtr>()->frameIndex, 0);
    QCOMPARE(snapshots.at(1).at(0).value<SnapshotPtr>()->frameIndex, 4);
    const auto stats = snapshots.at(1).at(1).value<PlaybackStats>();
    QCOMPARE(stats.stepped, 5);
    QCOMPARE(stats.dropped, 4);
    // Every frame reached the disk all the same.
    worker.stopWriting();
    QVERIFY(failed.isEmpty());
    const auto status = writer.last().front().value<session::WriterStatus>();
    QVERIFY(!status.active);
    QCOMPARE(status.written, 5);
    QCOMPARE(io::DatasetReader(written).frameCount(), 5);
  }

  void seekingWhilePausedShowsTheFrameSought() {
    EngineController engine;
    QSignalSpy snapshots(&engine, &EngineController::snapshotReady);
    engine.open(tinyPreset(6));
    engine.step();
    QVERIFY(test::waitForCount(snapshots, 1));
    engine.seek(4);
    QVERIFY(test::waitForCount(snapshots, 2));
    QCOMPARE(engine.current()->frameIndex, 4);
  }

  void aFreeViewRenderComesBackForItsRequest() {
    EngineController engine;
    QSignalSpy snapshots(&engine, &EngineController::snapshotReady);
    QSignalSpy rendered(&engine, &EngineController::rendered);
    QSignalSpy stopped(&engine, &EngineController::playbackStopped);
    engine.open(tinyPreset(6));
    engine.play(3);
    QVERIFY(test::waitForCount(stopped, 1));
    Intrinsics intrinsics = engine.current()->intrinsics;
    const quint64 id = engine.render(engine.current()->worldFromCamera, intrinsics);
    QVERIFY(test::waitForCount(rendered, 1));
    QCOMPARE(rendered.front().at(1).value<quint64>(), id);
    const auto images = rendered.front().at(0).value<RenderPtr>();
    QVERIFY(images);
    QVERIFY(images->shaded.sameSize(intrinsics.width, intrinsics.height));
    QVERIFY(images->hitCount() > intrinsics.width * intrinsics.height / 4);
  }

  void openingABadFolderReportsTheEnginesErrorAndKeepsRunning() {
    EngineController engine;
    QSignalSpy failed(&engine, &EngineController::failed);
    OpenRequest request;
    request.location = QStringLiteral("/nonexistent/hf-ui-test/source");
    request.device = QStringLiteral("cpu");
    engine.open(request);
    QVERIFY(test::waitForCount(failed, 1));
    QVERIFY(failed.front().at(1).toString().contains(QStringLiteral("/nonexistent/hf-ui-test/source")));
    QVERIFY(!engine.isOpen());
    // Commands without a source are refused the same way, not crashed on.
    engine.play(1);
    QVERIFY(test::waitForCount(failed, 2));
    QCOMPARE(failed.at(1).at(0).value<ErrorKind>(), ErrorKind::BadInput);
    QVERIFY(failed.at(1).at(1).toString().contains(QStringLiteral("no source is open")));
    // And the worker still opens a good source afterwards.
    QSignalSpy opened(&engine, &EngineController::opened);
    engine.open(tinyPreset(3));
    QVERIFY(test::waitForCount(opened, 1));
  }

  void playbackWaitsTheSourcesFrameIntervalOverTheSpeed() {
    QCOMPARE(playbackIntervalMs(1.0, 1.1, 1.0), 100);
    QCOMPARE(playbackIntervalMs(1.0, 1.1, 2.0), 50);
    QCOMPARE(playbackIntervalMs(1.0, 1.1, kFastestSpeed), 0);
    QCOMPARE(playbackIntervalMs(5.0, 1.0, 1.0), 33);  // a seek back: a nominal frame
  }
};

QTEST_MAIN(EngineWorkerTest)
#include "EngineWorkerTest.moc"
