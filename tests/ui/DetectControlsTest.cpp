// The Detect mode's controls reach the detection session: a slider moved applies from
// the next frame on (threshold, tree depth, stride, orientation), without copying the
// trees again (Detector::treeUploads() stays 1); the worker answers on its own thread
// and the frames carry the depth for the masks and, on request, the Hough pictures.
#include <QComboBox>
#include <QSignalSpy>
#include <QSlider>
#include <QtTest>

#include "DetectUiSupport.h"
#include "ui/detect/DetectPanel.h"
#include "ui/detect/DetectionController.h"

using namespace hf;
using namespace hf::ui;

class DetectControlsTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    registerDetectionTypes();
    forest_ = test::writePatchForest("controls");
  }

  void slidersApplyFromTheNextFrameWithoutATreeUpload() {
    DetectionController detection;
    DetectPanel panel(detection, false);
    QVERIFY(test::openDetection(detection, forest_, QStringLiteral("synth:tiny"), 160, 120, 6));
    QCOMPARE(detection.info()->treeUploads, 1);
    QCOMPARE(panel.thresholdSlider()->value(), 20);  // 0.02, the detector's default
    QCOMPARE(panel.depthSlider()->maximum(), 2);

    // Every pixel of the room votes here, so the windows hold little mass each: start low.
    QSignalSpy changed(&detection, &DetectionController::optionsChanged);
    panel.thresholdSlider()->setValue(1);
    QVERIFY(test::waitForCount(changed, 1));
    const DetectionFramePtr first = test::stepFrame(detection);
    QVERIFY(first);
    QCOMPARE(first->snapshot.threshold, 0.001f);
    QVERIFY(!first->snapshot.found.detections.empty());
    QVERIFY(first->depth.sameSize(first->snapshot.color));  // for the object masks
    QVERIFY(!first->snapshot.houghAlongZ);                  // not asked for

    float strongest = 0.0f;
    for (const detect::Detection& d : first->snapshot.found.detections) strongest = std::max(strongest, d.score);
    const int above = int(std::ceil(strongest * DetectPanel::kThresholdSteps)) + 1;  // above the strongest
    panel.thresholdSlider()->setValue(above);
    QSignalSpy refreshed(&detection, &DetectionController::frameReady);
    QVERIFY(test::waitForCount(changed, 2));
    // Paused, the shown frame is detected again with the new threshold at once.
    QVERIFY(test::waitForCount(refreshed, 1));
    const DetectionFramePtr again = refreshed.first().at(0).value<DetectionFramePtr>();
    QCOMPARE(again->snapshot.frameIndex, first->snapshot.frameIndex);
    QCOMPARE(again->snapshot.threshold, float(above) / DetectPanel::kThresholdSteps);
    const DetectionFramePtr second = test::stepFrame(detection, first->snapshot.frameIndex);
    QVERIFY(second);
    QCOMPARE(second->snapshot.frameIndex, first->snapshot.frameIndex + 1);
    QCOMPARE(second->snapshot.threshold, float(above) / DetectPanel::kThresholdSteps);
    for (const detect::Detection& d : second->snapshot.found.detections)
      QVERIFY(d.score >= second->snapshot.threshold);
    QVERIFY(second->snapshot.found.detections.size() < first->snapshot.found.detections.size());

    panel.depthSlider()->setValue(1);
    panel.strideSlider()->setValue(3);
    panel.orientationBox()->setCurrentIndex(panel.orientationBox()->findData(int(session::OrientationMode::Modal)));
    QVERIFY(test::waitForCount(changed, 5));
    const DetectionFramePtr third = test::stepFrame(detection, second->snapshot.frameIndex);
    QVERIFY(third);
    QCOMPARE(third->snapshot.depth, 1);
    QCOMPARE(third->snapshot.stride, 3);
    QVERIFY(third->snapshot.found.validPixels < first->snapshot.found.validPixels);  // every 3rd pixel
    QCOMPARE(detection.info()->options.refineOrientation, false);
    QCOMPARE(detection.info()->treeUploads, 1);  // no tree went up again
  }

  void aBadValueIsTheEnginesErrorAndChangesNothing() {
    DetectionController detection;
    QVERIFY(test::openDetection(detection, forest_, QStringLiteral("synth:tiny")));
    QSignalSpy failed(&detection, &DetectionController::failed);
    detection.setDepth(7);  // the forest has 2 levels
    QVERIFY(test::waitForCount(failed, 1));
    QVERIFY(failed.first().at(1).toString().contains(QStringLiteral("depth")));
    QCOMPARE(detection.info()->options.depth, 0);
    const DetectionFramePtr frame = test::stepFrame(detection);
    QVERIFY(frame);
    QCOMPARE(frame->snapshot.depth, 2);  // the leaves, as before
  }

  void theHoughPicturesComeOnlyWhenAsked() {
    DetectionController detection;
    detection.setProjections(true);
    HoughCellRequest cells;
    cells.on = true;
    cells.threshold = 0.0001f;
    detection.setCells(cells);
    QVERIFY(test::openDetection(detection, forest_, QStringLiteral("synth:tiny")));
    const DetectionFramePtr frame = test::stepFrame(detection);
    QVERIFY(frame);
    QVERIFY(frame->snapshot.houghAlongZ && frame->snapshot.houghAlongY);
    QVERIFY(!frame->cells.empty());
    for (const detect::HoughCell& cell : frame->cells) QVERIFY(cell.mass >= 0.0001f);
    QCOMPARE(frame->cellThreshold, 0.0001f);
  }

  void aMissingForestIsAnErrorNamingIt() {
    DetectionController detection;
    QSignalSpy failed(&detection, &DetectionController::failed);
    DetectOpenRequest request;
    request.forest = QStringLiteral("/nonexistent/hf-forest");
    request.location = QStringLiteral("synth:tiny");
    request.device = QStringLiteral("cpu");
    detection.open(request);
    QVERIFY(test::waitForCount(failed, 1));
    QVERIFY2(failed.first().at(1).toString().contains(QStringLiteral("/nonexistent/hf-forest")),
             qPrintable(failed.first().at(1).toString()));
    QVERIFY(!detection.isOpen());
  }

 private:
  std::filesystem::path forest_;
};

QTEST_MAIN(DetectControlsTest)
#include "DetectControlsTest.moc"
