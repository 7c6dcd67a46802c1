// The window shows what the engine plays (status bar, every dock), keeps its dock
// layout across runs, shows engine errors in its banner instead of failing, and offers
// Train and Detect only as announced, disabled modes.
#include <QAction>
#include <QDockWidget>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QtTest>

#include "UiTestSupport.h"
#include "ui/actions/FileActions.h"
#include "ui/app/Banner.h"
#include "ui/app/MainWindow.h"
#include "ui/app/ModeBar.h"
#include "ui/app/Settings.h"
#include "ui/app/StatusBar.h"
#include "ui/engine/EngineController.h"
#include "ui/engine/PlaybackClock.h"
#include "ui/views/DepthView.h"
#include "ui/views/ImageCanvas.h"
#include "ui/views/MaskView.h"
#include "ui/views/ModelView.h"
#include "ui/views/RgbView.h"
#include "ui/views/SourcePanel.h"
#include "ui/views/ViewCamera.h"

using namespace hf;
using namespace hf::ui;

namespace {

QString settingsFile(const std::string& name) {
  return QString::fromStdString((test::freshTempDir(name) / "settings.ini").string());
}

}  // namespace

class MainWindowTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { registerEngineTypes(); }

  void theWindowShowsTheFramesTheEnginePlays() {
    QSettings settings(settingsFile("shows"), QSettings::IniFormat);
    settings::set(settings, settings::kDevice, QStringLiteral("cpu"));
    EngineController engine;
    MainWindow window(engine, settings, false);
    window.show();
    QSignalSpy stopped(&engine, &EngineController::playbackStopped);
    QSignalSpy rendered(window.docks().model, &ModelView::renderShown);
    engine.setSpeed(kFastestSpeed);
    window.fileActions()->openLocation(QStringLiteral("synth:tiny"));
    engine.play(3);
    QVERIFY(test::waitForCount(stopped, 1));
    QVERIFY(test::waitForCount(rendered, 1));

    QCOMPARE(window.statusBarWidget()->frameText(), QStringLiteral("frame 2/3"));
    QVERIFY(window.statusBarWidget()->sourceText().contains(QStringLiteral("synthetic")));
    QCOMPARE(window.statusBarWidget()->deviceText(), QStringLiteral("cpu"));
    QVERIFY(window.statusBarWidget()->trackingText().startsWith(QStringLiteral("tracking ")));
    QVERIFY(!window.docks().rgb->image().isNull());
    QCOMPARE(window.docks().rgb->image().size(),
             QSize(engine.current()->color.width(), engine.current()->color.height()));
    QVERIFY(!window.docks().depth->canvas()->image().isNull());
    QVERIFY(window.docks().model->hasRender());
    QVERIFY(!window.docks().model->canvas()->image().isNull());
    QVERIFY(!window.docks().mask->objectLines().isEmpty());
    QVERIFY(window.docks().source->previewText().contains(QStringLiteral(" m away")));
    // The metric readout at the centre pixel gives metres and both 3D points.
    const auto& snapshot = *engine.current();
    const QString readout = depthReadout(snapshot, snapshot.depth.width() / 2, snapshot.depth.height() / 2);
    QVERIFY2(readout.contains(QStringLiteral("camera (")) && readout.contains(QStringLiteral("world (")),
             qPrintable(readout));
    const int u = snapshot.depth.width() / 2, v = snapshot.depth.height() / 2;
    const float z = snapshot.depth(u, v);
    QVERIFY(readout.contains(QStringLiteral(": %1 m").arg(double(z), 0, 'f', 3)));
    QVERIFY(depthReadout(snapshot, u, v, LengthUnit::Millimetres)
                .contains(QStringLiteral(": %1 mm").arg(double(z) * 1000.0, 0, 'f', 0)));
    QCOMPARE(settings::get(settings, settings::kRecentSources).front(), QStringLiteral("synth:tiny"));
  }

  void theModelViewPicksItsPivotAndTurnsWithTheArrowKeys() {
    QSettings settings(settingsFile("model"), QSettings::IniFormat);
    settings::set(settings, settings::kDevice, QStringLiteral("cpu"));
    settings::set(settings, settings::kGroundTruthPoses, true);
    EngineController engine;
    MainWindow window(engine, settings, false);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    ModelView* model = window.docks().model;
    QSignalSpy rendered(model, &ModelView::renderShown);
    QSignalSpy stopped(&engine, &EngineController::playbackStopped);
    engine.setSpeed(kFastestSpeed);
    window.fileActions()->openLocation(QStringLiteral("synth:tiny"));
    engine.play(3);
    QVERIFY(test::waitForCount(stopped, 1));
    QVERIFY(test::waitForCount(rendered, 1));
    QVERIFY(model->following());

    // Double click on the model (a lit pixel of the render, the nearest to its centre):
    // the surface point there becomes the pivot.
    ModelCanvas* canvas = model->canvas();
    const QImage& image = canvas->image();
    QPointF hit(-1, -1);
    double nearest = 1e9;
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x) {
        const double d = std::hypot(x - image.width() / 2.0, y - image.height() / 2.0);
        if (qGray(image.pixel(x, y)) > 0 && d < nearest) nearest = d, hit = QPointF(x, y);
      }
    QVERIFY(hit.x() >= 0);
    const QPoint at = canvas->imageToWidget().map(hit).toPoint();
    const Eigen::Vector3f before = model->camera().pivot;
    QTest::mouseDClick(canvas, Qt::LeftButton, Qt::NoModifier, at);
    QVERIFY(!model->following());
    QVERIFY((model->camera().pivot - before).norm() > 1e-4f);
    const Eigen::Vector3f pivot = model->camera().pivot;
    float u0 = 0, v0 = 0;
    const Intrinsics k = viewIntrinsics(model->camera(), image.width(), image.height());
    QVERIFY(projectToView(model->camera(), k, pivot, u0, v0));

    // An arrow key turns the view about the pivot, which stays on its pixel.
    const Pose start = model->camera().worldFromCamera;
    const int answered = rendered.count();
    QTest::keyClick(&window, Qt::Key_Left);
    QVERIFY(!model->camera().worldFromCamera.isApprox(start));
    float u1 = 0, v1 = 0;
    QVERIFY(projectToView(model->camera(), k, pivot, u1, v1));
    QVERIFY(std::abs(u1 - u0) < 0.01f && std::abs(v1 - v0) < 0.01f);
    QVERIFY(test::waitForCount(rendered, answered + 1));  // and the engine renders the new view

    // Follow goes back to the live camera.
    model->setFollowing(true);
    QVERIFY(model->camera().worldFromCamera.isApprox(engine.current()->worldFromCamera));
  }

  void editedIntrinsicsBecomeTheProjectsAndTheSourceOpensAgain() {
    QSettings settings(settingsFile("intrinsics"), QSettings::IniFormat);
    settings::set(settings, settings::kDevice, QStringLiteral("cpu"));
    EngineController engine;
    MainWindow window(engine, settings, false);
    QSignalSpy opened(&engine, &EngineController::opened);
    QSignalSpy snapshots(&engine, &EngineController::snapshotReady);
    window.fileActions()->openLocation(QStringLiteral("synth:tiny"));
    QVERIFY(test::waitForCount(opened, 1));
    const Intrinsics original = opened.front().front().value<SourceInfo>().intrinsics;
    QVERIFY(!opened.front().front().value<SourceInfo>().projectIntrinsics);

    Intrinsics edited = original;
    edited.fx *= 2;
    edited.fy *= 2;
    emit window.docks().source->intrinsicsEdited(edited);  // the panel's Apply button
    QVERIFY(test::waitForCount(opened, 2));
    const SourceInfo reopened = opened.at(1).front().value<SourceInfo>();
    QVERIFY(reopened.projectIntrinsics);
    QCOMPARE(reopened.intrinsics.fx, original.fx * 2);
    QSignalSpy failed(&engine, &EngineController::failed);
    engine.step();
    QVERIFY(test::waitForCount(snapshots, 1));
    // The session annotates with the project's intrinsics, or the window says it does not.
    if (engine.current()->intrinsics.fx != original.fx * 2) {
      QCOMPARE(failed.count(), 1);
      QVERIFY(failed.front().at(1).toString().contains(QStringLiteral("not the project's")));
      QVERIFY(window.banner()->text().contains(QStringLiteral("intrinsics")));
    } else {
      QCOMPARE(failed.count(), 0);
    }

    emit window.docks().source->intrinsicsEdited(std::nullopt);  // "Use the source's"
    QVERIFY(test::waitForCount(opened, 3));
    QCOMPARE(opened.at(2).front().value<SourceInfo>().intrinsics.fx, original.fx);
  }

  void theDockLayoutIsRestoredFromTheSettings() {
    const QString file = settingsFile("layout");
    {
      QSettings settings(file, QSettings::IniFormat);
      EngineController engine;
      MainWindow window(engine, settings, true);
      window.show();
      QDockWidget* depth = window.docks().byName("depth");
      window.addDockWidget(Qt::RightDockWidgetArea, depth);
      window.docks().byName("mask")->hide();
      QVERIFY(QTest::qWaitForWindowExposed(&window));
      window.close();  // saves the layout
    }
    QSettings settings(file, QSettings::IniFormat);
    QVERIFY(!settings::get(settings, settings::kWindowState).isEmpty());
    EngineController engine;
    MainWindow window(engine, settings, true);  // restores in its constructor
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QCOMPARE(window.dockWidgetArea(window.docks().byName("depth")), Qt::RightDockWidgetArea);
    QVERIFY(window.docks().byName("mask")->isHidden());
    QVERIFY(!window.docks().byName("rgb")->isHidden());
    QCOMPARE(window.dockWidgetArea(window.docks().byName("rgb")), Qt::LeftDockWidgetArea);
  }

  void openingABadFolderShowsTheEnginesMessageInTheBanner() {
    QSettings settings(settingsFile("bad"), QSettings::IniFormat);
    EngineController engine;
    MainWindow window(engine, settings, false);
    window.show();
    QSignalSpy failed(&engine, &EngineController::failed);
    window.fileActions()->openLocation(QStringLiteral("/nonexistent/hf-ui-test/folder"));
    QVERIFY(test::waitForCount(failed, 1));
    QVERIFY(!window.banner()->isHidden());
    QVERIFY(window.banner()->text().contains(QStringLiteral("/nonexistent/hf-ui-test/folder")));
    QVERIFY(window.banner()->text().contains(QStringLiteral("error")));
    QCOMPARE(window.statusBarWidget()->sourceText(), QStringLiteral("no source"));
  }

  void lostTrackingOffersAResetThatReachesTheEngine() {
    Banner banner;
    QSignalSpy reset(&banner, &Banner::resetRequested);
    banner.showTrackingLost(QStringLiteral("lost: too few inliers (42 < 100)"));
    QVERIFY(!banner.isHidden());
    QVERIFY(banner.showsTrackingLost());
    QVERIFY(banner.text().contains(QStringLiteral("too few inliers")));
    auto* button = banner.findChild<QPushButton*>();
    QVERIFY(button);
    QCOMPARE(button->text(), QStringLiteral("Reset"));
    button->click();
    QCOMPARE(reset.count(), 1);
    QVERIFY(banner.isHidden());
  }

  void theModesAreEnabledAndSwitchTheDocks() {
    QSettings settings(settingsFile("modes"), QSettings::IniFormat);
    EngineController engine;
    MainWindow window(engine, settings, false);
    window.show();
    QVERIFY(window.modeBar()->annotate()->isChecked());
    for (QAction* mode : {window.modeBar()->train(), window.modeBar()->detect(), window.modeBar()->evaluate()})
      QVERIFY(mode->isEnabled());
    QVERIFY(window.docks().byName("rgb")->isVisible());
    QVERIFY(!window.docks().byName("hough")->isVisible());
    window.modeBar()->detect()->trigger();
    QVERIFY(window.modeBar()->detect()->isChecked());
    QVERIFY(window.docks().byName("hough")->isVisible());
    QVERIFY(window.docks().byName("detect-rgb")->isVisible());
    QVERIFY(!window.docks().byName("rgb")->isVisible());
    window.modeBar()->annotate()->trigger();
    QVERIFY(window.docks().byName("rgb")->isVisible());
    QVERIFY(!window.docks().byName("hough")->isVisible());
  }

  void recentSourcesPutTheNewestFirstWithoutRepeats() {
    QStringList recent = settings::withRecent({}, "a");
    recent = settings::withRecent(recent, "b");
    recent = settings::withRecent(recent, "a");
    QCOMPARE(recent, (QStringList{"a", "b"}));
    for (int i = 0; i < 20; ++i) recent = settings::withRecent(recent, QString::number(i));
    QCOMPARE(recent.size(), settings::kMaxRecentSources);
    QCOMPARE(recent.front(), QStringLiteral("19"));
  }
};

QTEST_MAIN(MainWindowTest)
#include "MainWindowTest.moc"
