// The Detect mode's overlay geometry: a known box projects to known pixels, the RGB view
// paints its edges there in the class colour, and the object mask holds exactly the
// pixels whose depth lies inside the box.
#include <QImage>
#include <QPainter>
#include <QtTest>

#include "hf/detect/Overlay.h"
#include "ui/detect/DetectionGeometry.h"
#include "ui/detect/DetectionMaskView.h"
#include "ui/detect/DetectionView.h"

using namespace hf;
using namespace hf::ui;

namespace {

Intrinsics camera() {
  Intrinsics c;
  c.fx = c.fy = 500.0f;
  c.cx = 320.0f;
  c.cy = 240.0f;
  c.width = 640;
  c.height = 480;
  return c;
}

// A 0.4 m cube 2 m in front of the camera, axis-aligned.
detect::Detection cube() {
  detect::Detection d;
  d.classId = 2;
  d.centre = {0.0f, 0.0f, 2.0f};
  d.size = {0.4f, 0.4f, 0.4f};
  d.score = 0.5f;
  return d;
}

}  // namespace

class DetectOverlayTest : public QObject {
  Q_OBJECT
 private slots:
  void aKnownBoxProjectsToKnownPixels() {
    const std::vector<DetectionEdge> edges = projectDetectionBox(cube(), camera());
    QCOMPARE(int(edges.size()), 12);
    // Near face at z = 1.8: corners at 320 ± 500·0.2/1.8 = 320 ± 55.556; far face at 2.2: ± 45.455.
    const float nearOffset = 500.0f * 0.2f / 1.8f, farOffset = 500.0f * 0.2f / 2.2f;
    const auto corner = [&](int k) {
      const float o = (k & 4) ? farOffset : nearOffset;
      return Eigen::Vector2f(320.0f + ((k & 1) ? o : -o), 240.0f + ((k & 2) ? o : -o));
    };
    for (const DetectionEdge& edge : edges) {
      const auto& pair = detectionBoxEdges()[std::size_t(edge.edge)];
      QVERIFY2((edge.a - corner(pair[0])).norm() < 1e-3f, qPrintable(QString::number(edge.edge)));
      QVERIFY2((edge.b - corner(pair[1])).norm() < 1e-3f, qPrintable(QString::number(edge.edge)));
    }
    // A rotation about z by 90° maps the (square) box onto itself: the same pixels.
    detect::Detection turned = cube();
    turned.orientation = Eigen::Quaternionf(Eigen::AngleAxisf(float(M_PI / 2), Eigen::Vector3f::UnitZ()));
    for (const DetectionEdge& edge : projectDetectionBox(turned, camera())) {
      bool onCorner = false;
      for (int k = 0; k < 8; ++k) onCorner = onCorner || (edge.a - corner(k)).norm() < 1e-3f;
      QVERIFY(onCorner);
    }
    // The label sits on the highest projected corner.
    const auto anchor = labelAnchor(cube(), camera());
    QVERIFY(anchor);
    QVERIFY(std::abs(anchor->y() - (240.0f - nearOffset)) < 1e-3f);
  }

  void edgesBehindTheCameraAreClippedOrLeftOut() {
    detect::Detection d = cube();
    d.centre = {0.0f, 0.0f, 0.1f};  // straddles the near plane (0.05 m)
    for (const DetectionEdge& edge : projectDetectionBox(d, camera())) {
      QVERIFY(std::isfinite(edge.a.x()) && std::isfinite(edge.b.y()));
    }
    d.centre = {0.0f, 0.0f, -2.0f};
    QVERIFY(projectDetectionBox(d, camera()).empty());
    QVERIFY(!labelAnchor(d, camera()));
  }

  void theRgbViewPaintsTheBoxInItsClassColour() {
    QImage image(640, 480, QImage::Format_RGB32);
    image.fill(Qt::black);
    {
      QPainter painter(&image);
      paintDetectionBoxes(painter, {cube()}, camera(), 1.0);
    }
    const QColor colour = detectionClassColour(2);
    const Rgb8 engine = detect::classColour(2);
    QCOMPARE(colour, QColor(engine.r, engine.g, engine.b));
    // The middle of the near face's bottom edge (y = 240 + 55.6) and of its left edge.
    QCOMPARE(image.pixelColor(320, 295), colour);
    QCOMPARE(image.pixelColor(264, 250), colour);
    QCOMPARE(image.pixelColor(320, 240), QColor(Qt::black));  // the inside stays clear
    QCOMPARE(detectionLabel(cube()), QStringLiteral("class 2 · 0.50"));
  }

  void theMaskHoldsThePixelsWhoseDepthLiesInsideTheBox() {
    Image<float> depth(640, 480, 2.0f);  // a wall through the box's middle
    const Image<std::uint16_t> mask = detectionMask({cube()}, depth, camera());
    // At z = 2 the box spans x, y in [-0.2, 0.2]: pixels 320 ± 50.
    QCOMPARE(int(mask(320, 240)), 1);
    QCOMPARE(int(mask(369, 289)), 1);
    QCOMPARE(int(mask(372, 240)), 0);
    QCOMPARE(int(mask(100, 100)), 0);
    std::int64_t labelled = 0;
    for (std::int64_t i = 0; i < mask.pixelCount(); ++i) labelled += mask.data()[i] != 0;
    QCOMPARE(labelled, std::int64_t(101 * 101));
    // A wall behind the box is outside it: no mask, though the silhouette covers it.
    Image<float> behind(640, 480, 3.0f);
    const Image<std::uint16_t> none = detectionMask({cube()}, behind, camera());
    for (std::int64_t i = 0; i < none.pixelCount(); ++i) QCOMPARE(int(none.data()[i]), 0);
    // The overlay blends the mask's pixels towards the class colour only.
    const Image<Rgb8> colour(640, 480, Rgb8{0, 0, 0});
    const QImage overlay = detectionMaskOverlay(colour, mask, {cube()}, 1.0f);
    QCOMPARE(overlay.pixelColor(320, 240), detectionClassColour(2));
    QCOMPARE(overlay.pixelColor(100, 100), QColor(Qt::black));
  }
};

QTEST_MAIN(DetectOverlayTest)
#include "DetectOverlayTest.moc"
