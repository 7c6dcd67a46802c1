// BoxGizmo: every handle is picked at its pixel and nothing far away; drags on each
// handle give the translation, rotation and size the mouse asks for; a drag through
// AnnotationInput is one undo command that undo and redo restore exactly.
#include <QImage>
#include <QPainter>
#include <QtTest>
#include <cmath>

#include "AnnotationTestSupport.h"
#include "ui/annotation/AnnotationInput.h"
#include "ui/annotation/BoxGizmo.h"
#include "ui/annotation/GizmoPainter.h"

using namespace hf;
using namespace hf::ui;
using hf::ui::test::lookAt;
using hf::ui::test::makeBox;

namespace {
constexpr float kDistance = 3.0f;
const BoxShape kShape = BoxShape::of(makeBox(1));

// A camera 3 m from the box centre looking along `view` (a unit world axis).
PinholeCamera cameraAlong(const Eigen::Vector3f& view) {
  const Eigen::Vector3f centre = shapeCentre(kShape);
  const Eigen::Vector3f up = std::abs(view.z()) > 0.5f ? Eigen::Vector3f(0, 1, 0) : Eigen::Vector3f(0, 0, 1);
  return lookAt(centre - kDistance * view, centre, up);
}

// An oblique view in which no handle hides another.
PinholeCamera obliqueCamera() { return lookAt({1.7f, -2.3f, 1.5f}, shapeCentre(kShape), {0, 0, 1}); }

float turnAbout(const BoxShape& before, const BoxShape& after, int axis) {
  const Eigen::AngleAxisf turn(after.worldFromObject.linear() * before.worldFromObject.linear().transpose());
  return turn.angle() * turn.axis().dot(shapeAxis(before, axis));
}

QString nameOf(const GizmoHandle& h) {
  static const char* kinds[] = {"none", "translate", "rotate", "resize"};
  return QStringLiteral("%1 axis %2 side %3").arg(kinds[int(h.kind)]).arg(h.axis).arg(h.side);
}
}  // namespace

class BoxGizmoTest : public QObject {
  Q_OBJECT
 private slots:
  void everyHandleIsPickedAtItsPixel() {
    BoxGizmo gizmo;
    gizmo.setShape(kShape);
    const PinholeCamera camera = obliqueCamera();
    QCOMPARE(int(allGizmoHandles().size()), 12);
    for (const GizmoHandle& handle : allGizmoHandles()) {
      const auto pixel = gizmo.anchorPixel(camera, handle);
      QVERIFY2(pixel.has_value(), qPrintable(nameOf(handle)));
      const GizmoHandle hit = gizmo.hitTest(camera, *pixel);
      QVERIFY2(hit == handle, qPrintable(nameOf(handle) + " picked " + nameOf(hit)));
    }
  }

  void nothingIsPickedFarFromTheHandles() {
    BoxGizmo gizmo;
    gizmo.setShape(kShape);
    const PinholeCamera camera = obliqueCamera();
    for (const Eigen::Vector2f pixel : {Eigen::Vector2f(5, 5), Eigen::Vector2f(630, 470), Eigen::Vector2f(40, 400)})
      QVERIFY(!gizmo.hitTest(camera, pixel).valid());
    // Just beyond the pick distance from an arrow tip, along the arrow.
    const auto arrow = gizmo.project(camera);
    for (const ProjectedHandle& projected : arrow) {
      if (projected.handle.kind != HandleKind::Translate) continue;
      const Eigen::Vector2f along = (projected.points[1] - projected.points[0]).normalized();
      const Eigen::Vector2f beyond = projected.points[1] + along * (gizmo.style().pickPixels + 30);
      QVERIFY2(!(gizmo.hitTest(camera, beyond) == projected.handle), qPrintable(nameOf(projected.handle)));
    }
    BoxGizmo empty;
    QVERIFY(!empty.hitTest(camera, Eigen::Vector2f(320, 240)).valid());
  }

