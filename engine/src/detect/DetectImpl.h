#pragma once
// The passes of detection written once against parallelFor<B> (one element = one
// pixel of one tree); DetectCPU.cpp and DetectCUDA.cu instantiate them.

#include "detect/DetectKernels.h"
#include "detect/WalkKernels.h"
#include "hf/core/ParallelFor.h"

namespace hf::detect::detail {

/// Votes with integer atomics into one shared grid (CUDA; the CPU with many threads).
template <Backend B>
void voteImpl(const kernels::ForestView& forest, const forest::FeatureImagesView& images, const kernels::VoteParams& p,
              std::int32_t* reached,  // [trees, stridedHeight, stridedWidth]
              kernels::u64* grid) {   // [nz, ny, nx], zeroed
  const std::int64_t n = p.pixelsPerTree() * forest.treeCount;
  const kernels::AtomicGridAdd add{grid};
  parallelFor<B>(n, [=] HF_HD(std::int64_t i) { kernels::voteElement(forest, images, p, i, reached, add); });
}

template <Backend B>
void retrieveImpl(const kernels::ForestView& forest, const forest::FeatureImagesView& images,
                  const kernels::VoteParams& p, const std::int32_t* reached,
                  const kernels::RegionKernel* regions,  // [regionCount]
                  int regionCount, int classCount, int orientationBins, bool classOrientations,
                  kernels::u64* regionMass,           // [regionCount], zeroed
                  kernels::u64* regionClass,          // [regionCount, classCount], zeroed
                  kernels::u64* regionOrientation) {  // [regionCount, classCount or 1, orientationBins], zeroed
  const std::int64_t n = p.pixelsPerTree() * forest.treeCount;
  parallelFor<B>(n, [=] HF_HD(std::int64_t i) {
    kernels::retrieveElement(forest, images, p, i, reached, regions, regionCount, classCount, orientationBins,
                             classOrientations, regionMass, regionClass, regionOrientation, kernels::AtomicAdd{});
  });
}

template <Backend B>
void blockClassesImpl(const kernels::ForestView& forest, const forest::FeatureImagesView& images,
                      const kernels::VoteParams& p, const std::int32_t* reached, int blockSize, int bx, int by,
                      int classCount,
                      kernels::u64* blockClass) {  // [bz, by, bx, classCount], zeroed
  const std::int64_t n = p.pixelsPerTree() * forest.treeCount;
  parallelFor<B>(n, [=] HF_HD(std::int64_t i) {
    kernels::blockClassElement(forest, images, p, i, reached, blockSize, bx, by, classCount, blockClass);
  });
}

/// A tree's walk nodes at `maxDepth` from those at the leaves (kernels::walkNodeAtDepth).
template <Backend B>
void walkAtDepthImpl(const kernels::WalkNode* full,  // [nodeCount]
                     const std::int32_t* nodeDepth,  // [nodeCount], root = 1
                     std::int64_t nodeCount, int maxDepth,
                     kernels::WalkNode* walk) {  // [nodeCount]
  parallelFor<B>(nodeCount, [=] HF_HD(std::int64_t i) { walk[i] = kernels::walkNodeAtDepth(full[i], nodeDepth[i], maxDepth); });
}

}  // namespace hf::detect::detail
