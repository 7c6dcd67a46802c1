#pragma once
// The values that travel between the window and its detection worker through queued
// signals: what to open going in; what was opened and each frame detected coming out.
// A frame is a shared_ptr<const DetectionFrame>, copied once on the worker and then read
// by every view without copies or locks.

#include <QMetaType>
#include <QString>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "hf/core/Error.h"
#include "hf/core/Image.h"
#include "hf/detect/Detection.h"
#include "hf/detect/Detector.h"
#include "hf/session/DetectionSession.h"
#include "ui/engine/EngineTypes.h"

namespace hf::ui {

/// What the Detect mode opens: a forest folder and a source to detect in.
struct DetectOpenRequest {
  QString forest;    ///< a folder of tree-*.json.gz (or one tree file)
  QString location;  ///< any source session::openSource opens (folder, .oni, openni[:uri], synth:<preset>)
  QString device = QStringLiteral("auto");  ///< "cpu", "cuda", "cuda:N" or "auto"
  /// Synthetic presets: frames per sequence and image size (0: the preset's own).
  int presetFrames = 0;
  int presetWidth = 0, presetHeight = 0;
  std::int64_t maxFrames = 0;  ///< frames to read at most; 0: all
  /// A dataset whose annotations give each class's box size (detect::classBoxSizesFromDataset);
  /// empty: DetectorOptions::defaultBoxSize.
  QString boxesDataset;
};

/// The Hough cells the 3D view draws: those at or above `threshold` (normalised mass).
struct HoughCellRequest {
  bool on = false;
  float threshold = 0.0005f;
  int maxCells = 50000;
};

/// One frame detected: the session's snapshot with the depth it was detected in (for the
/// object masks) and, when the 3D Hough view asks, the cells above its threshold.
struct DetectionFrame {
  session::DetectionSnapshot snapshot;
  Image<float> depth;                    ///< metres, 0 = none; the frame the snapshot is of
  std::vector<detect::HoughCell> cells;  ///< Detector::houghCellsAbove, when asked for
  std::int64_t cellsAbove = 0;           ///< cells that passed before the cap
  float cellThreshold = 0.0f;            ///< the threshold `cells` were taken at
};
using DetectionFramePtr = std::shared_ptr<const DetectionFrame>;

/// What was opened, and the detector's options as they now stand.
struct DetectionInfo {
  QString forest;
  int trees = 0;
  int classCount = 0;    ///< classes, background included
  int trainedDepth = 0;  ///< the deepest level the trees were trained to
  QString location;
  QString kind;  ///< io::toString(SourceKind)
  std::optional<std::int64_t> frameCount;
  QString device;
  detect::DetectorOptions options;
  int depth = 0;                 ///< the resolved depth detected at
  std::int64_t treeUploads = 0;  ///< Detector::treeUploads(): stays 1 while options change
  DetectOpenRequest request;
};

/// The orientation estimate's choice as the controls offer it.
struct OrientationChoice {
  session::OrientationMode mode = session::OrientationMode::Refined;
  float kernelDegrees = 45.0f;
};

/// Registers the types above for queued connections; call once before connecting.
void registerDetectionTypes();

}  // namespace hf::ui

Q_DECLARE_METATYPE(hf::ui::DetectOpenRequest)
Q_DECLARE_METATYPE(hf::ui::HoughCellRequest)
Q_DECLARE_METATYPE(hf::ui::DetectionFramePtr)
Q_DECLARE_METATYPE(hf::ui::DetectionInfo)
Q_DECLARE_METATYPE(hf::ui::OrientationChoice)