  void handlesKeepTheirScreenSizeAtAnyDistance() {
    BoxGizmo gizmo;
    gizmo.setShape(kShape);
    for (float distance : {1.5f, 6.0f}) {
      const Eigen::Vector3f c = shapeCentre(kShape);
      const PinholeCamera camera = lookAt(c - Eigen::Vector3f(0, distance, 0), c, {0, 0, 1});
      const auto line = gizmo.handlePolyline(camera, {HandleKind::Translate, 0, 1});
      const Eigen::Vector2f a = *camera.project(line[0]), b = *camera.project(line[1]);
      QVERIFY(std::abs((b - a).norm() - gizmo.style().arrowPixels) < 0.5f);
    }
  }

  void arrowDragsTranslateAlongTheirAxis_data() {
    QTest::addColumn<int>("axis");
    QTest::newRow("x") << 0;
    QTest::newRow("y") << 1;
    QTest::newRow("z") << 2;
  }
  void arrowDragsTranslateAlongTheirAxis() {
    QFETCH(int, axis);
    // Seen from the side, the axis lies in the image plane at 3 m: N pixels are N * 3 / f metres.
    const PinholeCamera camera = cameraAlong(shapeAxis(kShape, (axis + 1) % 3));
    BoxGizmo gizmo;
    gizmo.setShape(kShape);
    const GizmoHandle handle{HandleKind::Translate, axis, 1};
    const Eigen::Vector2f press = *gizmo.anchorPixel(camera, handle);
    QCOMPARE(gizmo.hitTest(camera, press), handle);
    QVERIFY(gizmo.beginDrag(camera, handle, press));
    const Eigen::Vector2f screenAxis = (*camera.project(shapeCentre(kShape) + shapeAxis(kShape, axis)) -
                                        *camera.project(shapeCentre(kShape))).normalized();
    const float pixels = 40.0f;
    const auto moved = gizmo.dragTo(press + pixels * screenAxis);
    QVERIFY(moved.has_value());
    const Eigen::Vector3f expected = shapeAxis(kShape, axis) * (pixels * kDistance / camera.intrinsics.fx);
    const Eigen::Vector3f got = moved->worldFromObject.translation() - kShape.worldFromObject.translation();
    QVERIFY2((got - expected).norm() < 1e-4f, qPrintable(QStringLiteral("moved %1 %2 %3").arg(got.x()).arg(got.y()).arg(got.z())));
    QCOMPARE(moved->size, kShape.size);
    QVERIFY(moved->worldFromObject.linear().isApprox(kShape.worldFromObject.linear()));
    // Moving the mouse off the axis barely matters: the box stays on its axis.
    const Eigen::Vector2f sideways(-screenAxis.y(), screenAxis.x());
    const auto off = gizmo.dragTo(press + pixels * screenAxis + 15.0f * sideways);
    const Eigen::Vector3f offGot = off->worldFromObject.translation() - kShape.worldFromObject.translation();
    QVERIFY((offGot - expected).norm() < 0.01f * expected.norm());
    QVERIFY((offGot - offGot.dot(shapeAxis(kShape, axis)) * shapeAxis(kShape, axis)).norm() < 1e-6f);
  }

  void anAxisPointingAtTheCameraIsNotDragged() {
    const PinholeCamera camera = cameraAlong(Eigen::Vector3f(0, 1, 0));
    BoxGizmo gizmo;
    gizmo.setShape(kShape);
    QVERIFY(!gizmo.beginDrag(camera, {HandleKind::Translate, 1, 1}, Eigen::Vector2f(320, 240)));
    QVERIFY(!gizmo.dragging());
  }

