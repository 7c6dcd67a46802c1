#pragma once
// Shared set-up of the Detect mode's tests: a hand-made forest whose every pixel votes
// 20 cm behind itself (tests/engine/detect/DetectTestSupport.h's split tree) written as
// tree files, frames with flat depth patches, and a detection controller that waits.

#include <QSignalSpy>
#include <QtTest>
#include <filesystem>
#include <string>

#include "../../engine/detect/DetectTestSupport.h"
#include "UiTestSupport.h"
#include "hf/forest/ForestFile.h"
#include "ui/detect/DetectionController.h"

namespace hf::ui::test {

inline detect::test::LeafSpec objectLeaf(int classId) {
  detect::test::LeafSpec leaf;
  leaf.classCounts = {10, 0, 0, 0};
  leaf.classCounts[std::size_t(classId)] = 90;
  leaf.offset = {0.0f, 0.0f, 0.2f};
  leaf.qx = 0.3f;
  return leaf;
}

/// The split tree of the engine's detection tests (depth 2, classes 1..3), as tree files
/// in HF_TEST_TMP/<name>/forest.
inline std::filesystem::path writePatchForest(const std::string& name) {
  const std::filesystem::path folder = freshTempDir(name) / "forest";
  forest::writeForest(folder, {detect::test::splitTree(objectLeaf(3), objectLeaf(1), objectLeaf(2), 0.5f)});
  return folder;
}

/// Opens `location` with the forest for detection and waits for opened(); false on failure.
inline bool openDetection(DetectionController& detection, const std::filesystem::path& forest,
                          const QString& location, int width = 160, int height = 120, int frames = 4) {
  QSignalSpy opened(&detection, &DetectionController::opened);
  DetectOpenRequest request;
  request.forest = QString::fromStdString(forest.string());
  request.location = location;
  request.device = QStringLiteral("cpu");
  request.presetFrames = frames;
  request.presetWidth = width;
  request.presetHeight = height;
  detection.open(request);
  return waitForCount(opened, 1);
}

/// Steps one frame and returns it (null on a time-out). Frames re-detected meanwhile
/// (a paused worker detects the shown frame again after an option change) are passed
/// over: the one returned is the first of a later source frame than `after`.
inline DetectionFramePtr stepFrame(DetectionController& detection, std::int64_t after = -1) {
  QSignalSpy frames(&detection, &DetectionController::frameReady);
  detection.step();
  QElapsedTimer clock;
  clock.start();
  for (int seen = 0; clock.elapsed() < 120000;) {
    if (!waitForCount(frames, seen + 1)) return nullptr;
    const DetectionFramePtr frame = frames.at(seen++).at(0).value<DetectionFramePtr>();
    if (frame->snapshot.frameIndex > after) return frame;
  }
  return nullptr;
}

}  // namespace hf::ui::test
