#include "fusion/MarchingCubes.h"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <vector>

#include "fusion/RaycastKernels.h"

namespace hf::fusion::detail {
namespace {

// Corner c of a cube is offset (c & 1, (c >> 1) & 1, (c >> 2) & 1). The six tetrahedra
// are the monotone paths from corner 0 to corner 7, so every face of every cube is cut
// along the same diagonal as its neighbour's.
constexpr int kTetrahedra[6][4] = {{0, 1, 3, 7}, {0, 3, 2, 7}, {0, 2, 6, 7},
                                   {0, 6, 4, 7}, {0, 4, 5, 7}, {0, 5, 1, 7}};

// An edge between corners a and b of the cube at voxel `base` (bits of a within b's):
// key = (index of a's voxel) * 8 + (b - a bits).
std::uint64_t edgeKey(const VolumeParams& vol, int x, int y, int z, int a, int b) {
  if ((a & b) != a) std::swap(a, b);
  const std::int64_t low = vol.index(x + (a & 1), y + ((a >> 1) & 1), z + ((a >> 2) & 1));
  return (std::uint64_t(low) << 3) | std::uint64_t(b - a);
}

struct Corner {
  float f;
  Float3 g;  // grid position
};

Float3 edgePoint(const Corner& a, const Corner& b) {
  const float t = a.f / (a.f - b.f);
  return a.g + t * (b.g - a.g);
}

}  // namespace

SurfaceMesh marchingCubes(const VolumeParams& vol, const TsdfVoxel* tsdf, const ColorVoxel* colors,
                          const Progress* progress) {
  const int n = vol.n;
  std::vector<std::vector<std::uint64_t>> slabs(std::size_t(n - 1));  // 3 edge keys per triangle
  std::atomic<int> done{0};
  std::atomic<bool> cancelled{false};

#pragma omp parallel for schedule(dynamic, 4)
  for (int z = 0; z < n - 1; ++z) {
    if (cancelled.load(std::memory_order_relaxed)) continue;
    std::vector<std::uint64_t>& out = slabs[std::size_t(z)];
    for (int y = 0; y < n - 1; ++y)
      for (int x = 0; x < n - 1; ++x) {
        Corner c[8];
        bool known = true, anyNeg = false, anyPos = false;
        for (int k = 0; k < 8; ++k) {
          const int cx = x + (k & 1), cy = y + ((k >> 1) & 1), cz = z + ((k >> 2) & 1);
          const TsdfVoxel v = tsdf[vol.index(cx, cy, cz)];
          if (v.weight == 0) {
            known = false;
            break;
          }
          c[k].f = float(v.tsdf) * (1.0f / kTsdfScale);
          c[k].g = Float3{float(cx), float(cy), float(cz)};
          (c[k].f < 0.0f ? anyNeg : anyPos) = true;
        }
        if (!known || !anyNeg || !anyPos) continue;
        for (const auto& tet : kTetrahedra) {
          int neg[4], pos[4], nn = 0, np = 0;
          for (int k : tet) (c[k].f < 0.0f ? neg[nn++] : pos[np++]) = k;
          if (nn == 0 || np == 0) continue;
          // Direction from inside to outside, to orient the triangles.
          Float3 meanPos{0, 0, 0}, meanNeg{0, 0, 0};
          for (int i = 0; i < np; ++i) meanPos = meanPos + c[pos[i]].g;
          for (int i = 0; i < nn; ++i) meanNeg = meanNeg + c[neg[i]].g;
          const Float3 outward = (1.0f / float(np)) * meanPos - (1.0f / float(nn)) * meanNeg;
          auto emit = [&](int a0, int b0, int a1, int b1, int a2, int b2) {
            const Float3 p0 = edgePoint(c[a0], c[b0]), p1 = edgePoint(c[a1], c[b1]), p2 = edgePoint(c[a2], c[b2]);
            std::uint64_t k0 = edgeKey(vol, x, y, z, a0, b0), k1 = edgeKey(vol, x, y, z, a1, b1),
                          k2 = edgeKey(vol, x, y, z, a2, b2);
            if (k0 == k1 || k1 == k2 || k0 == k2) return;
            if (dot(cross(p1 - p0, p2 - p0), outward) < 0.0f) std::swap(k1, k2);
            out.push_back(k0);
            out.push_back(k1);
            out.push_back(k2);
          };
          if (nn == 1) {
            emit(neg[0], pos[0], neg[0], pos[1], neg[0], pos[2]);
          } else if (np == 1) {
            emit(pos[0], neg[0], pos[0], neg[1], pos[0], neg[2]);
          } else {  // two and two: a quad
            emit(neg[0], pos[0], neg[0], pos[1], neg[1], pos[1]);
            emit(neg[0], pos[0], neg[1], pos[1], neg[1], pos[0]);
          }
        }
      }
    const int finished = ++done;
    if (progress) {
      progress->update(0.9 * double(finished) / double(n - 1));
      if (progress->cancelled()) cancelled = true;
    }
  }
  if (progress) progress->throwIfCancelled();

  std::vector<std::uint64_t> keys;
  std::size_t total = 0;
  for (const auto& slab : slabs) total += slab.size();
  keys.reserve(total);
  for (const auto& slab : slabs) keys.insert(keys.end(), slab.begin(), slab.end());
  std::vector<std::uint64_t> unique = keys;
  std::sort(unique.begin(), unique.end());
  unique.erase(std::unique(unique.begin(), unique.end()), unique.end());

  SurfaceMesh mesh;
  mesh.positions.resize(unique.size());
  mesh.normals.resize(unique.size());
  mesh.colors.resize(unique.size());
  const std::int64_t slice = std::int64_t(n) * n;
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < std::int64_t(unique.size()); ++i) {
    const std::int64_t low = std::int64_t(unique[std::size_t(i)] >> 3);
    const int code = int(unique[std::size_t(i)] & 7);
    const int x = int(low % n), y = int((low / n) % n), z = int(low / slice);
    const int bx = x + (code & 1), by = y + ((code >> 1) & 1), bz = z + ((code >> 2) & 1);
    const std::int64_t high = vol.index(bx, by, bz);
    const float fa = float(tsdf[low].tsdf) * (1.0f / kTsdfScale), fb = float(tsdf[high].tsdf) * (1.0f / kTsdfScale);
    const float t = fa / (fa - fb);
    const Float3 g{float(x) + t * float(bx - x), float(y) + t * float(by - y), float(z) + t * float(bz - z)};
    float wx, wy, wz;
    vol.worldFromVolume.apply((g.x + 0.5f) * vol.voxelSize, (g.y + 0.5f) * vol.voxelSize, (g.z + 0.5f) * vol.voxelSize,
                              wx, wy, wz);
    mesh.positions[std::size_t(i)] = Float3{wx, wy, wz};
    Float3 normal = tsdfGradient(tsdf, n, g.x, g.y, g.z, 1);  // the sharpest normals for display
    if (normal.valid()) {
      float nx, ny, nz;
      vol.worldFromVolume.rotate(normal.x, normal.y, normal.z, nx, ny, nz);
      normal = Float3{nx, ny, nz};
    } else {
      normal = Float3{0, 0, 0};
    }
    mesh.normals[std::size_t(i)] = normal;
    Rgb8 color{200, 200, 200};
    if (colors) {
      const ColorVoxel cv = colors[t < 0.5f ? low : high];
      const ColorVoxel other = colors[t < 0.5f ? high : low];
      const ColorVoxel use = cv.weight > 0 ? cv : other;
      if (use.weight > 0) color = Rgb8{use.r, use.g, use.b};
    }
    mesh.colors[std::size_t(i)] = color;
  }
  mesh.triangles.resize(keys.size() / 3);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < std::int64_t(mesh.triangles.size()); ++i)
    for (int k = 0; k < 3; ++k)
      mesh.triangles[std::size_t(i)][std::size_t(k)] = std::uint32_t(
          std::lower_bound(unique.begin(), unique.end(), keys[std::size_t(3 * i + k)]) - unique.begin());
  if (progress) progress->finish();
  return mesh;
}

}  // namespace hf::fusion::detail
