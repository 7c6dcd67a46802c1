#pragma once
// The walk of 16 pixels down one tree at once in AVX2 (two groups of 8 lanes) (x86-64 CPUs from 2013 on): the
// per-element maths of WalkKernels.h (walkStep) on 8 lanes, with gathers for the nodes
// and the feature planes. Every operation is the scalar one lane by lane (IEEE float
// multiply, divide and compare, truncating conversions, integer sums modulo 2^32), so it
// reaches the same nodes; DetectorTest compares the two.

#include "detect/WalkKernels.h"

namespace hf::detect::detail {

inline constexpr int kSimdLanes = 16;

/// True when this build and CPU can run walkLanesSimd.
bool cpuHasSimdWalk();

/// walkTree for the pixels (x[l], y) of depth depth[l], l < 16, into node[l]; lanes without
/// depth (depth <= 0) are left at node 0.
void walkLanesSimd(const kernels::WalkNode* nodes,  // [nodeCount]
                   const forest::FeatureImagesView& images, const int* x, int y, const float* depth, int* node);

}  // namespace hf::detect::detail
