// The key map is Appendix A of the thesis, and the input dispatch does what each key
// and drag says there.
#include <QSignalSpy>
#include <QtTest>
#include <cmath>

#include "AnnotationTestSupport.h"
#include "ui/annotation/AnnotationInput.h"
#include "ui/annotation/AnnotationKeyMap.h"

using namespace hf;
using namespace hf::ui;
using A = AnnotationAction;

Q_DECLARE_METATYPE(hf::ui::AnnotationAction)

namespace {
constexpr float kDegree = 3.14159265358979f / 180.0f;

// The turn (radians, signed) of `after` relative to `before` about object axis `axis`.
float turnAbout(const BoxShape& before, const BoxShape& after, int axis) {
  const Eigen::AngleAxisf turn(after.worldFromObject.linear() * before.worldFromObject.linear().transpose());
  return turn.angle() * turn.axis().dot(shapeAxis(before, axis));
}
}  // namespace

class AnnotationKeyMapTest : public QObject {
  Q_OBJECT
 private slots:
  // Appendix A, as written there (Shift-s and Shift-d are this tool's additions).
  void keysAreAppendixA_data() {
    QTest::addColumn<int>("key");
    QTest::addColumn<int>("modifiers");
    QTest::addColumn<hf::ui::AnnotationAction>("action");
    const int shift = int(Qt::ShiftModifier);
    QTest::newRow("+ class up (Shift on the keyboard)") << int(Qt::Key_Plus) << shift << A::ClassUp;
    QTest::newRow("+ class up (keypad)") << int(Qt::Key_Plus) << int(Qt::KeypadModifier) << A::ClassUp;
    QTest::newRow("- class down") << int(Qt::Key_Minus) << 0 << A::ClassDown;
    QTest::newRow("r object ready") << int(Qt::Key_R) << 0 << A::ObjectReady;
    QTest::newRow("o next object") << int(Qt::Key_O) << 0 << A::NextObject;
    QTest::newRow("O previous object") << int(Qt::Key_O) << shift << A::PreviousObject;
    QTest::newRow("x delete") << int(Qt::Key_X) << 0 << A::DeleteObject;
    QTest::newRow("w x-axis") << int(Qt::Key_W) << 0 << A::RotateXMinus;
    QTest::newRow("s x-axis") << int(Qt::Key_S) << 0 << A::RotateXPlus;
    QTest::newRow("a y-axis") << int(Qt::Key_A) << 0 << A::RotateYPlus;
    QTest::newRow("d y-axis") << int(Qt::Key_D) << 0 << A::RotateYMinus;
    QTest::newRow("Shift-w z-axis") << int(Qt::Key_W) << shift << A::RotateZMinus;
    QTest::newRow("Shift-a z-axis") << int(Qt::Key_A) << shift << A::RotateZPlus;
    QTest::newRow("Shift-s z-axis (added)") << int(Qt::Key_S) << shift << A::RotateZPlus;
    QTest::newRow("Shift-d z-axis (added)") << int(Qt::Key_D) << shift << A::RotateZMinus;
    QTest::newRow("n new object (added)") << int(Qt::Key_N) << 0 << A::NewObject;
    QTest::newRow("left arrow") << int(Qt::Key_Left) << 0 << A::ViewLeft;
    QTest::newRow("right arrow") << int(Qt::Key_Right) << 0 << A::ViewRight;
    QTest::newRow("up arrow") << int(Qt::Key_Up) << 0 << A::ViewUp;
    QTest::newRow("down arrow") << int(Qt::Key_Down) << 0 << A::ViewDown;
  }
  void keysAreAppendixA() {
    QFETCH(int, key);
    QFETCH(int, modifiers);
    QFETCH(hf::ui::AnnotationAction, action);
    const auto found = actionForKey(key, Qt::KeyboardModifiers(modifiers));
    QVERIFY(found.has_value());
    QCOMPARE(*found, action);
  }

  void theTableHasNoOtherKeys() {
    QCOMPARE(int(annotationKeyBindings().size()), 19);  // the 20 rows above less the keypad variant
    for (const KeyBinding& binding : annotationKeyBindings()) QVERIFY(std::strlen(binding.appendix) > 0);
  }

