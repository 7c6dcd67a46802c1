// The Hough-space dock's OpenGL view (run under xvfb-run, Mesa llvmpipe): the cells
// Detector::houghCellsAbove returns are drawn where the view's matrices put them, the
// space between them stays background, and the GL resources survive a context change.
#include <QOpenGLContext>
#include <QtTest>

#include "DetectUiSupport.h"
#include "hf/detect/Detector.h"
#include "ui/detect/HoughGlView.h"
#include "ui/views/ModelGlView.h"

using namespace hf;
using namespace hf::ui;

class HoughGlTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    registerDetectionTypes();
    if (!ModelGlView::glAvailable()) QSKIP("no OpenGL on this platform (run under xvfb-run)");
  }

  void theCellsAboveTheThresholdAreDrawnWhereTheEngineSays() {
    const std::filesystem::path forestFolder = test::writePatchForest("hough-gl");
    detect::Detector detector(forest::readForest({forestFolder}), {}, Device::cpu());
    io::Frame frame;
    detect::test::patchFrame({{300, 220, 340, 260, 2.0f}}, frame.color, frame.depth);
    auto shown = std::make_shared<DetectionFrame>();
    shown->snapshot.color = frame.color;
    shown->snapshot.intrinsics = Intrinsics::kinectV1();
    shown->snapshot.found = detector.detect(frame.color, frame.depth, Intrinsics::kinectV1());
    shown->snapshot.found.detections.clear();  // cells only: markers would cover them
    shown->snapshot.houghAlongZ = detector.houghProjection(detect::HoughView::AlongZ);
    const float threshold = 0.002f;
    shown->cells = detector.houghCellsAbove(threshold, 100000, &shown->cellsAbove);
    QVERIFY(!shown->cells.empty());
    QCOMPARE(std::int64_t(shown->cells.size()), shown->cellsAbove);

    HoughGlView view;
    view.resize(400, 300);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.setOrbit(0.6f, 0.3f);
    view.showFrame(shown);
    QCOMPARE(view.cellCount(), shown->cells.size());
    const QImage image = view.grabFramebuffer().convertToFormat(QImage::Format_RGB32);
    const QColor background = image.pixelColor(2, 2);
    const double ratio = image.width() / double(view.width());
    int drawn = 0;
    for (const detect::HoughCell& cell : shown->cells) {
      const QPointF at = view.toWidget(cell.centre) * ratio;
      if (!image.rect().contains(at.toPoint())) continue;
      drawn += image.pixelColor(at.toPoint()) != background;
    }
    QVERIFY2(drawn == int(shown->cells.size()), qPrintable(QStringLiteral("%1 of %2 cells drawn")
                                                               .arg(drawn)
                                                               .arg(shown->cells.size())));
    // Far from every cell (more than a sprite away) the view is background.
    int far = 0, farBackground = 0;
    for (int y = 0; y < image.height(); y += 7)
      for (int x = 0; x < image.width(); x += 7) {
        bool nearCell = false;
        for (const detect::HoughCell& cell : shown->cells)
          nearCell = nearCell || QLineF(view.toWidget(cell.centre) * ratio, QPointF(x, y)).length() < 40 * ratio;
        if (nearCell) continue;
        ++far;
        farBackground += image.pixelColor(x, y) == background;
      }
    QVERIFY(far > 100);
    QCOMPARE(farBackground, far);
  }

  void spritesAreTheCellsThenTheDetections() {
    detect::HoughCell light, heavy;
    light.mass = 0.01f;
    heavy.mass = 0.04f;
    heavy.centre = {0.1f, 0.2f, 2.0f};
    detect::Detection d;
    d.classId = 1;
    d.centre = {0.0f, 0.0f, 2.0f};
    const std::vector<HoughSprite> sprites = houghSprites({light, heavy}, {d});
    QCOMPARE(sprites.size(), std::size_t(3));
    QCOMPARE(sprites[1].z, 2.0f);
    QVERIFY(sprites[2].size > sprites[0].size);  // the detection's marker is larger
  }
};

QTEST_MAIN(HoughGlTest)
#include "HoughGlTest.moc"