  void ringDragsRotateByTheSweptAngle_data() {
    QTest::addColumn<int>("axis");
    QTest::addColumn<float>("side");
    QTest::addColumn<float>("degrees");
    for (int axis = 0; axis < 3; ++axis)
      for (float side : {1.0f, -1.0f}) {
        const QByteArray name = QByteArray("axis ") + char('x' + axis) + (side > 0 ? " seen from +" : " seen from -");
        QTest::newRow(name + " +30") << axis << side << 30.0f;
        QTest::newRow(name + " -200") << axis << side << -200.0f;
      }
  }
  void ringDragsRotateByTheSweptAngle() {
    QFETCH(int, axis);
    QFETCH(float, side);
    QFETCH(float, degrees);
    // Looking down the axis the ring is a circle: the ring point under the mouse
    // follows the mouse, whichever side the camera is on.
    const PinholeCamera camera = cameraAlong(-side * shapeAxis(kShape, axis));
    BoxGizmo gizmo;
    gizmo.setShape(kShape);
    const GizmoHandle handle{HandleKind::Rotate, axis, 1};
    const Eigen::Vector2f press = *gizmo.anchorPixel(camera, handle);
    QCOMPARE(gizmo.hitTest(camera, press), handle);
    QVERIFY(gizmo.beginDrag(camera, handle, press));
    // The mouse travels along the ring in small steps to where the anchor goes when the
    // box turns by `degrees`.
    const Eigen::Vector3f centre = shapeCentre(kShape);
    std::optional<BoxShape> turned;
    const int steps = 40;
    for (int i = 1; i <= steps; ++i) {
      const BoxShape target = rotatedAboutCentre(kShape, axis, degrees * float(i) / steps * 3.14159265f / 180);
      BoxGizmo moved;
      moved.setShape(target);
      turned = gizmo.dragTo(*moved.anchorPixel(camera, handle));
    }
    QVERIFY(turned.has_value());
    QVERIFY(std::abs(turnAbout(kShape, *turned, axis) * 180 / 3.14159265f -
                     (degrees < -180 ? degrees + 360 : degrees)) < 0.2f);
    QVERIFY((shapeCentre(*turned) - centre).norm() < 1e-5f);
  }

  void faceDragsResizeWithTheOppositeFaceFixed_data() {
    QTest::addColumn<int>("axis");
    QTest::addColumn<int>("side");
    for (int axis = 0; axis < 3; ++axis)
      for (int side : {1, -1}) QTest::newRow(QByteArray(1, char('x' + axis)) + (side > 0 ? "+" : "-")) << axis << side;
  }
  void faceDragsResizeWithTheOppositeFaceFixed() {
    QFETCH(int, axis);
    QFETCH(int, side);
    const PinholeCamera camera = cameraAlong(shapeAxis(kShape, (axis + 1) % 3));
    BoxGizmo gizmo;
    gizmo.setShape(kShape);
    const GizmoHandle handle{HandleKind::Resize, axis, side};
    const Eigen::Vector2f press = *gizmo.anchorPixel(camera, handle);
    QCOMPARE(gizmo.hitTest(camera, press), handle);
    QVERIFY(gizmo.beginDrag(camera, handle, press));
    const Eigen::Vector2f outward = (*camera.project(faceCentre(kShape, axis, side)) -
                                     *camera.project(shapeCentre(kShape))).normalized();
    const float pixels = 35.0f;
    const auto resized = gizmo.dragTo(press + pixels * outward);
    QVERIFY(resized.has_value());
    // The face is at 3 m (its normal lies in the image plane through the centre).
    const float grown = pixels * kDistance / camera.intrinsics.fx;
    QVERIFY(std::abs(resized->size(axis) - (kShape.size(axis) + grown)) < 1e-4f);
    for (int other = 0; other < 3; ++other)
      if (other != axis) QCOMPARE(resized->size(other), kShape.size(other));
    QVERIFY((faceCentre(*resized, axis, -side) - faceCentre(kShape, axis, -side)).norm() < 1e-5f);
    QVERIFY((faceCentre(*resized, axis, side) - faceCentre(kShape, axis, side) -
             float(side) * grown * shapeAxis(kShape, axis)).norm() < 1e-4f);
    // Dragged through the opposite face, the box keeps a minimal edge.
    const auto flat = gizmo.dragTo(press - 1000.0f * outward);
    QVERIFY(flat.has_value());
    QCOMPARE(flat->size(axis), kMinBoxEdge);
  }

