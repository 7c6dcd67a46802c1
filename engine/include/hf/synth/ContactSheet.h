#pragma once
// A contact sheet of a generated benchmark, for checking it by eye: one row per chosen
// sequence, showing a frame's sensor colour, sensor depth (colour-coded, black = no
// depth), ground-truth depth and the instance mask over the noise-free colour.

#include <filesystem>

#include "hf/core/Image.h"
#include "hf/core/PixelTypes.h"

namespace hf::synth {

struct ContactSheetOptions {
  int rows = 6;              ///< sequences shown (spread over all of them)
  int thumbnailWidth = 240;  ///< pixels per image
  double frameFraction = 0.5;  ///< which frame of each sequence, 0 = first, 1 = last
};

/// The sheet of a folder written by writeSyntheticDataset (OUT with tum/ and dataset/);
/// throws hf::Error naming the folder when it holds no sequences.
Image<Rgb8> makeContactSheet(const std::filesystem::path& out, const ContactSheetOptions& options = {});

/// A depth colour code: near red through yellow, green and cyan to far blue over
/// [nearMetres, farMetres]; 0 (no depth) is black.
Rgb8 depthColour(float metres, float nearMetres = 0.5f, float farMetres = 5.0f);

}  // namespace hf::synth
