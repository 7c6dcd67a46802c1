// Refine box on the tiny synthetic benchmark (ground-truth poses, CPU): a box placed off
// the chair is aligned by the engine, the panel shows fitness, RMSE and a preview before
// anything changes, accepting is one undoable edit, and a box edited meanwhile is not
// overwritten.
#include <QAction>
#include <QPushButton>
#include <QSignalSpy>
#include <QtTest>
#include <cmath>

#include "UiTestSupport.h"
#include "hf/annotate/BoxesFile.h"
#include "ui/annotation/BoxDocument.h"
#include "ui/engine/EngineController.h"
#include "ui/review/RefinePanel.h"

using namespace hf;
using namespace hf::ui;

namespace {

constexpr int kFrames = 8;

float centreDistance(const annotate::WorldBox& a, const annotate::WorldBox& b) {
  return (annotate::boxCentreWorld(a) - annotate::boxCentreWorld(b)).norm();
}

}  // namespace

class RefineBoxTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { registerEngineTypes(); }

  void aBoxOffTheChairIsRefinedShownAndAcceptedAsOneUndoableEdit() {
    const test::TinySynthetic tiny = test::writeTinySynthetic("refine", kFrames, 320, 240);
    const annotate::WorldBox truth = annotate::readBoxesFile(tiny.tum / "boxes.json").front();
    EngineController engine;
    QSignalSpy stopped(&engine, &EngineController::playbackStopped);
    QSignalSpy failed(&engine, &EngineController::failed);
    OpenRequest request;
    request.location = QString::fromStdString(tiny.tum.string());
    request.boxesPath = QString::fromStdString((tiny.tum / "boxes.json").string());
    request.groundTruthPoses = true;
    request.device = QStringLiteral("cpu");
    engine.open(request);
    engine.play(kFrames);
    QVERIFY(test::waitForCount(stopped, 1, 300000));
    QVERIFY2(failed.isEmpty(), failed.isEmpty() ? "" : qPrintable(failed.front().at(1).toString()));

    // Roughly placed: 6 cm and 4 cm off, turned by 6 degrees.
    annotate::WorldBox rough = truth;
    rough.worldFromObject.translation() += Eigen::Vector3f(0.06f, -0.04f, 0.0f);
    rough.worldFromObject.rotate(Eigen::AngleAxisf(6.0f * float(M_PI) / 180.0f, Eigen::Vector3f::UnitZ()));
    BoxDocument document;
    RefinePanel panel(engine, document);
    panel.show();
    QVERIFY(!panel.refineAction()->isEnabled());  // nothing selected
    document.addBox(rough, true);
    QVERIFY(panel.refineAction()->isEnabled());
    QVERIFY(!panel.acceptButton()->isEnabled());
    const int undoBefore = document.undoStack()->count();

    QSignalSpy shown(&panel, &RefinePanel::outcomeShown);
    panel.refineAction()->trigger();
    QVERIFY(!panel.refineAction()->isEnabled());  // one refine at a time
    QVERIFY(test::waitForCount(shown, 1, 120000));
    QVERIFY2(panel.outcome().has_value(), qPrintable(panel.resultText()));
    const annotate::RefineResult result = panel.outcome()->result;
    qInfo("%s", qPrintable(panel.resultText()));
    QVERIFY(panel.resultText().contains(QStringLiteral("fitness")));
    QVERIFY(panel.resultText().contains(QStringLiteral("RMSE")));
    QVERIFY(result.fitness > 0.5f && result.fitness <= 1.0f);
    QVERIFY(result.rmse >= 0.0f && result.rmse < 0.05f);
    QVERIFY2(centreDistance(result.box, truth) < centreDistance(rough, truth),
             qPrintable(QStringLiteral("refined %1 m from the chair, rough %2 m")
                            .arg(centreDistance(result.box, truth))
                            .arg(centreDistance(rough, truth))));
    QVERIFY(!panel.preview()->image().isNull());
    // Nothing changed before accepting.
    QVERIFY(document.find(rough.id)->box.worldFromObject.isApprox(rough.worldFromObject));
    QCOMPARE(document.undoStack()->count(), undoBefore);

    QVERIFY(panel.acceptButton()->isEnabled());
    QTest::mouseClick(panel.acceptButton(), Qt::LeftButton);
    QVERIFY(document.find(rough.id)->box.worldFromObject.isApprox(result.box.worldFromObject, 1e-5f));
    QVERIFY(document.find(rough.id)->box.size.isApprox(result.box.size, 1e-5f));
    QCOMPARE(document.undoStack()->count(), undoBefore + 1);
    QVERIFY(!panel.outcome().has_value());
    document.undoStack()->undo();
    QVERIFY(document.find(rough.id)->box.worldFromObject.isApprox(rough.worldFromObject, 1e-5f));
  }

  void aBoxEditedWhileItsRefineWaitedIsNotOverwritten() {
    const test::TinySynthetic tiny = test::writeTinySynthetic("refine-edited", 4, 160, 120);
    const annotate::WorldBox truth = annotate::readBoxesFile(tiny.tum / "boxes.json").front();
    EngineController engine;
    QSignalSpy stopped(&engine, &EngineController::playbackStopped);
    OpenRequest request;
    request.location = QString::fromStdString(tiny.tum.string());
    request.groundTruthPoses = true;
    request.device = QStringLiteral("cpu");
    engine.open(request);
    engine.play(4);
    QVERIFY(test::waitForCount(stopped, 1, 300000));
    BoxDocument document;
    RefinePanel panel(engine, document);
    document.addBox(truth, true);
    QSignalSpy shown(&panel, &RefinePanel::outcomeShown);
    panel.refineSelected();
    QVERIFY(test::waitForCount(shown, 1, 120000));
    QVERIFY2(panel.outcome().has_value(), qPrintable(panel.resultText()));
    BoxShape edited = BoxShape::of(truth);
    edited.size.z() += 0.1f;
    document.setShape(truth.id, edited);
    panel.accept();
    QVERIFY(panel.resultText().contains(QStringLiteral("changed since")));
    QVERIFY(document.find(truth.id)->box.size.isApprox(edited.size));
  }
};

QTEST_MAIN(RefineBoxTest)
#include "RefineBoxTest.moc"
