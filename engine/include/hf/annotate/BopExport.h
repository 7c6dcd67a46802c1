#pragma once
// Export of a dataset folder (docs/architecture.md) to the BOP format (bop.felk.cvut.cz,
// docs/bop_datasets_format.md of the BOP toolkit), one BOP scene per sequence:
//
//   OUT/camera.json                       {"cx","cy","depth_scale","fx","fy","height","width"}
//   OUT/<scene:06d>/scene_camera.json     {"<im>":{"cam_K":[9],"depth_scale":s,"cam_R_w2c":[9],"cam_t_w2c":[3]}}
//   OUT/<scene:06d>/scene_gt.json         {"<im>":[{"cam_R_m2c":[9],"cam_t_m2c":[3],"obj_id":class}]}
//   OUT/<scene:06d>/scene_gt_info.json    {"<im>":[{"bbox_obj","bbox_visib","px_count_all","px_count_valid",
//                                                   "px_count_visib","visib_fract"}]}
//   OUT/<scene:06d>/rgb/<im:06d>.png, depth/<im:06d>.png (uint16, depth in mm = value * depth_scale)
//   OUT/<scene:06d>/mask/<im:06d>_<gt:06d>.png, mask_visib/<im:06d>_<gt:06d>.png (8-bit, 255 = object)
//
// Rotations are row-major, translations in millimetres; obj_id is the object's class
// (one model per class), gt the object's position in its frame's list. cam_R_w2c and
// cam_t_w2c are written when the sequence has camera-poses.txt (hf annotate writes it).
// A dataset holds no object model, so the unoccluded silhouette is not known: mask/ is
// the visible mask, bbox_obj the bounding box of the projected 3D box, px_count_all the
// visible pixels over the visible fraction stored by hf annotate (docs/annotate.md).

#include <cstdint>
#include <filesystem>

#include "hf/core/Progress.h"

namespace hf::annotate {

struct BopExportSummary {
  int scenes = 0;
  std::int64_t images = 0;
  std::int64_t objects = 0;  ///< ground-truth entries over all images
};

/// Exports every sequence of `dataset` into `out` (created; must be empty or absent),
/// then reads the export back and checks it (verifyBopExport). Reports progress per
/// frame and stops with hf::Cancelled when asked. Throws hf::Error naming the file.
BopExportSummary exportBop(const std::filesystem::path& dataset, const std::filesystem::path& out,
                           const Progress& progress = Progress());

/// Reads a BOP export back: every scene's three JSON files parse, name the same
/// images, every image file and mask exists with the right size, and every
/// mask_visib's pixel count equals px_count_visib. Throws hf::Error naming the file.
BopExportSummary verifyBopExport(const std::filesystem::path& out);

/// The camera poses a dataset sequence may hold (T_world_camera, TUM layout with the
/// frame index in place of the timestamp).
inline constexpr const char* kCameraPosesFileName = "camera-poses.txt";

}  // namespace hf::annotate
