// The review panel on the tiny synthetic benchmark (ground-truth poses, CPU): each
// annotated frame gets the engine's agreement and a mark on the timeline, the threshold
// flags frames, written frames are scrubbed from the dataset folder with their mask,
// and a re-write puts the edited box into frames written before the edit, with progress
// and cancel. A screenshot of the panel goes to HF_TEST_TMP/window-review.png.
#include <QComboBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QVBoxLayout>
#include <QtTest>

#include "UiTestSupport.h"
#include "hf/io/DatasetReader.h"
#include "ui/annotation/BoxDocument.h"
#include "ui/engine/EngineController.h"
#include "ui/review/RefinePanel.h"
#include "ui/review/ReviewPanel.h"
#include "ui/views/ImageCanvas.h"
#include "ui/views/Timeline.h"

using namespace hf;
using namespace hf::ui;

namespace {

constexpr int kFrames = 6;

struct Fixture {
  test::TinySynthetic tiny;
  std::filesystem::path written;
  EngineController engine;
  BoxDocument document;
  QWidget window;
  Timeline* timeline = new Timeline;
  ReviewPanel* panel = nullptr;

  explicit Fixture(const std::string& name, int width = 160, int height = 120)
      : tiny(test::writeTinySynthetic(name, kFrames, width, height)) {
    written = std::filesystem::path(HF_TEST_TMP) / name / "written";
    panel = new ReviewPanel(engine, timeline, document);
    auto* layout = new QVBoxLayout(&window);
    layout->addWidget(panel, 1);
    layout->addWidget(timeline);
    window.resize(560, 860);
    window.show();
  }

  // Opens the benchmark with its boxes, writes every frame, stepping one at a time so
  // the panel sees each of them.
  bool writeAll() {
    QSignalSpy opened(&engine, &EngineController::opened);
    QSignalSpy snapshots(&engine, &EngineController::snapshotReady);
    QSignalSpy writer(&engine, &EngineController::writerChanged);
    OpenRequest request;
    request.location = QString::fromStdString(tiny.tum.string());
    request.boxesPath = QString::fromStdString((tiny.tum / "boxes.json").string());
    request.groundTruthPoses = true;
    request.device = QStringLiteral("cpu");
    engine.open(request);
    if (!test::waitForCount(opened, 1)) return false;
    timeline->setFrameCount(kFrames);
    engine.startWriting(QString::fromStdString(written.string()));
    for (int i = 0; i < kFrames; ++i) {
      engine.step();
      if (!test::waitForCount(snapshots, i + 1)) return false;
    }
    const int before = writer.count();
    engine.stopWriting();
    if (!test::waitForCount(writer, before + 1)) return false;
    // The panel asks the session which source frames were written; wait for that answer.
    QSignalSpy listed(&engine, &EngineController::writtenFramesListed);
    engine.listWrittenFrames();
    return test::waitForCount(listed, 1);
  }
};

}  // namespace

class ReviewPanelTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { registerEngineTypes(); }

  void everyAnnotatedFrameGetsAnAgreementAndATimelineMark() {
    Fixture f("agreement");
    QSignalSpy failed(&f.engine, &EngineController::failed);
    QVERIFY(f.writeAll());
    QVERIFY2(failed.isEmpty(), failed.isEmpty() ? "" : qPrintable(failed.front().at(1).toString()));
    const ReviewTrack& track = f.panel->track();
    QCOMPARE(track.frames().size(), kFrames);
    QCOMPARE(track.writtenFrames().size(), kFrames);
    float lowest = 1.0f, highest = 0.0f;
    for (qint64 frame : track.frames()) {
      const std::optional<float> a = track.agreement(frame);
      QVERIFY2(a.has_value(), qPrintable(QStringLiteral("frame %1 has no agreement").arg(frame)));
      QVERIFY(*a >= 0.0f && *a <= 1.0f);
      lowest = std::min(lowest, *a);
      highest = std::max(highest, *a);
    }
    qInfo("agreement over %d frames: %.3f .. %.3f", kFrames, lowest, highest);
    // At ground-truth poses the model and the live depth agree inside the boxes.
    QVERIFY2(lowest >= 0.8f, qPrintable(QStringLiteral("lowest agreement %1").arg(lowest)));
    QCOMPARE(f.timeline->marks().size(), kFrames);
    for (const QColor& mark : f.timeline->marks()) QCOMPARE(mark, QColor(70, 170, 90));
    QVERIFY(f.panel->infoText().contains(QStringLiteral("agreement")));

    // The threshold flags the frames below it, red on the timeline, and only those.
    const float middle = 0.5f * (lowest + highest);
    f.panel->setThreshold(double(middle));
    int below = 0;
    for (qint64 frame : track.frames()) {
      const bool low = *track.agreement(frame) < middle;
      below += low;
      QCOMPARE(track.flagged(frame), low);
      QCOMPARE(f.timeline->marks().value(frame), low ? QColor(220, 50, 50) : QColor(70, 170, 90));
    }
    QCOMPARE(track.flaggedFrames().size(), below);
    QCOMPARE(f.panel->framesFor(ReviewPanel::Scope::Flagged).size(), below);
    f.panel->setThreshold(1.0);  // everything short of full agreement
    for (qint64 frame : track.frames()) QCOMPARE(track.flagged(frame), *track.agreement(frame) < 1.0f);
    f.panel->setThreshold(double(lowest) - 0.001);
    QVERIFY(track.flaggedFrames().isEmpty());
    // The marks sit in frame order along the slider.
    QVERIFY(f.timeline->markX(0) < f.timeline->markX(kFrames - 1));
  }

  void writtenFramesAreScrubbedWithTheirMask() {
    Fixture f("scrub");
    QVERIFY(f.writeAll());
    QSignalSpy shown(f.panel, &ReviewPanel::writtenShown);
    f.panel->showWritten(2);
    QVERIFY(test::waitForCount(shown, 1));
    QVERIFY(f.panel->showingWritten());
    QVERIFY2(f.panel->infoText().startsWith(QStringLiteral("written frame 2 of %1").arg(kFrames)),
             qPrintable(f.panel->infoText()));
    QVERIFY(f.panel->infoText().contains(QStringLiteral("source frame 2")));
    const QImage image = f.panel->canvas()->image();
    QCOMPARE(image.size(), QSize(160, 120));
    // The mask's pixels carry the object's colour blend: compare with the plain colour frame.
    const io::DatasetFrame frame = io::DatasetReader(f.written).read(2);
    std::int64_t masked = 0, tinted = 0;
    for (int y = 0; y < 120; ++y)
      for (int x = 0; x < 160; ++x) {
        if (frame.mask(x, y) == 0) continue;
        ++masked;
        const Rgb8 c = frame.color(x, y);
        tinted += image.pixelColor(x, y) != QColor(c.r, c.g, c.b);
      }
    QVERIFY(masked > 50);
    QVERIFY(tinted > masked * 9 / 10);
    // The slider scrubs.
    QSignalSpy scrubbed(f.panel, &ReviewPanel::writtenShown);
    f.panel->writtenSlider()->setValue(4);
    QVERIFY(test::waitForCount(scrubbed, 1));
    QVERIFY(f.panel->infoText().startsWith(QStringLiteral("written frame 4")));
  }

  void aRewritePutsTheEditedBoxIntoEarlierFramesAndCanBeCancelled() {
    Fixture f("rewrite");
    QSignalSpy failed(&f.engine, &EngineController::failed);
    QVERIFY(f.writeAll());
    const io::DatasetFrame before = io::DatasetReader(f.written).read(1);
    QVERIFY(!before.objects.empty());

    // Move box 1 by 4 cm along the world's x at the last frame: a session edit that holds from there on.
    QSignalSpy snapshots(&f.engine, &EngineController::snapshotReady);
    annotate::WorldBox moved = f.engine.current()->boxes.front();
    moved.worldFromObject.translation().x() += 0.04f;
    f.engine.setBox(moved);
    QVERIFY(test::waitForCount(snapshots, 1));
    // Frame 1 on disk still has the box it was written with.
    QVERIFY(io::DatasetReader(f.written).read(1).objects.front().cameraFromObject.isApprox(
        before.objects.front().cameraFromObject));

    // A cancel sent right behind the request stops it before its first frame.
    QSignalSpy done(f.panel, &ReviewPanel::rewriteDone);
    f.panel->scopeBox()->setCurrentIndex(2);  // all written frames
    QCOMPARE(f.panel->framesFor(ReviewPanel::Scope::AllWritten).size(), kFrames);
    QVERIFY(f.panel->rewriteButton()->isEnabled());
    QTest::mouseClick(f.panel->rewriteButton(), Qt::LeftButton);
    QVERIFY(!f.panel->rewriteButton()->isEnabled());
    f.engine.cancelRewrite();
    QVERIFY(test::waitForCount(done, 1));
    QCOMPARE(done.front().at(2).toBool(), true);
    QVERIFY(done.front().at(0).toLongLong() < kFrames);

    // Again, to the end: every written frame now has the moved box.
    QSignalSpy progress(&f.engine, &EngineController::rewriteProgress);
    QTest::mouseClick(f.panel->rewriteButton(), Qt::LeftButton);
    QVERIFY(test::waitForCount(done, 2));
    QVERIFY2(failed.isEmpty(), failed.isEmpty() ? "" : qPrintable(failed.front().at(1).toString()));
    QCOMPARE(done.at(1).at(0).toLongLong(), qint64(kFrames));
    QCOMPARE(done.at(1).at(2).toBool(), false);
    QVERIFY(progress.count() >= kFrames);
    QCOMPARE(f.panel->progressBar()->value(), kFrames);
    const io::DatasetReader reader(f.written);
    QCOMPARE(reader.frameCount(), qint64(kFrames));
    const io::DatasetFrame after = reader.read(1);
    // T_camera_object moved by the edit's 4 cm (a rigid camera change keeps the length).
    const float shift = (after.objects.front().cameraFromObject.translation() -
                         before.objects.front().cameraFromObject.translation())
                            .norm();
    QVERIFY2(std::abs(shift - 0.04f) < 0.002f, qPrintable(QStringLiteral("moved %1 m").arg(shift)));
  }

  void screenshotOfThePanel() {
    Fixture f("screenshot", 320, 240);
    QVERIFY(f.writeAll());
    f.panel->setThreshold(0.95);
    f.panel->showLive();
    f.timeline->setFrame(f.engine.current()->frameIndex);
    // A box put 5 cm off the chair, refined: the preview shows both.
    annotate::WorldBox rough = f.engine.current()->boxes.front();
    rough.worldFromObject.translation() += Eigen::Vector3f(0.05f, 0.03f, 0.0f);
    f.document.addBox(rough, true);
    QSignalSpy shown(f.panel->refine(), &RefinePanel::outcomeShown);
    f.panel->refine()->refineSelected();
    QVERIFY(test::waitForCount(shown, 1));
    QVERIFY(f.panel->refine()->outcome().has_value());
    QTest::qWait(50);
    const QString path = QStringLiteral(HF_TEST_TMP "/window-review.png");
    QVERIFY(f.window.grab().save(path));
    qInfo("screenshot %s", qPrintable(path));
  }
};

QTEST_MAIN(ReviewPanelTest)
#include "ReviewPanelTest.moc"
