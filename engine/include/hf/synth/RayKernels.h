#pragma once
// Per-ray maths of the renderer, written once as small pure functions (docs/architecture.md,
// "One source of truth per algorithm"): slab test against a BVH node, Möller–Trumbore
// ray–triangle intersection and closest-hit BVH traversal. No allocation, no throws.

#include <cstdint>

#include "hf/core/HostDevice.h"
#include "hf/synth/Bvh.h"

namespace hf::synth {

/// A triangle as the intersection test wants it: a vertex and two edges (metres).
struct PackedTriangle {
  float v0[3];
  float e1[3];  ///< v1 - v0
  float e2[3];  ///< v2 - v0
  std::uint32_t id;  ///< index of the triangle in its RenderScene
};

/// A ray: origin (metres), direction (any length; t is in units of it) and the
/// reciprocal of the direction for the slab test.
struct Ray {
  float o[3];
  float d[3];
  float inv[3];
};

HF_HD_INLINE Ray makeRay(const float o[3], const float d[3]) {
  Ray ray;
  for (int k = 0; k < 3; ++k) {
    ray.o[k] = o[k];
    ray.d[k] = d[k];
    // A zero component would give 0 * inf = NaN in the slab test; a huge finite
    // reciprocal gives the same answer without it.
    const float dk = d[k] == 0.0f ? 1e-30f : d[k];
    ray.inv[k] = 1.0f / dk;
  }
  return ray;
}

/// Distance (in units of the direction) at which the ray enters the node's box, or a
/// value >= tMax when it misses it or enters beyond tMax.
HF_HD_INLINE float intersectNode(const Ray& ray, const BvhNode& node, float tMax) {
  float tNear = 0.0f, tFar = tMax;
  for (int k = 0; k < 3; ++k) {
    float t0 = (node.lo[k] - ray.o[k]) * ray.inv[k];
    float t1 = (node.hi[k] - ray.o[k]) * ray.inv[k];
    if (t0 > t1) {
      const float swap = t0;
      t0 = t1;
      t1 = swap;
    }
    tNear = t0 > tNear ? t0 : tNear;
    tFar = t1 < tFar ? t1 : tFar;
  }
  return tNear <= tFar ? tNear : 3.0e38f;
}

/// Barycentric tolerance of the triangle test: a ray through an edge shared by two
/// triangles hits at least one of them despite rounding, so planes have no cracks.
inline constexpr float kTriangleEdgeTolerance = 1e-6f;

/// Möller–Trumbore (1997), both sides: true with t in (tMin, tMax) and barycentrics
/// (u, v) of v1 and v2 when the ray hits the triangle.
HF_HD_INLINE bool intersectTriangle(const Ray& ray, const PackedTriangle& tri, float tMin, float tMax, float& t,
                                    float& u, float& v) {
  const float px = ray.d[1] * tri.e2[2] - ray.d[2] * tri.e2[1];
  const float py = ray.d[2] * tri.e2[0] - ray.d[0] * tri.e2[2];
  const float pz = ray.d[0] * tri.e2[1] - ray.d[1] * tri.e2[0];
  const float det = tri.e1[0] * px + tri.e1[1] * py + tri.e1[2] * pz;
  if (det > -1e-20f && det < 1e-20f) return false;  // parallel (or degenerate triangle)
  const float invDet = 1.0f / det;
  const float sx = ray.o[0] - tri.v0[0], sy = ray.o[1] - tri.v0[1], sz = ray.o[2] - tri.v0[2];
  const float bu = (sx * px + sy * py + sz * pz) * invDet;
  if (bu < -kTriangleEdgeTolerance || bu > 1.0f + kTriangleEdgeTolerance) return false;
  const float qx = sy * tri.e1[2] - sz * tri.e1[1];
  const float qy = sz * tri.e1[0] - sx * tri.e1[2];
  const float qz = sx * tri.e1[1] - sy * tri.e1[0];
  const float bv = (ray.d[0] * qx + ray.d[1] * qy + ray.d[2] * qz) * invDet;
  if (bv < -kTriangleEdgeTolerance || bu + bv > 1.0f + kTriangleEdgeTolerance) return false;
  const float tHit = (tri.e2[0] * qx + tri.e2[1] * qy + tri.e2[2] * qz) * invDet;
  if (!(tHit > tMin && tHit < tMax)) return false;
  t = tHit;
  u = bu;
  v = bv;
  return true;
}

/// The closest hit along a ray.
struct Hit {
  float t = 3.0e38f;           ///< in units of the ray direction
  std::uint32_t slot = ~0u;    ///< index into the packed triangles; ~0u: no hit
  float u = 0.0f, v = 0.0f;    ///< barycentrics of v1 and v2
  HF_HD bool hit() const { return slot != ~0u; }
};

/// Closest hit in (tMin, hit.t) over a BVH whose leaves index `triangles` directly
/// (triangles stored in leaf order); updates `hit` when a closer one is found.
HF_HD_INLINE void traverseClosest(const BvhNode* nodes,           // [nodes]
                                  const PackedTriangle* triangles,  // [triangles], leaf order
                                  const Ray& ray, float tMin, Hit& hit) {
  constexpr int kStackSize = 64;
  std::uint32_t stackNode[kStackSize];
  float stackNear[kStackSize];
  int top = 0;
  std::uint32_t current = 0;
  if (intersectNode(ray, nodes[0], hit.t) >= hit.t) return;
  for (;;) {
    const BvhNode& node = nodes[current];
    if (node.count != 0) {
      for (std::uint32_t i = node.leftFirst; i < node.leftFirst + node.count; ++i) {
        float t, u, v;
        if (intersectTriangle(ray, triangles[i], tMin, hit.t, t, u, v)) {
          hit.t = t;
          hit.slot = i;
          hit.u = u;
          hit.v = v;
        }
      }
    } else {
      std::uint32_t nearChild = node.leftFirst, farChild = node.leftFirst + 1;
      float nearT = intersectNode(ray, nodes[nearChild], hit.t);
      float farT = intersectNode(ray, nodes[farChild], hit.t);
      if (farT < nearT) {
        const float swapT = nearT;
        nearT = farT;
        farT = swapT;
        const std::uint32_t swapNode = nearChild;
        nearChild = farChild;
        farChild = swapNode;
      }
      if (nearT < hit.t) {
        if (farT < hit.t && top < kStackSize) {
          stackNode[top] = farChild;
          stackNear[top] = farT;
          ++top;
        }
        current = nearChild;
        continue;
      }
    }
    // Pop the next node that may still hold a closer hit.
    for (;;) {
      if (top == 0) return;
      --top;
      if (stackNear[top] < hit.t) break;
    }
    current = stackNode[top];
  }
}

}  // namespace hf::synth

