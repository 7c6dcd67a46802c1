#pragma once
// Per-pixel maths of point-to-plane ICP with projective data association, shared by
// the CPU and CUDA backends. A live point v (camera frame, one pyramid level) is moved
// into the world by the current estimate T (T_world_camera), projected into the model
// maps (rendered from the model's camera), and paired with the model point m and
// normal n there. Pairs further apart than the distance threshold or whose normals
// differ by more than the angle threshold are rejected. The residual is
// r = n . (T v - m); for the update T <- exp(xi) T with xi = (omega, t) the Jacobian
// row is J = [(T v) x n, n]. A pixel contributes w J^T J (21 upper-triangular terms),
// -w J^T r (6), a count and r^2 (unweighted, for the failure checks): kIcpTerms
// doubles, summed in a fixed order. The weight w is 1, or (1 m / z)^3 with depth
// weights: Kinect depth noise grows with z^2 and, with the model's own error added, a
// pair's residual spread grows faster than z over 1-3 m, so near pairs count more; and
// a Huber factor min(1, k / |r|), so the pairs that pass the gates but do not fit (edges,
// moved things, a noisy far wall) pull with a bounded force.

#include <cmath>
#include <cstdint>

#include "hf/core/HostDevice.h"
#include "hf/core/Pose.h"
#include "hf/fusion/Float3.h"

namespace hf::fusion::detail {

inline constexpr int kIcpTerms = 29;  // 21 (A upper triangle, row-major) + 6 (b) + count + sum r^2
/// Doubles of device scratch memory a CUDA reduction needs (block partials and result).
inline constexpr int kIcpScratchDoubles = 512 * kIcpTerms;

struct IcpParams {
  Rigid3f worldFromLive;     ///< current estimate T_world_camera
  Rigid3f modelFromWorld;    ///< T_modelcamera_world of the model maps
  float fx, fy, cx, cy;      ///< model map intrinsics
  int modelWidth, modelHeight;
  int liveWidth, liveHeight;
  float distanceThreshold;   ///< metres
  float cosAngleThreshold;   ///< cos of the largest normal angle
  /// Weight each pair by (1 m / z)^3, z the live point's depth (metres); false: weight 1.
  bool depthWeights = false;
  float huber = 0.0f;  ///< metres: |r| beyond it is down-weighted by huber / |r|; 0: off
};

/// The Jacobian row and residual of live pixel i; false when it has no valid pair.
HF_HD_INLINE bool icpPair(const IcpParams& p, std::int64_t i,
                          const Float3* liveVertices,   // [liveHeight, liveWidth] camera frame
                          const Float3* liveNormals,    // [liveHeight, liveWidth] camera frame
                          const Float3* modelVertices,  // [modelHeight, modelWidth] world frame
                          const Float3* modelNormals,   // [modelHeight, modelWidth] world frame
                          float J[6], float& r) {
  const Float3 lv = liveVertices[i], ln = liveNormals[i];
  if (!lv.valid() || !ln.valid()) return false;
  Float3 w, wn;
  p.worldFromLive.apply(lv.x, lv.y, lv.z, w.x, w.y, w.z);
  float cx, cy, cz;
  p.modelFromWorld.apply(w.x, w.y, w.z, cx, cy, cz);
  if (cz <= 0.0f) return false;
  const int u = int(floorf(p.fx * cx / cz + p.cx + 0.5f)), v = int(floorf(p.fy * cy / cz + p.cy + 0.5f));
  if (u < 0 || v < 0 || u >= p.modelWidth || v >= p.modelHeight) return false;
  const std::int64_t j = std::int64_t(v) * p.modelWidth + u;
  const Float3 mv = modelVertices[j], mn = modelNormals[j];
  if (!mv.valid() || !mn.valid()) return false;
  const Float3 diff = w - mv;
  if (dot(diff, diff) > p.distanceThreshold * p.distanceThreshold) return false;
  p.worldFromLive.rotate(ln.x, ln.y, ln.z, wn.x, wn.y, wn.z);
  if (dot(wn, mn) < p.cosAngleThreshold) return false;
  r = dot(mn, diff);
  const Float3 c = cross(w, mn);
  J[0] = c.x;
  J[1] = c.y;
  J[2] = c.z;
  J[3] = mn.x;
  J[4] = mn.y;
  J[5] = mn.z;
  return true;
}

/// Adds pixel i's contribution to the kIcpTerms sums.
HF_HD_INLINE void icpAccumulate(const IcpParams& p, std::int64_t i, const Float3* liveVertices,
                                const Float3* liveNormals, const Float3* modelVertices,
                                const Float3* modelNormals, double sums[kIcpTerms]) {
  float J[6], r;
  if (!icpPair(p, i, liveVertices, liveNormals, modelVertices, modelNormals, J, r)) return;
  const double z = liveVertices[i].z;
  double wgt = p.depthWeights ? 1.0 / (z * z * z) : 1.0;
  const double absR = fabs(double(r));
  if (p.huber > 0.0f && absR > double(p.huber)) wgt *= double(p.huber) / absR;
  int k = 0;
  for (int a = 0; a < 6; ++a)
    for (int b = a; b < 6; ++b) sums[k++] += wgt * double(J[a]) * double(J[b]);
  for (int a = 0; a < 6; ++a) sums[21 + a] -= wgt * double(J[a]) * double(r);
  sums[27] += 1.0;
  sums[28] += double(r) * double(r);
}

}  // namespace hf::fusion::detail
