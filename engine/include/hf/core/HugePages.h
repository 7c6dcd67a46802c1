#pragma once
// Transparent huge pages for large host buffers (TSDF volumes, feature planes, training
// histograms): their access patterns jump by far more than 4 KiB (voxel columns n^2
// apart, rays through a volume, feature corners around a pixel), so with 4 KiB pages
// nearly every access is a TLB miss.

#include <cstddef>

namespace hf {

inline constexpr std::size_t kHugePageBytes = std::size_t(2) << 20;

/// Asks Linux to back the whole 2 MiB pages inside [data, data + bytes) with huge pages.
/// A hint only: ignored where transparent huge pages are off, errors are ignored, and a
/// no-op elsewhere.
void adviseHugePages(void* data, std::size_t bytes);

}  // namespace hf
