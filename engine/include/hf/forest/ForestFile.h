#pragma once
// tree-<n>.json.gz: one trained tree as gzip-compressed JSON (rapidjson + zlib, as
// CURFIL wrote them), written atomically. Format (docs/forest.md):
//
//   {"format":"houghfusion-tree","version":1,"tree":n,"classCount":C,
//    "parameters":{ every TrainingParameters field, io::writeParameters of trainingSchema() },
//    "voteCube":{"bins":8,"size_m":1.0},"orientation":{"bins":11},
//    "nodes":[[depth,left,statistics,threshold,type,channel1,channel2,
//              o1x,o1y,r1x,r1y,o2x,o2y,r2x,r2y], ...],        // breadth first, root first
//    "statistics":[{"classes":[counts per class],
//                   "votes":[bin,count,bin,count,...],
//                   "orientations":[bin,count,...]}, ...]}
//
// Units: offsets and half-extents in pixel·metres, thresholds in metres (depth) or
// channel units (colour), vote bins over the cube centred on the pixel (metres, camera
// frame), orientation bins over qx, qy, qz of T_camera_object with qw >= 0.
// Thresholds are written in shortest round-trip form, so a round trip is exact.
// Reading a truncated, corrupt, foreign or inconsistent file throws hf::Error naming
// the file and the problem.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "hf/forest/TreeModel.h"

namespace hf::forest {

/// JSON text of a tree (uncompressed).
std::string treeToJson(const Tree& tree);
/// Parses JSON text of a tree; errors start with `name`.
Tree treeFromJson(std::string_view text, const std::string& name);

/// Writes tree-<n>.json.gz-style gzip JSON atomically to `path`.
void writeTreeFile(const std::filesystem::path& path, const Tree& tree);
/// Reads a .json.gz (or plain .json) tree file.
Tree readTreeFile(const std::filesystem::path& path);

/// File name of tree n: "tree-<n>.json.gz".
std::string treeFileName(int index);
/// Writes every tree as folder/tree-<index>.json.gz (creating the folder).
void writeForest(const std::filesystem::path& folder, const std::vector<Tree>& trees);
/// Writes the trees as the whole forest at `folder`: into stagingFolder(folder) first,
/// moved into place once every file is written, so a failure leaves no half forest (and
/// no staging folder) and an existing forest at `folder` untouched. A new folder appears
/// at once; into an existing one the trees move file by file, and its tree-<n>.json.gz
/// files that are not part of the new forest are removed (other files stay).
void replaceForest(const std::filesystem::path& folder, const std::vector<Tree>& trees);
/// Where replaceForest stages `folder`: ".<name>.staging-<process id>" beside it.
std::filesystem::path stagingFolder(const std::filesystem::path& folder);
/// Reads the given tree files, or every tree-*.json.gz of a folder (sorted by n).
std::vector<Tree> readForest(const std::vector<std::filesystem::path>& filesOrFolder);

}  // namespace hf::forest
