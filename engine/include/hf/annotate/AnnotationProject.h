#pragma once
// The annotation project file (docs/annotate.md, "Project file"): what is annotated
// (the source, its intrinsics), how it is reconstructed (volume, pose source), how
// masks are made, and the boxes with their edits. Edits apply from their first frame
// on, as in the thesis's tool, where editing a box only affects later frames:
//
//   {"version":1,"source":"../tum/lounge-class1-q0-near",
//    "intrinsics":{"fx":525,"fy":525,"cx":319.5,"cy":239.5,"width":640,"height":480},
//    "volume":{"size":2,"voxels":256},            // optional "pose":[tx,ty,tz,qx,qy,qz,qw]
//    "poses":"tracked",                            // or "ground_truth"
//    "mask":{"depth_tolerance":0,"floor_margin":0.015,"min_visible_fraction":0.1,"live_points":true,
//            "fill_gaps":true},
//    "every":1,
//    "edits":[{"first_frame":0,"box":{"id":1,"class":2,"pose":[...],"size":[...]}},
//             {"first_frame":120,"remove":1}]}
//
// Box poses are T_world_object in the world frame of the source's ground truth when it
// has one, else of its first camera; units are metres. The GUI reads and autosaves it;
// writes are atomic.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hf/annotate/BoxesFile.h"
#include "hf/annotate/Mask.h"
#include "hf/core/Intrinsics.h"
#include "hf/core/Pose.h"

namespace hf::annotate {

/// A change to the boxes that holds from `firstFrame` (a source frame index) on.
struct BoxEdit {
  std::int64_t firstFrame = 0;
  /// Set: add the box, or replace the box with its id. Remove: delete box `removeId`.
  enum class Kind { Set, Remove };
  Kind kind = Kind::Set;
  WorldBox box;      ///< for Set
  int removeId = 0;  ///< for Remove
};

struct VolumeSettings {
  float size = 2.0f;  ///< edge length of the TSDF cube, metres (thesis -ms)
  int voxels = 256;   ///< voxels per side (thesis -vs)
  std::optional<Pose> pose;  ///< T_world_volume; absent: chosen by the annotator
};

struct ProjectMaskSettings {
  float depthTolerance = 0.0f;      ///< metres; 0: off
  float floorMargin = 0.015f;       ///< metres
  float minVisibleFraction = 0.1f;  ///< objects seen less are left out of a frame
  bool labelLivePoints = true;      ///< live points inside a box label their pixels too (MaskOptions)
  bool fillGaps = true;             ///< pixels without evidence take their neighbours' label (MaskOptions)
  int gapNeighbours = kDefaultGapNeighbours;  ///< labelled neighbours (of 8) that fill a gap, 1..8 (MaskOptions)
  bool liveSupport = true;          ///< the live depth vetoes model hits it contradicts (MaskOptions)
};

struct ProjectTrackingSettings {
  /// FusionOptions::photometricWeight: the colour images' intensities join the depth in
  /// tracking, which holds an orbit about one object on a floor that depth alone loses
  /// (docs/fusion.md). 0 for sources whose colour is not registered to depth.
  float photometricWeight = 0.01f;
};

struct AnnotationProject {
  std::string source;  ///< path of the source as given (relative paths: to the project's folder)
  std::optional<Intrinsics> intrinsics;  ///< absent: the source's
  VolumeSettings volume;
  bool useGroundTruthPoses = false;  ///< "poses": "ground_truth" instead of "tracked"
  ProjectMaskSettings mask;
  ProjectTrackingSettings tracking;
  int every = 1;  ///< annotate every n-th frame
  std::vector<BoxEdit> edits;  ///< in the order they were made

  /// The boxes that hold at source frame `frame`: every edit with firstFrame <= frame,
  /// applied in list order.
  std::vector<WorldBox> boxesAt(std::int64_t frame) const;
  /// Records an edit that sets (adds or replaces) a box from `firstFrame` on. An earlier
  /// edit of the same box at the same first frame is dropped: the new one overrides it at
  /// every frame it applied to, so a dragged box leaves one edit, not one per move.
  void setBox(std::int64_t firstFrame, const WorldBox& box);
  /// Records an edit that removes box `id` from `firstFrame` on (dropping an earlier edit
  /// of that box at that frame, as setBox does).
  void removeBox(std::int64_t firstFrame, int id);
  /// One more than the highest box id any edit names (1 for none).
  int nextFreeId() const;
  /// Throws hf::Error starting with `context` for a bad setting or box.
  void validate(const std::string& context) const;
};

/// JSON text of a project.
std::string projectToJson(const AnnotationProject& project);
/// Parses project text; errors start with `name` and name the field.
AnnotationProject parseProjectJson(std::string_view text, const std::string& name);
/// Writes the project atomically (validated first).
void writeProjectFile(const std::filesystem::path& path, const AnnotationProject& project);
/// Reads a project; a relative source is resolved against the file's folder.
AnnotationProject readProjectFile(const std::filesystem::path& path);

}  // namespace hf::annotate