  void rotationPairsTurnOppositeWays() {
    for (auto [plus, minus, axis] : {std::tuple{A::RotateXPlus, A::RotateXMinus, 0},
                                     std::tuple{A::RotateYPlus, A::RotateYMinus, 1},
                                     std::tuple{A::RotateZPlus, A::RotateZMinus, 2}}) {
      QCOMPARE(rotationOf(plus)->first, axis);
      QCOMPARE(rotationOf(minus)->first, axis);
      QCOMPARE(rotationOf(plus)->second, kRotationStepDegrees);
      QCOMPARE(rotationOf(minus)->second, -kRotationStepDegrees);
    }
  }

  void controlAndAltKeysAreLeftToTheWindow() {
    QVERIFY(!actionForKey(Qt::Key_S, Qt::ControlModifier));
    QVERIFY(!actionForKey(Qt::Key_Z, Qt::ControlModifier));
    QVERIFY(!actionForKey(Qt::Key_R, Qt::AltModifier));
    QVERIFY(!actionForKey(Qt::Key_Q, Qt::NoModifier));
  }

  void mouseIsAppendixA() {
    QCOMPARE(mouseModeFor(Qt::LeftButton, Qt::NoModifier), MouseMode::TranslateXY);
    QCOMPARE(mouseModeFor(Qt::LeftButton, Qt::ControlModifier), MouseMode::TranslateZ);
    QCOMPARE(mouseModeFor(Qt::MiddleButton, Qt::NoModifier), MouseMode::ScaleXY);
    QCOMPARE(mouseModeFor(Qt::MiddleButton, Qt::ControlModifier), MouseMode::ScaleZ);
    QCOMPARE(mouseModeFor(Qt::RightButton, Qt::NoModifier), MouseMode::None);
    QCOMPARE(int(annotationMouseBindings().size()), 4);
  }

  void everyModeHasItsOwnCursorAndPlacingIsACrosshair() {
    QCOMPARE(cursorFor(MouseMode::PlaceObject), Qt::CrossCursor);
    const MouseMode modes[] = {MouseMode::None, MouseMode::TranslateXY, MouseMode::TranslateZ, MouseMode::ScaleXY,
                               MouseMode::ScaleZ, MouseMode::PlaceObject};
    for (MouseMode a : modes)
      for (MouseMode b : modes)
        if (a != b) QVERIFY(cursorFor(a) != cursorFor(b));
  }

  void keysEditTheSelectedBox() {
    BoxDocument document;
    AnnotationInput input(&document);
    const int first = document.addBox(test::makeBox(0), false);
    const int second = document.addBox(test::makeBox(0), false);
    QVERIFY(input.keyPress(Qt::Key_R, Qt::NoModifier, false));
    QVERIFY(document.find(second)->ready);
    QVERIFY(!document.find(first)->ready);
    input.keyPress(Qt::Key_O, Qt::NoModifier, false);
    QCOMPARE(document.selectedId(), first);
    input.keyPress(Qt::Key_O, Qt::ShiftModifier, false);
    QCOMPARE(document.selectedId(), second);
    input.keyPress(Qt::Key_X, Qt::NoModifier, false);
    QVERIFY(!document.find(second));
    input.keyPress(Qt::Key_Plus, Qt::ShiftModifier, false);
    QCOMPARE(document.currentClass(), 2);
    input.keyPress(Qt::Key_Minus, Qt::NoModifier, false);
    QCOMPARE(document.currentClass(), 1);
  }

  void aHeldRotationKeyIsOneCommandOfItsSteps() {
    BoxDocument document;
    AnnotationInput input(&document);
    const int id = document.addBox(test::makeBox(0), true);
    const BoxShape before = BoxShape::of(document.find(id)->box);
    input.keyPress(Qt::Key_A, Qt::ShiftModifier, false);
    for (int i = 0; i < 4; ++i) input.keyPress(Qt::Key_A, Qt::ShiftModifier, true);
    input.keyRelease(Qt::Key_A, false);
    QCOMPARE(document.undoStack()->count(), 2);
    const BoxShape after = BoxShape::of(document.find(id)->box);
    QVERIFY(std::abs(turnAbout(before, after, 2) - 5 * kRotationStepDegrees * kDegree) < 1e-4f);
    input.keyPress(Qt::Key_W, Qt::NoModifier, false);  // a new press: a new command
    input.keyRelease(Qt::Key_W, false);
    QCOMPARE(document.undoStack()->count(), 3);
    QVERIFY(std::abs(turnAbout(after, BoxShape::of(document.find(id)->box), 0) + kRotationStepDegrees * kDegree) <
            1e-4f);
  }

