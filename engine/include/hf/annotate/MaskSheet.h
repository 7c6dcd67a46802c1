#pragma once
// Pictures for checking annotations by eye: a mask laid over its colour image (each id
// in its own colour, box outlines optional), and a contact sheet of a dataset folder's
// frames with their masks over colour.

#include <cstdint>
#include <filesystem>
#include <vector>

#include "hf/core/Image.h"
#include "hf/core/PixelTypes.h"

namespace hf::annotate {

/// The colour an object id is drawn in (8 distinct colours, repeating).
Rgb8 maskIdColour(std::uint16_t id);

/// `color` with the pixels of each mask id blended (by `alpha`) with its colour and the
/// mask's outlines drawn solid.
Image<Rgb8> overlayMask(const Image<Rgb8>& color, const Image<std::uint16_t>& mask, float alpha = 0.5f);

struct MaskSheetOptions {
  int columns = 4;
  int rows = 3;              ///< tiles: columns x rows frames spread evenly over the dataset
  int thumbnailWidth = 200;  ///< pixels per tile
  bool skipFramesWithoutObjects = true;  ///< choose among the frames with at least one object
};

/// A contact sheet of a dataset folder: frames spread evenly over it, each its colour with its
/// mask overlaid. Throws hf::Error naming the folder when it holds no frames.
Image<Rgb8> makeMaskSheet(const std::filesystem::path& dataset, const MaskSheetOptions& options = {});

}  // namespace hf::annotate
