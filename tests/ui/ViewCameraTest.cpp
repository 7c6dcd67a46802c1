// The model view's camera maths, without a display: orbiting and panning keep the pivot
// on its pixel, zoom moves along the line to the pivot, fit and the standard views put
// the whole volume in view, looking the way their names say.
#include <QtTest>
#include <cmath>

#include "ui/views/ViewCamera.h"

using namespace hf;
using namespace hf::ui;

namespace {

constexpr int kWidth = 320, kHeight = 240;

ViewCamera someCamera() {
  ViewCamera camera;
  camera.up = Eigen::Vector3f(0, 0, 1);
  camera.worldFromCamera = lookAt(Eigen::Vector3f(2.0f, -1.5f, 1.2f), Eigen::Vector3f(0.3f, 0.2f, 0.4f), camera.up);
  camera.pivot = Eigen::Vector3f(0.3f, 0.2f, 0.4f);
  return camera;
}

Eigen::Vector2f pixelOf(const ViewCamera& camera, const Eigen::Vector3f& point) {
  float u = 0, v = 0;
  const bool inFront = projectToView(camera, viewIntrinsics(camera, kWidth, kHeight), point, u, v);
  if (!inFront) return Eigen::Vector2f(NAN, NAN);
  return {u, v};
}

// True when all eight corners of the cube are in front of the camera and inside the image.
bool cubeInView(const ViewCamera& camera, const Pose& worldFromVolume, float size) {
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3f corner = worldFromVolume * (size * Eigen::Vector3f(i & 1, (i >> 1) & 1, (i >> 2) & 1));
    const Eigen::Vector2f p = pixelOf(camera, corner);
    if (!(p.x() >= 0 && p.y() >= 0 && p.x() <= kWidth - 1 && p.y() <= kHeight - 1)) return false;
  }
  return true;
}

Pose someVolume() {
  Pose pose = Pose::Identity();
  pose.linear() = Eigen::AngleAxisf(0.3f, Eigen::Vector3f::UnitZ()).toRotationMatrix();
  pose.translation() = Eigen::Vector3f(-1.0f, -0.5f, -0.2f);
  return pose;
}

}  // namespace

class ViewCameraTest : public QObject {
  Q_OBJECT
 private slots:
  void lookAtLooksAtTheTargetWithUpAtTheImageTop() {
    const Pose pose = lookAt(Eigen::Vector3f(1, 2, 3), Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(0, 0, 1));
    QVERIFY(pose.linear().isUnitary(1e-5f));
    QVERIFY(std::abs(pose.linear().determinant() - 1.0f) < 1e-5f);
    const Eigen::Vector3f forward = pose.linear().col(2);
    QVERIFY((forward - Eigen::Vector3f(-1, -2, -3).normalized()).norm() < 1e-5f);
    QVERIFY(imageUp(pose).z() > 0);  // the image's up leans towards the world's up
  }

  void orbitKeepsThePivotOnItsPixel() {
    const ViewCamera camera = someCamera();
    const Eigen::Vector2f before = pixelOf(camera, camera.pivot);
    for (const auto& [yaw, pitch] : {std::pair{0.4f, 0.0f}, {0.0f, -0.3f}, {-1.2f, 0.7f}}) {
      const ViewCamera moved = orbit(camera, yaw, pitch);
      QVERIFY((pixelOf(moved, camera.pivot) - before).norm() < 1e-3f);
      QVERIFY((moved.worldFromCamera.translation() - camera.worldFromCamera.translation()).norm() > 0.1f);
      // The distance to the pivot stays.
      QVERIFY(std::abs((moved.worldFromCamera.translation() - camera.pivot).norm() -
                       (camera.worldFromCamera.translation() - camera.pivot).norm()) < 1e-4f);
    }
  }

  void yawTurnsAboutTheWorldsUp() {
    const ViewCamera camera = someCamera();
    const ViewCamera moved = orbit(camera, 0.5f, 0.0f);
    // Height above the pivot along up is unchanged by a pure yaw.
    QVERIFY(std::abs(moved.worldFromCamera.translation().z() - camera.worldFromCamera.translation().z()) < 1e-4f);
  }