  void aGizmoDragIsOneUndoCommandThatUndoAndRedoRestore() {
    BoxDocument document;
    AnnotationInput input(&document);
    const int id = document.addBox(makeBox(0), true);
    const annotate::WorldBox before = document.find(id)->box;
    const PinholeCamera camera = obliqueCamera();
    const GizmoHandle handle{HandleKind::Rotate, 2, 1};
    const Eigen::Vector2f press = *input.gizmo().anchorPixel(camera, handle);
    input.mouseMove(camera, press, Qt::NoButton);
    QCOMPARE(input.gizmo().hover(), handle);  // hover highlight
    QVERIFY(input.mousePress(camera, press, Qt::LeftButton, Qt::NoModifier));
    QVERIFY(input.gizmo().dragging());
    for (int i = 1; i <= 20; ++i) input.mouseMove(camera, press + Eigen::Vector2f(0, 2.0f * float(i)), Qt::LeftButton);
    input.mouseRelease(camera, press + Eigen::Vector2f(0, 40), Qt::LeftButton);
    QVERIFY(!input.gizmo().dragging());
    QCOMPARE(document.undoStack()->count(), 2);
    const annotate::WorldBox after = document.find(id)->box;
    QVERIFY(std::abs(turnAbout(BoxShape::of(before), BoxShape::of(after), 2)) > 0.05f);
    // The gizmo follows the box once the drag is over.
    QVERIFY(input.gizmo().shape()->worldFromObject.isApprox(after.worldFromObject));
    document.undoStack()->undo();
    QVERIFY(test::sameBox(document.find(id)->box, before));
    document.undoStack()->redo();
    QVERIFY(test::sameBox(document.find(id)->box, after));
  }

  void segmentsBehindTheCameraAreClipped() {
    PinholeCamera camera;  // at the origin looking along +z
    QVERIFY(!camera.projectSegment({0, 0, -1}, {1, 0, -2}).has_value());
    const auto clipped = camera.projectSegment({0.1f, 0, -1}, {0.1f, 0, 1});
    QVERIFY(clipped.has_value());
    // The behind end is cut at the near plane: far right of the image, never mirrored to the left.
    QVERIFY(clipped->first.x() > 1000.0f);
    QCOMPARE(clipped->second.x(), camera.intrinsics.cx + camera.intrinsics.fx * 0.1f);
  }

  void paintingDrawsTheBoxAndGizmoWhereTheyProject() {
    BoxDocument document;
    const int id = document.addBox(makeBox(0), true);
    BoxGizmo gizmo;
    gizmo.setShape(BoxShape::of(document.find(id)->box));
    const PinholeCamera camera = obliqueCamera();
    QImage image(640, 480, QImage::Format_RGB32);
    image.fill(Qt::black);
    {
      QPainter painter(&image);
      paintBoxes(painter, camera, document);
      paintGizmo(painter, camera, gizmo);
    }
    auto litNear = [&](const Eigen::Vector2f& p) {
      for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx)
          if (image.pixel(int(p.x()) + dx, int(p.y()) + dy) != qRgb(0, 0, 0)) return true;
      return false;
    };
    for (const auto& [a, b] : boxEdges(BoxShape::of(document.find(id)->box)))
      QVERIFY(litNear(*camera.project(0.5f * (a + b))));
    for (const GizmoHandle& handle : allGizmoHandles()) QVERIFY(litNear(*gizmo.anchorPixel(camera, handle)));
    QVERIFY(!litNear(Eigen::Vector2f(10, 10)));
  }
};

QTEST_MAIN(BoxGizmoTest)
#include "BoxGizmoTest.moc"
