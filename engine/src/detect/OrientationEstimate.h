#pragma once
// The orientation of a region from its orientation votes (the second pass's histogram
// over the forest's bins of (qx, qy, qz), qw >= 0).
//
// A bin's centre stands for the rotation q = (qx, qy, qz, sqrt(1 − |q|²)); q and −q are
// the same rotation, and the qw >= 0 convention puts the two halves of one rotation
// with qw ≈ 0 in bins at opposite corners of the histogram. So the modal bin (the
// thesis) under-counts such rotations, and a plain mean of nearby bins mixes in signs.
// The refined estimate treats the bins as points on the rotation sphere instead:
//
//   1. a flat kernel density over rotations: the score of a bin is the vote mass of all
//      bins within `kernelDegrees` of it (rotation angle, |q·q'| >= cos(kernel/2), so
//      q and −q count alike); the start is the best-scored of the heaviest bins;
//   2. mean shift on the sphere: q ← the normalised vote-weighted sum of the bins within
//      the kernel, each with its sign aligned to q (q·q' < 0 → −q'), until it stops.

#include <Eigen/Geometry>
#include <cstdint>

#include "hf/forest/TrainingParameters.h"

namespace hf::detect {

/// The modal bin's rotation; false (identity) when the histogram is empty.
bool modalOrientation(const forest::OrientationGeometry& geometry, const unsigned long long* votes,  // [bins^3]
                      Eigen::Quaternionf& q);

/// The refined rotation (above); false (identity) when the histogram is empty.
bool refinedOrientation(const forest::OrientationGeometry& geometry, const unsigned long long* votes,  // [bins^3]
                        float kernelDegrees, Eigen::Quaternionf& q);

}  // namespace hf::detect
