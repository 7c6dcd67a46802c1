// What the views draw, without a display: box edges projected and clipped at the near
// plane, depth colour-mapped over its range, masks coloured per object.
#include <QtTest>

#include "ui/views/BoxProjection.h"
#include "ui/views/ImageConversion.h"

using namespace hf;
using namespace hf::ui;

namespace {

annotate::WorldBox boxAt(float z) {
  annotate::WorldBox box;
  box.id = 1;
  box.classId = 1;
  box.worldFromObject.translation() = Eigen::Vector3f(0, 0, z);
  box.size = Eigen::Vector3f(0.4f, 0.4f, 0.4f);
  return box;
}

}  // namespace

class ViewDrawingTest : public QObject {
  Q_OBJECT
 private slots:
  void aBoxInFrontProjectsAllTwelveEdgesIntoTheImage() {
    const Intrinsics k = Intrinsics::kinectV1();
    const auto edges = projectBoxEdges(boxAt(2.0f), Pose::Identity(), k);
    QCOMPARE(int(edges.size()), 12);
    for (const ProjectedEdge& e : edges) {
      QVERIFY(k.inImage(e.a.x(), e.a.y()));
      QVERIFY(k.inImage(e.b.x(), e.b.y()));
    }
    // The base's first corner (-x, -y, 0) at z = 2 m lands where the pinhole puts it.
    const ProjectedEdge& first = edges.front();
    QVERIFY(std::abs(first.a.x() - (k.cx - k.fx * 0.2f / 2.0f)) < 1e-3f);
  }

  void edgesBehindTheCameraAreClippedOrLeftOut() {
    // The box spans z from -0.1 to 0.3 (its base is at z = -0.1 along the object's z,
    // which is the camera's z here): part of it is behind the near plane.
    const auto edges = projectBoxEdges(boxAt(-0.1f), Pose::Identity(), Intrinsics::kinectV1(), 0.05f);
    QVERIFY(!edges.empty());
    QVERIFY(edges.size() < 12);  // the base, wholly behind, is left out
    for (const ProjectedEdge& e : edges) QVERIFY(std::isfinite(e.a.x()) && std::isfinite(e.b.y()));
    QVERIFY(projectBoxEdges(boxAt(-2.0f), Pose::Identity(), Intrinsics::kinectV1()).empty());
  }

  void depthMapsNearToWarmFarToColdAndNoneToBlack() {
    Image<float> depth(3, 1);
    depth(0, 0) = 1.0f;
    depth(1, 0) = 3.0f;
    depth(2, 0) = 0.0f;
    const QImage image = depthToQImage(depth, 1.0f, 3.0f);
    QCOMPARE(image.size(), QSize(3, 1));
    const QColor near = image.pixelColor(0, 0), far = image.pixelColor(1, 0);
    QVERIFY(near.red() > near.blue());
    QVERIFY(far.blue() > far.red());
    QCOMPARE(image.pixelColor(2, 0), QColor(Qt::black));
  }

  void maskOverlayColoursEachObjectAndKeepsTheBackground() {
    Image<Rgb8> colour(2, 2, Rgb8{100, 100, 100});
    Image<std::uint16_t> mask(2, 2, 0);
    mask(1, 0) = 1;
    mask(0, 1) = 2;
    const QImage overlay = maskOverlay(colour, mask, 1.0f);
    QCOMPARE(overlay.pixelColor(0, 0), QColor(100, 100, 100));
    QCOMPARE(overlay.pixelColor(1, 0).rgb(), objectColour(1).rgb());
    QCOMPARE(overlay.pixelColor(0, 1).rgb(), objectColour(2).rgb());
    QVERIFY(objectColour(1) != objectColour(2));
    QCOMPARE(toQImage(colour).pixelColor(1, 1), QColor(100, 100, 100));
  }
};

QTEST_APPLESS_MAIN(ViewDrawingTest)
#include "ViewDrawingTest.moc"
