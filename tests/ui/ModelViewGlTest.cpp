// The OpenGL path of the model view (run under xvfb-run, Mesa llvmpipe): the raycast
// image is drawn as a texture the right way up, and the box's GL lines land on the
// pixels the CPU projection gives, for a hand-made camera and for a real render of the
// tiny synthetic benchmark; undocking (a new GL context) draws the same again.
#include <QApplication>
#include <QDockWidget>
#include <QMouseEvent>
#include <QWheelEvent>
#include <QMainWindow>
#include <QSignalSpy>
#include <QtTest>

#include "UiTestSupport.h"
#include "hf/annotate/BoxesFile.h"
#include "ui/app/Resources.h"
#include "ui/engine/EngineController.h"
#include "ui/views/BoxProjection.h"
#include "ui/views/ImageConversion.h"
#include "ui/views/ModelGlView.h"
#include "ui/views/ViewCamera.h"

using namespace hf;
using namespace hf::ui;

namespace {

bool near(const QColor& a, const QColor& b, int tolerance) {
  return std::abs(a.red() - b.red()) <= tolerance && std::abs(a.green() - b.green()) <= tolerance &&
         std::abs(a.blue() - b.blue()) <= tolerance;
}

// True when a pixel within `radius` of `p` (framebuffer pixels) has colour `c`.
bool colourNear(const QImage& frame, QPointF p, const QColor& c, int radius = 2) {
  for (int dy = -radius; dy <= radius; ++dy)
    for (int dx = -radius; dx <= radius; ++dx) {
      const int x = int(std::lround(p.x())) + dx, y = int(std::lround(p.y())) + dy;
      if (x >= 0 && y >= 0 && x < frame.width() && y < frame.height() && near(frame.pixelColor(x, y), c, 40))
        return true;
    }
  return false;
}

// Checks every corner of `box` in front of the camera: the framebuffer has the box's
// colour where the CPU projection, mapped to the widget, puts the corner. Returns the
// number of corners checked.
int checkCorners(const ModelGlView& view, const QImage& frame, const annotate::WorldBox& box, const Pose& pose,
                 const Intrinsics& k) {
  int checked = 0;
  const qreal ratio = frame.devicePixelRatio();
  for (const Eigen::Vector3f& corner : boxCorners(box)) {
    const Eigen::Vector3f c = pose.inverse() * corner;
    if (c.z() <= 0.05f) continue;
    float u = 0, v = 0;
    k.project(c.x(), c.y(), c.z(), u, v);
    if (!k.inImage(u, v)) continue;
    const QPointF widget = view.imageToWidget().map(QPointF(u, v)) * ratio;
    if (!colourNear(frame, widget, objectColour(box.id)))
      qWarning("corner at image (%.1f, %.1f), framebuffer (%.1f, %.1f): colour %s", u, v, widget.x(), widget.y(),
               qPrintable(frame.pixelColor(widget.toPoint()).name()));
    else
      ++checked;
  }
  return checked;
}

// An image whose four quadrants have four colours: shows the texture's orientation.
QImage quadrants(int width, int height) {
  QImage image(width, height, QImage::Format_RGB888);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      image.setPixelColor(x, y, x < width / 2 ? (y < height / 2 ? QColor(200, 0, 0) : QColor(0, 0, 200))
                                              : (y < height / 2 ? QColor(0, 200, 0) : QColor(200, 200, 0)));
  return image;
}

}  // namespace

class ModelViewGlTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    initResources();
    registerEngineTypes();
    if (!ModelGlView::glAvailable()) QSKIP("no OpenGL context on this platform (run under xvfb-run)");
  }

  void drawsTheImageUprightAndTheBoxCornersWhereTheCpuProjectionSays() {
    Intrinsics k;
    k.width = 160, k.height = 120, k.fx = k.fy = 150, k.cx = 79.5f, k.cy = 59.5f;
    const Pose camera = lookAt(Eigen::Vector3f(1.2f, -1.5f, 1.1f), Eigen::Vector3f(0, 0, 0.3f), Eigen::Vector3f::UnitZ());
    annotate::WorldBox box;
    box.id = 3, box.classId = 1, box.size = Eigen::Vector3f(0.5f, 0.4f, 0.6f);
    // The box is drawn over a plain grey image, so its colour can only come from its lines.
    ModelGlView view;
    view.resize(440, 300);  // wider than the image: a letterbox on the left and right
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    QImage grey(160, 120, QImage::Format_RGB888);
    grey.fill(QColor(90, 90, 90));
    view.showRender(grey, camera, k);
    view.setBoxes({box});
    const QImage frame = view.grabFramebuffer();
    QVERIFY2(view.ready(), "the shaders did not build");
    qInfo("GL %s", qPrintable(view.glVersion()));
    QCOMPARE(checkCorners(view, frame, box, camera, k), 8);
    // Away from every edge the image shows through, and outside it the background.
    const QPointF imageCentre = view.imageToWidget().map(QPointF(5, 5)) * frame.devicePixelRatio();
    QVERIFY(near(frame.pixelColor(imageCentre.toPoint()), QColor(90, 90, 90), 10));
    QVERIFY(near(frame.pixelColor(2, frame.height() / 2), QColor(24, 24, 24), 10));

    // The texture is upright: row 0 of the image at the top, column 0 at the left.
    view.setBoxes({});
    view.showRender(quadrants(160, 120), camera, k);
    const QImage upright = view.grabFramebuffer();
    const QTransform map = view.imageToWidget();
    const qreal ratio = upright.devicePixelRatio();
    QVERIFY(near(upright.pixelColor((map.map(QPointF(20, 15)) * ratio).toPoint()), QColor(200, 0, 0), 20));
    QVERIFY(near(upright.pixelColor((map.map(QPointF(140, 15)) * ratio).toPoint()), QColor(0, 200, 0), 20));
    QVERIFY(near(upright.pixelColor((map.map(QPointF(20, 105)) * ratio).toPoint()), QColor(0, 0, 200), 20));
    QVERIFY(near(upright.pixelColor((map.map(QPointF(140, 105)) * ratio).toPoint()), QColor(200, 200, 0), 20));
  }

  void drawsARealRenderOfTheTinyBenchmarkWithItsBoxOnTheCpuCorners() {
    const test::TinySynthetic tiny = test::writeTinySynthetic("glreal", 2, 160, 120);
    EngineController engine;
    QSignalSpy snapshots(&engine, &EngineController::snapshotReady);
    QSignalSpy rendered(&engine, &EngineController::rendered);
    OpenRequest request;
    request.location = QString::fromStdString(tiny.tum.string());
    request.boxesPath = QString::fromStdString((tiny.tum / "boxes.json").string());
    request.groundTruthPoses = true;
    request.device = QStringLiteral("cpu");
    engine.open(request);
    engine.step();
    QVERIFY(test::waitForCount(snapshots, 1));
    const SnapshotPtr snapshot = engine.current();
    QVERIFY(!snapshot->boxes.empty());
    const Intrinsics k = snapshot->intrinsics;
    engine.render(snapshot->worldFromCamera, k);
    QVERIFY(test::waitForCount(rendered, 1));
    const RenderPtr images = rendered.front().front().value<RenderPtr>();
    QVERIFY(images && !images->shaded.empty());

    ModelGlView view;
    view.resize(320, 300);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.showRender(toQImage(images->shaded), images->pose, images->intrinsics);
    view.setBoxes(snapshot->boxes);
    const QImage frame = view.grabFramebuffer();
    int corners = 0;
    for (const annotate::WorldBox& box : snapshot->boxes)
      corners += checkCorners(view, frame, box, images->pose, images->intrinsics);
    QVERIFY2(corners >= 4, qPrintable(QStringLiteral("%1 corners drawn where projected").arg(corners)));
    // The model shows through: the centre of the render is not the background.
    const QColor centre = frame.pixelColor(frame.width() / 2, frame.height() / 2);
    QVERIFY(!near(centre, QColor(24, 24, 24), 6));
  }

  void theMouseOrbitsZoomsAndPicksInImagePixels() {
    ModelGlView view;
    view.resize(440, 300);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    Intrinsics k;
    k.width = 160, k.height = 120;
    QImage grey(160, 120, QImage::Format_RGB888);
    grey.fill(QColor(90, 90, 90));
    view.showRender(grey, Pose::Identity(), k);
    QSignalSpy orbit(&view, &ModelGlView::orbitBy);
    QSignalSpy picked(&view, &ModelGlView::pickAt);
    QSignalSpy zoomed(&view, &ModelGlView::zoomBy);
    const QPoint from = view.imageToWidget().map(QPointF(80, 60)).toPoint();
    QTest::mousePress(&view, Qt::RightButton, Qt::NoModifier, from);
    QMouseEvent move(QEvent::MouseMove, QPointF(from + QPoint(20, 0)), view.mapToGlobal(QPointF(from + QPoint(20, 0))),
                     Qt::NoButton, Qt::RightButton, Qt::NoModifier);
    QApplication::sendEvent(&view, &move);
    QTest::mouseRelease(&view, Qt::RightButton, Qt::NoModifier, from + QPoint(20, 0));
    QCOMPARE(orbit.count(), 1);
    QVERIFY(orbit.front().at(0).toFloat() < 0);  // dragging right turns the view left about the pivot
    QTest::mouseDClick(&view, Qt::LeftButton, Qt::NoModifier, view.imageToWidget().map(QPointF(30, 40)).toPoint());
    QCOMPARE(picked.count(), 1);
    const QPointF pixel = picked.front().front().toPointF();
    QVERIFY(std::abs(pixel.x() - 30) < 0.5 && std::abs(pixel.y() - 40) < 0.5);
    QWheelEvent wheel(QPointF(from), view.mapToGlobal(QPointF(from)), QPoint(), QPoint(0, 120), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(&view, &wheel);
    QCOMPARE(zoomed.count(), 1);
    QVERIFY(zoomed.front().front().toFloat() < 1.0f);  // a notch forwards comes closer
  }

  void aNewContextAfterUndockingDrawsTheSame() {
    Intrinsics k;
    k.width = 160, k.height = 120, k.fx = k.fy = 150, k.cx = 79.5f, k.cy = 59.5f;
    const Pose camera = lookAt(Eigen::Vector3f(1.0f, -1.6f, 1.2f), Eigen::Vector3f(0, 0, 0.3f), Eigen::Vector3f::UnitZ());
    annotate::WorldBox box;
    box.id = 1, box.classId = 1, box.size = Eigen::Vector3f(0.4f, 0.4f, 0.5f);
    QMainWindow window;
    auto* dock = new QDockWidget(QStringLiteral("model"), &window);
    auto* view = new ModelGlView;
    dock->setWidget(view);
    window.addDockWidget(Qt::RightDockWidgetArea, dock);
    window.resize(600, 400);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QImage grey(160, 120, QImage::Format_RGB888);
    grey.fill(QColor(90, 90, 90));
    view->showRender(grey, camera, k);
    view->setBoxes({box}, box.id);
    QCOMPARE(checkCorners(*view, view->grabFramebuffer(), box, camera, k), 8);
    dock->setFloating(true);  // a new top-level window: the old context goes
    QVERIFY(QTest::qWaitForWindowExposed(dock));
    QTest::qWait(50);
    const QImage again = view->grabFramebuffer();
    QVERIFY(view->ready());
    QCOMPARE(checkCorners(*view, again, box, camera, k), 8);
  }
};

QTEST_MAIN(ModelViewGlTest)
#include "ModelViewGlTest.moc"
