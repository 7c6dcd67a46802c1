// The Hough-space dock's QPainter view against the engine's grid: the painted heat maps
// are detect::renderHoughProjection of the frame's device-reduced projections, cell for
// cell on screen; the projections are the engine's whole grid summed (projectHoughSpace
// of Detector::houghSpace()); the detections are marked at their cells; the dock asks
// for the pictures only while visible.
#include <QImage>
#include <QMainWindow>
#include <QtTest>

#include "DetectUiSupport.h"
#include "hf/detect/Detector.h"
#include "hf/detect/Overlay.h"
#include "ui/detect/HoughDock.h"
#include "ui/detect/HoughProjectionView.h"
#include "ui/views/ImageConversion.h"

using namespace hf;
using namespace hf::ui;

namespace {

// Two patches at 2 m and 3 m in a 640x480 frame.
io::Frame patchFrame() {
  io::Frame frame;
  detect::test::patchFrame({{100, 100, 140, 140, 2.0f}, {400, 300, 430, 330, 3.0f}}, frame.color, frame.depth);
  return frame;
}

}  // namespace

class HoughViewTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { registerDetectionTypes(); }

  void thePaintedProjectionIsTheEnginesOfTheSameFrame() {
    const std::filesystem::path forestFolder = test::writePatchForest("hough-view");
    detect::Detector detector(forest::readForest({forestFolder}), {}, Device::cpu());
    const io::Frame frame = patchFrame();
    auto shown = std::make_shared<DetectionFrame>();
    shown->snapshot.color = frame.color;
    shown->snapshot.intrinsics = Intrinsics::kinectV1();
    shown->snapshot.found = detector.detect(frame.color, frame.depth, Intrinsics::kinectV1());
    shown->snapshot.houghAlongZ = detector.houghProjection(detect::HoughView::AlongZ);
    shown->snapshot.houghAlongY = detector.houghProjection(detect::HoughView::AlongY);
    shown->depth = frame.depth;
    QVERIFY(!shown->snapshot.found.detections.empty());

    // The device-reduced projections are the whole grid summed on the host.
    const detect::HoughSpace space = detector.houghSpace();
    for (detect::HoughView view : {detect::HoughView::AlongZ, detect::HoughView::AlongY}) {
      const detect::HoughProjection host = detect::projectHoughSpace(space, view);
      const detect::HoughProjection& device =
          view == detect::HoughView::AlongZ ? *shown->snapshot.houghAlongZ : *shown->snapshot.houghAlongY;
      QCOMPARE(device.width, host.width);
      QCOMPARE(device.height, host.height);
      for (std::size_t i = 0; i < host.mass.size(); ++i) QVERIFY(std::abs(device.mass[i] - host.mass[i]) < 1e-6f);
    }

    // On screen, every cell's centre shows the engine's colour for it (a frame without
    // detections, so no marker covers a cell).
    auto unmarked = std::make_shared<DetectionFrame>(*shown);
    unmarked->snapshot.found.detections.clear();
    HoughProjectionView plain;
    plain.resize(2 * 160 * 2 + 8, 18 + 180 * 2);
    plain.showFrame(unmarked);
    const QImage painted = plain.grab().toImage().convertToFormat(QImage::Format_RGB32);
    for (detect::HoughView which : {detect::HoughView::AlongZ, detect::HoughView::AlongY}) {
      const detect::HoughProjection& projection =
          which == detect::HoughView::AlongZ ? *shown->snapshot.houghAlongZ : *shown->snapshot.houghAlongY;
      const QImage engine = toQImage(detect::renderHoughProjection(projection, 1));
      QCOMPARE(plain.projectionImage(which), engine);
      const QRectF panel = plain.panelRect(which);
      const double scale = panel.width() / engine.width();
      int voted = 0;
      for (int y = 0; y < engine.height(); ++y)
        for (int x = 0; x < engine.width(); ++x) {
          // The screen pixel holding the cell's centre (its pixel centre is within the cell).
          const QPointF at = panel.topLeft() + QPointF(x + 0.5, y + 0.5) * scale;
          QCOMPARE(painted.pixelColor(int(std::floor(at.x())), int(std::floor(at.y()))), engine.pixelColor(x, y));
          voted += engine.pixelColor(x, y) != QColor(Qt::black);
        }
      QVERIFY(voted > 0);
    }
    HoughProjectionView view;
    view.resize(2 * 160 * 2 + 8, 18 + 180 * 2);
    view.showFrame(shown);
    // Each detection is marked at its centre's cell.
    for (std::size_t d = 0; d < shown->snapshot.found.detections.size(); ++d) {
      const Eigen::Vector3f c = shown->snapshot.found.detections[d].centre;
      int ix, iy, iz;
      QVERIFY(detect::cellOf(shown->snapshot.houghAlongZ->geometry, c.x(), c.y(), c.z(), ix, iy, iz));
      const auto alongZ = view.markerAt(d, detect::HoughView::AlongZ);
      const auto alongY = view.markerAt(d, detect::HoughView::AlongY);
      QVERIFY(alongZ && alongY);
      QCOMPARE(int(alongZ->x()), ix);
      QCOMPARE(int(alongZ->y()), iy);
      QCOMPARE(int(alongY->y()), iz);
    }
  }

  void theDockAsksForThePicturesWhileVisible() {
    // Without OpenGL (offscreen) the dock is the QPainter view alone and wants no cells.
    HoughDock dock(false);
    QVERIFY(!dock.glView());
    QVERIFY(!dock.cellRequest().on);
    dock.showThreeD(true);  // no 3D tab: nothing happens
    QVERIFY(!dock.threeDShown());
  }

  void aWindowsDetectionCarriesProjectionsOnlyWithTheDockShown() {
    const std::filesystem::path forestFolder = test::writePatchForest("hough-dock");
    DetectionController detection;
    QVERIFY(test::openDetection(detection, forestFolder, QStringLiteral("synth:tiny")));
    DetectionFramePtr hidden = test::stepFrame(detection);
    QVERIFY(hidden && !hidden->snapshot.houghAlongZ);
    detection.setProjections(true);
    DetectionFramePtr shown = test::stepFrame(detection);
    QVERIFY(shown && shown->snapshot.houghAlongZ && shown->snapshot.houghAlongY);
    HoughDock dock(false);
    dock.showFrame(shown);
    QVERIFY(dock.readout().contains(QStringLiteral("votes")));
  }
};

QTEST_MAIN(HoughViewTest)
#include "HoughViewTest.moc"
