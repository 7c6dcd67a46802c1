#pragma once
// The values that travel between the window (GUI thread) and its engine worker (worker
// thread) through queued signals: requests going in, immutable results coming out.
// Results are shared_ptr<const ...>, so a snapshot is copied once, on the worker, and
// then read by any number of widgets without copies or locks.

#include <QMetaType>
#include <QString>
#include <cstdint>
#include <memory>
#include <optional>

#include "hf/annotate/BoxesFile.h"
#include "hf/core/Error.h"
#include "hf/core/Intrinsics.h"
#include "hf/core/Pose.h"
#include "hf/fusion/RaycastImages.h"
#include "hf/session/AnnotationSession.h"

namespace hf::ui {

using SnapshotPtr = std::shared_ptr<const session::AnnotationSnapshot>;
using RenderPtr = std::shared_ptr<const fusion::RaycastImages>;

/// What to open: a source and, optionally, a project and boxes to start from.
struct OpenRequest {
  /// Folder, .oni, "openni[:uri]", "synth:<preset>[/<sequence>]" or "<scene>.json[/<sequence>]";
  /// empty: the project's source.
  QString location;
  QString projectPath;                      ///< an annotation project file; empty: a new project over `location`
  QString boxesPath;                        ///< a boxes.json whose boxes hold from frame 0; empty: none
  QString device = QStringLiteral("auto");  ///< "cpu", "cuda", "cuda:N" or "auto"
  bool groundTruthPoses = false;            ///< integrate at the source's ground-truth poses instead of tracking
  std::optional<Intrinsics> intrinsics;     ///< the project's intrinsics instead of the source's
  std::int64_t maxFrames = 0;               ///< frames to read at most; 0: all
  /// Synthetic presets: frames per sequence and image size (0: the preset's own).
  int presetFrames = 0;
  int presetWidth = 0, presetHeight = 0;
};

/// What was opened, for the status bar and the source panel.
struct SourceInfo {
  QString location;
  QString kind;                            ///< io::toString(SourceKind)
  std::optional<std::int64_t> frameCount;  ///< nullopt for a live device
  Intrinsics intrinsics;                   ///< the ones the session uses
  bool projectIntrinsics = false;          ///< set by the project, not the source's own
  bool hasGroundTruth = false;
  bool groundTruthPoses = false;
  QString device;             ///< Device::toString
  QString deviceDescription;  ///< Device::describe
  OpenRequest request;        ///< what was asked, to reopen with changes
};

/// The worker's playback figures, sent with each snapshot.
struct PlaybackStats {
  double framesPerSecond = 0.0;  ///< frames the engine processed per second (not the display's)
  std::int64_t stepped = 0;      ///< frames processed since opening
  std::int64_t dropped = 0;      ///< of those, frames the display skipped because it was busy
  bool playing = false;
};

/// A free-view render of the model.
struct RenderRequest {
  Pose worldFromCamera = Pose::Identity();
  Intrinsics intrinsics;
  std::uint64_t id = 0;  ///< echoed back, so a view can tell its newest request
};

/// Where the model can be: T_world_volume (corner voxel at the origin) and the edge (metres).
struct VolumeInfo {
  Pose worldFromVolume = Pose::Identity();
  float size = 0.0f;
};

/// One-click placement at pixel (u, v) of the current frame (its model view).
struct PlaceRequest {
  int u = 0, v = 0;
  int classId = 1;
  float sizeX = 0.5f, sizeY = 0.5f, sizeZ = 0.9f;  ///< metres
  int id = 0;                                      ///< 0: the next free id
};

/// One-click placement at pixel (u, v) of any view of the model (the RGB view's camera or
/// a free viewpoint): the model is rendered from that camera and the box placed on the
/// supporting plane there, without adding it to the session (it starts as a draft).
struct PlaceInViewRequest {
  Pose worldFromCamera = Pose::Identity();
  Intrinsics intrinsics;
  float u = 0.0f, v = 0.0f;  ///< pixel of that view
  int classId = 1;
  int id = 1;  ///< the id the box gets
};

/// Registers the types above for queued connections; call once before connecting.
void registerEngineTypes();

}  // namespace hf::ui

Q_DECLARE_METATYPE(hf::ui::SnapshotPtr)
Q_DECLARE_METATYPE(hf::ui::RenderPtr)
Q_DECLARE_METATYPE(hf::ui::OpenRequest)
Q_DECLARE_METATYPE(hf::ui::SourceInfo)
Q_DECLARE_METATYPE(hf::ui::PlaybackStats)
Q_DECLARE_METATYPE(hf::ui::RenderRequest)
Q_DECLARE_METATYPE(hf::ui::VolumeInfo)
Q_DECLARE_METATYPE(hf::ui::PlaceRequest)
Q_DECLARE_METATYPE(hf::ui::PlaceInViewRequest)
Q_DECLARE_METATYPE(hf::annotate::WorldBox)
Q_DECLARE_METATYPE(hf::annotate::PlacementResult)
Q_DECLARE_METATYPE(hf::session::WriterStatus)
Q_DECLARE_METATYPE(hf::ErrorKind)