#if !defined(__CUDACC__)
namespace hf::synth {

/// Four rays traced together (a 2x2 pixel block): primary rays of neighbouring pixels
/// visit nearly the same nodes, so one SIMD box test serves all four. GCC/Clang vector
/// extensions map to SSE on x86-64 and NEON on ARM.
using Float4 = float __attribute__((vector_size(16)));
using Int4 = int __attribute__((vector_size(16)));

struct RayPacket4 {
  Float4 o[3];    ///< origins, metres
  Float4 d[3];    ///< directions
  Float4 inv[3];  ///< 1 / d (zero components replaced as in makeRay)
};

struct HitPacket4 {
  Float4 t;      ///< in units of each ray's direction; initialise to each ray's tMax
  Int4 slot;     ///< packed triangle index, -1: no hit
  Float4 u, v;
};

inline bool anyLane(Int4 mask) { return (mask[0] | mask[1] | mask[2] | mask[3]) != 0; }
inline Float4 min4(Float4 a, Float4 b) { return a < b ? a : b; }
inline Float4 max4(Float4 a, Float4 b) { return a > b ? a : b; }
inline float minLane(Float4 a) {
  const float ab = a[0] < a[1] ? a[0] : a[1], cd = a[2] < a[3] ? a[2] : a[3];
  return ab < cd ? ab : cd;
}
inline float maxLane(Float4 a) {
  const float ab = a[0] > a[1] ? a[0] : a[1], cd = a[2] > a[3] ? a[2] : a[3];
  return ab > cd ? ab : cd;
}

/// Per-lane entry distance into a node's box; lanes that miss (or enter beyond their
/// current hit) get 3e38.
inline Float4 intersectNode4(const RayPacket4& ray, const BvhNode& node, Float4 tMax) {
  Float4 tNear = Float4{0, 0, 0, 0}, tFar = tMax;
  for (int k = 0; k < 3; ++k) {
    const Float4 t0 = (node.lo[k] - ray.o[k]) * ray.inv[k];
    const Float4 t1 = (node.hi[k] - ray.o[k]) * ray.inv[k];
    tNear = max4(tNear, min4(t0, t1));
    tFar = min4(tFar, max4(t0, t1));
  }
  const Float4 miss = Float4{3.0e38f, 3.0e38f, 3.0e38f, 3.0e38f};
  return tNear <= tFar ? tNear : miss;
}

/// Möller–Trumbore for four rays against one triangle; updates the lanes it hits closer.
inline void intersectTriangle4(const RayPacket4& ray, const PackedTriangle& tri, int slot, float tMin, HitPacket4& hit) {
  const Float4 px = ray.d[1] * tri.e2[2] - ray.d[2] * tri.e2[1];
  const Float4 py = ray.d[2] * tri.e2[0] - ray.d[0] * tri.e2[2];
  const Float4 pz = ray.d[0] * tri.e2[1] - ray.d[1] * tri.e2[0];
  const Float4 det = tri.e1[0] * px + tri.e1[1] * py + tri.e1[2] * pz;
  const Int4 valid = (det > 1e-20f) | (det < -1e-20f);
  if (!anyLane(valid)) return;
  const Float4 invDet = 1.0f / (valid ? det : Float4{1, 1, 1, 1});
  const Float4 sx = ray.o[0] - tri.v0[0], sy = ray.o[1] - tri.v0[1], sz = ray.o[2] - tri.v0[2];
  const Float4 bu = (sx * px + sy * py + sz * pz) * invDet;
  const Float4 qx = sy * tri.e1[2] - sz * tri.e1[1];
  const Float4 qy = sz * tri.e1[0] - sx * tri.e1[2];
  const Float4 qz = sx * tri.e1[1] - sy * tri.e1[0];
  const Float4 bv = (ray.d[0] * qx + ray.d[1] * qy + ray.d[2] * qz) * invDet;
  const Float4 t = (tri.e2[0] * qx + tri.e2[1] * qy + tri.e2[2] * qz) * invDet;
  const Int4 inside = valid & (bu >= -kTriangleEdgeTolerance) & (bv >= -kTriangleEdgeTolerance) &
                      (bu + bv <= 1.0f + kTriangleEdgeTolerance) & (t > tMin) & (t < hit.t);
  if (!anyLane(inside)) return;
  hit.t = inside ? t : hit.t;
  hit.u = inside ? bu : hit.u;
  hit.v = inside ? bv : hit.v;
  hit.slot = inside ? Int4{slot, slot, slot, slot} : hit.slot;
}

/// Closest hits of four rays over a BVH (see traverseClosest); a lane whose hit.t
/// starts at 0 or below takes no part.
inline void traverseClosest4(const BvhNode* nodes,           // [nodes]
                             const PackedTriangle* triangles,  // [triangles], leaf order
                             const RayPacket4& ray, float tMin, HitPacket4& hit) {
  constexpr int kStackSize = 64;
  std::uint32_t stackNode[kStackSize];
  float stackNear[kStackSize];
  int top = 0;
  if (minLane(intersectNode4(ray, nodes[0], hit.t)) >= 3.0e38f) return;
  std::uint32_t current = 0;
  for (;;) {
    const BvhNode& node = nodes[current];
    if (node.count != 0) {
      for (std::uint32_t i = node.leftFirst; i < node.leftFirst + node.count; ++i)
        intersectTriangle4(ray, triangles[i], int(i), tMin, hit);
    } else {
      std::uint32_t nearChild = node.leftFirst, farChild = node.leftFirst + 1;
      float nearT = minLane(intersectNode4(ray, nodes[nearChild], hit.t));
      float farT = minLane(intersectNode4(ray, nodes[farChild], hit.t));
      if (farT < nearT) {
        const float swapT = nearT;
        nearT = farT;
        farT = swapT;
        const std::uint32_t swapNode = nearChild;
        nearChild = farChild;
        farChild = swapNode;
      }
      if (nearT < 3.0e38f) {
        if (farT < 3.0e38f && top < kStackSize) {
          stackNode[top] = farChild;
          stackNear[top] = farT;
          ++top;
        }
        current = nearChild;
        continue;
      }
    }
    // Pop the next node some lane may still hit closer than its current hit.
    const float farthestHit = maxLane(hit.t);
    for (;;) {
      if (top == 0) return;
      --top;
      if (stackNear[top] < farthestHit) break;
    }
    current = stackNode[top];
  }
}

}  // namespace hf::synth
#endif