  void panKeepsThePivotOnItsPixelAndMovesTheScene() {
    const ViewCamera camera = someCamera();
    const Intrinsics k = viewIntrinsics(camera, kWidth, kHeight);
    const Eigen::Vector3f fixedPoint = camera.pivot;
    const Eigen::Vector2f before = pixelOf(camera, fixedPoint);
    const ViewCamera moved = pan(camera, k, 20.0f, -10.0f);
    QVERIFY((pixelOf(moved, moved.pivot) - before).norm() < 1e-3f);
    // A world point at the pivot's depth follows the mouse by the drag.
    const Eigen::Vector2f after = pixelOf(moved, fixedPoint);
    QVERIFY(std::abs(after.x() - before.x() - 20.0f) < 0.05f);
    QVERIFY(std::abs(after.y() - before.y() + 10.0f) < 0.05f);
  }

  void zoomMovesAlongTheLineToThePivot() {
    const ViewCamera camera = someCamera();
    const float distance = (camera.worldFromCamera.translation() - camera.pivot).norm();
    const ViewCamera closer = zoom(camera, 0.5f);
    QVERIFY(std::abs((closer.worldFromCamera.translation() - camera.pivot).norm() - 0.5f * distance) < 1e-4f);
    QVERIFY((pixelOf(closer, camera.pivot) - pixelOf(camera, camera.pivot)).norm() < 1e-3f);
    const ViewCamera clamped = zoom(camera, 1e-6f, 0.1f);
    QVERIFY(std::abs((clamped.worldFromCamera.translation() - camera.pivot).norm() - 0.1f) < 1e-4f);
  }

  void withPivotLeavesTheCameraWhereItIs() {
    const ViewCamera camera = someCamera();
    const ViewCamera picked = withPivot(camera, Eigen::Vector3f(1, 1, 0));
    QVERIFY(picked.worldFromCamera.isApprox(camera.worldFromCamera));
    QCOMPARE(picked.pivot, Eigen::Vector3f(1, 1, 0));
    // Orbiting now keeps the picked point on its pixel.
    const Eigen::Vector2f before = pixelOf(picked, picked.pivot);
    QVERIFY((pixelOf(orbit(picked, 0.3f, 0.2f), picked.pivot) - before).norm() < 1e-3f);
  }

  void fitPutsTheWholeVolumeInView() {
    ViewCamera camera = someCamera();
    camera.worldFromCamera.translation() = Eigen::Vector3f(30, -20, 10);  // far off, volume tiny or out of view
    const Pose volume = someVolume();
    QVERIFY(!cubeInView(zoom(camera, 0.01f), volume, 2.0f));
    const ViewCamera fitted = fitToVolume(camera, volume, 2.0f, kWidth, kHeight);
    QVERIFY(cubeInView(fitted, volume, 2.0f));
    QVERIFY((fitted.pivot - volume * Eigen::Vector3f(1, 1, 1)).norm() < 1e-4f);
    // Not absurdly far: the cube's bounding sphere touches the narrower field of view.
    const Intrinsics k = viewIntrinsics(fitted, kWidth, kHeight);
    const float halfFov = std::atan(0.5f * kHeight / k.fy);
    const float expected = std::sqrt(3.0f) / std::sin(halfFov);
    QVERIFY(std::abs((fitted.worldFromCamera.translation() - fitted.pivot).norm() - expected) < 1e-3f);
  }

  void standardViewsLookDownFromTheFrontAndFromTheSide() {
    const ViewCamera camera = someCamera();
    const Pose volume = someVolume();
    const Eigen::Vector3f forward(1, 1, -0.5f);  // the first camera's direction, tilted down
    const ViewCamera top = standardView(StandardView::Top, camera, volume, 2.0f, forward, kWidth, kHeight);
    const ViewCamera front = standardView(StandardView::Front, camera, volume, 2.0f, forward, kWidth, kHeight);
    const ViewCamera side = standardView(StandardView::Side, camera, volume, 2.0f, forward, kWidth, kHeight);
    auto direction = [](const ViewCamera& c) { return Eigen::Vector3f(c.worldFromCamera.linear().col(2)); };
    QVERIFY((direction(top) - Eigen::Vector3f(0, 0, -1)).norm() < 1e-4f);
    QVERIFY((direction(front) - Eigen::Vector3f(1, 1, 0).normalized()).norm() < 1e-4f);
    QVERIFY(std::abs(direction(side).dot(direction(front))) < 1e-4f);
    QVERIFY(std::abs(direction(side).z()) < 1e-4f);
    for (const ViewCamera* c : {&top, &front, &side}) {
      QCOMPARE(c->fovYDegrees, kStandardViewFovDegrees);
      QVERIFY(cubeInView(*c, volume, 2.0f));
    }
    QVERIFY(imageUp(front.worldFromCamera).z() > 0.99f);  // upright
  }
};

QTEST_APPLESS_MAIN(ViewCameraTest)
#include "ViewCameraTest.moc"