  void newObjectShowsACrosshairAndTheClickAsksForAPlacement() {
    BoxDocument document;
    AnnotationInput input(&document);
    QSignalSpy cursors(&input, &AnnotationInput::cursorChanged);
    QSignalSpy places(&input, &AnnotationInput::placeRequested);
    document.incrementClass();
    input.keyPress(Qt::Key_N, Qt::NoModifier, false);
    QCOMPARE(input.cursor(), Qt::CrossCursor);
    QCOMPARE(cursors.last().at(0).value<Qt::CursorShape>(), Qt::CrossCursor);
    const PinholeCamera camera;
    QVERIFY(input.mousePress(camera, Eigen::Vector2f(320, 200), Qt::LeftButton, Qt::NoModifier));
    QCOMPARE(places.count(), 1);
    QCOMPARE(places.at(0).at(0).toPointF(), QPointF(320, 200));
    QCOMPARE(places.at(0).at(1).toInt(), 2);
    QCOMPARE(input.cursor(), Qt::ArrowCursor);
  }

  void leftDragMovesInTheBasePlaneAndIsOneCommand() {
    BoxDocument document;
    AnnotationInput input(&document);
    const int id = document.addBox(test::makeBox(0), true);
    // Looking along +y at the box from 3 m: screen right is world +x, screen up is "away" (+y).
    const PinholeCamera camera = test::lookAt({0, -3, 0.4f}, {0, 0, 0.4f}, {0, 0, 1});
    const Eigen::Vector2f press(100, 100);  // away from the gizmo
    QVERIFY(input.mousePress(camera, press, Qt::LeftButton, Qt::NoModifier));
    QCOMPARE(input.gizmo().dragging(), false);
    for (int i = 1; i <= 50; ++i) input.mouseMove(camera, press + Eigen::Vector2f(float(i), -float(i) / 2), Qt::LeftButton);
    input.mouseRelease(camera, press + Eigen::Vector2f(50, -25), Qt::LeftButton);
    const Eigen::Vector3f t = document.find(id)->box.worldFromObject.translation();
    QVERIFY((t - Eigen::Vector3f(50 * kTranslateMetresPerPixel, 25 * kTranslateMetresPerPixel, 0)).norm() < 1e-5f);
    QCOMPARE(document.undoStack()->count(), 2);
  }

  void ctrlDragsMoveAndScaleAlongZ() {
    const BoxShape start = BoxShape::of(test::makeBox(1));
    const PinholeCamera camera = test::lookAt({0, -3, 0.4f}, {0, 0, 0.4f}, {0, 0, 1});
    const BoxShape up = applyMouseDrag(MouseMode::TranslateZ, start, camera, {7, -40});
    QVERIFY((up.worldFromObject.translation() - Eigen::Vector3f(0, 0, 40 * kTranslateMetresPerPixel)).norm() < 1e-6f);
    const BoxShape tall = applyMouseDrag(MouseMode::ScaleZ, start, camera, {0, -40});
    QCOMPARE(tall.size.z(), start.size.z() + 40 * kScaleMetresPerPixel);
    QVERIFY(tall.worldFromObject.isApprox(start.worldFromObject));  // the base stays
    const BoxShape wide = applyMouseDrag(MouseMode::ScaleXY, start, camera, {30, 10});
    QCOMPARE(wide.size.x(), start.size.x() + 30 * kScaleMetresPerPixel);
    QCOMPARE(wide.size.y(), start.size.y() - 10 * kScaleMetresPerPixel);
    const BoxShape tiny = applyMouseDrag(MouseMode::ScaleZ, start, camera, {0, 100000});
    QCOMPARE(tiny.size.z(), kMinBoxEdge);
  }

  void arrowKeysTurnTheView() {
    BoxDocument document;
    AnnotationInput input(&document);
    QSignalSpy turns(&input, &AnnotationInput::viewRotateRequested);
    input.keyPress(Qt::Key_Left, Qt::NoModifier, false);
    input.keyPress(Qt::Key_Up, Qt::NoModifier, false);
    QCOMPARE(turns.count(), 2);
    QCOMPARE(turns.at(0).at(0).toFloat(), -kViewRotationStepDegrees);
    QCOMPARE(turns.at(1).at(1).toFloat(), kViewRotationStepDegrees);
  }
};

QTEST_GUILESS_MAIN(AnnotationKeyMapTest)
#include "AnnotationKeyMapTest.moc"
