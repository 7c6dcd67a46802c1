#pragma once
// Per-pixel maths of point-to-plane ICP with projective data association, shared by
// the CPU and CUDA backends. A live point v (camera frame, one pyramid level) is moved
// into the world by the current estimate T (T_world_camera), projected into the model
// maps (rendered from the model's camera), and paired with the model point m and
// normal n there. Pairs further apart than the distance threshold or whose normals
// differ by more than the angle threshold are rejected. The residual is
// r = n . (T v - m); for the update T <- exp(xi) T with xi = (omega, t) the Jacobian
// row is J = [(T v) x n, n]. A pixel contributes w J^T J (21 upper-triangular terms),
// -w J^T r (6), a count and r^2 (unweighted, for the failure checks), and the
// photometric pairs' intensity sums (below): kIcpTerms doubles, summed in a fixed order.
// The weight w is 1, or (1 m / z)^3 with depth weights: Kinect depth noise grows with z^2 and, with the model's own error added, a
// pair's residual spread grows faster than z over 1-3 m, so near pairs count more; and
// a Huber factor min(1, k / |r|), so the pairs that pass the gates but do not fit (edges,
// moved things, a noisy far wall) pull with a bounded force.
//
// Optionally a photometric term (RGB-D odometry) joins each pair: the live pixel's grey
// intensity against the intensity of the frame the model maps were rendered at, where
// the moved point lands there (bilinear), r_I = I_model(pi(M T v)) - I_live. With a the
// world-frame gradient of I_model along the moved point (image gradient through the
// projection, rotated back to the world), its row is J = [(T v) x a, a], the same shape
// as the geometric one, so both go into the same 21 + 6 sums; the count and r^2 stay
// geometric (the failure checks). The live intensity is scaled by a gain the caller
// re-estimates each iteration from the pairs' sums of I_model and I_live (terms 29-31):
// auto-exposure changes a frame's brightness, and an unmodelled gain pulls the pose
// towards wherever the brightness pattern shifts least. Depth alone cannot see a slide
// along a floor or an orbit about a lone object; the floor's texture can (docs/fusion.md
// "Far chair video", "Photometric term").

#include <cmath>
#include <cstdint>

#include "hf/core/HostDevice.h"
#include "hf/core/Pose.h"
#include "hf/fusion/Float3.h"

namespace hf::fusion::detail {

// 21 (A upper triangle, row-major) + 6 (b) + count + sum r^2 + the photometric pairs'
// sum I_model, sum I_live, count and weighted sum r_I^2 (the cost that picks between starts).
inline constexpr int kIcpTerms = 33;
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

  // Photometric term: used where photometricWeight > 0 and both images are given.
  const float* liveIntensity = nullptr;   ///< [liveHeight, liveWidth] this frame at the live level
  const float* modelIntensity = nullptr;  ///< [liveHeight, liveWidth] the model maps' frame, same level
  float levelFx = 0, levelFy = 0, levelCx = 0, levelCy = 0;  ///< intrinsics of the live level
  float photometricWeight = 0.0f;  ///< m^2 per intensity^2: the geometric rows are in metres
  float photometricHuber = 0.0f;   ///< intensity: |r_I| beyond it is down-weighted; 0: off
  float photometricGain = 1.0f;    ///< live intensities are multiplied by it (exposure)
  /// The smoothed intensities mix surfaces across a depth edge, and where the camera moves
  /// such a mix shifts with the occluding edge rather than with the surface, dragging the
  /// pose towards the last one. A pair is used only where both images' neighbourhoods
  /// lie on the pair's tangent plane: live vertices +-liveSupport level pixels and model
  /// vertices +-modelSupport full-resolution pixels away are within supportDistance
  /// (metres, plus supportDistanceZ2 times the depth squared: Kinect noise) of it.
  int liveSupport = 2, modelSupport = 3;
  float supportDistance = 0.01f, supportDistanceZ2 = 0.004f;
};

/// The row J = [w x d, d] of a residual that changes by d . dw when the world point w moves
/// by dw (the twist's omega . (w x d) + t . d).
HF_HD_INLINE void pointRow(const Float3& w, const Float3& d, float J[6]) {
  const Float3 c = cross(w, d);
  J[0] = c.x;
  J[1] = c.y;
  J[2] = c.z;
  J[3] = d.x;
  J[4] = d.y;
  J[5] = d.z;
}

/// Adds weight * J^T J (upper triangle) and -weight * J^T r to the first 27 sums.
HF_HD_INLINE void addRow(const float J[6], float r, double weight, double sums[kIcpTerms]) {
  int k = 0;
  for (int a = 0; a < 6; ++a)
    for (int b = a; b < 6; ++b) sums[k++] += weight * double(J[a]) * double(J[b]);
  for (int a = 0; a < 6; ++a) sums[21 + a] -= weight * double(J[a]) * double(r);
}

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
  pointRow(w, mn, J);
  return true;
}

/// True when the four vertices +-radius pixels (diagonally) from (x, y) of a [h, w] map
/// exist and lie within `limit` of the plane through `centre` with normal `normal`.
HF_HD_INLINE bool onTangentPlane(const Float3* vertices, int w, int h, int x, int y, int radius, const Float3& centre,
                                 const Float3& normal, float limit) {
  if (x - radius < 0 || y - radius < 0 || x + radius >= w || y + radius >= h) return false;
  for (int corner = 0; corner < 4; ++corner) {
    const int cx = x + ((corner & 1) ? radius : -radius), cy = y + ((corner & 2) ? radius : -radius);
    const Float3 q = vertices[std::int64_t(cy) * w + cx];
    if (!q.valid() || fabsf(dot(normal, q - centre)) > limit) return false;
  }
  return true;
}

/// The photometric row and residual of live pixel i (whose geometric pair is valid);
/// false where the moved point lands within a pixel of the model image's border or
/// either image's neighbourhood crosses a depth edge (IcpParams::liveSupport).
HF_HD_INLINE bool photometricPair(const IcpParams& p, std::int64_t i, const Float3* liveVertices,
                                  const Float3* liveNormals, const Float3* modelVertices, const Float3* modelNormals,
                                  float J[6], float& r, float& modelValue) {
  const Float3 lv = liveVertices[i];
  const float limit = p.supportDistance + p.supportDistanceZ2 * lv.z * lv.z;
  if (!onTangentPlane(liveVertices, p.liveWidth, p.liveHeight, int(i % p.liveWidth), int(i / p.liveWidth),
                      p.liveSupport, lv, liveNormals[i], limit))
    return false;
  Float3 w;
  p.worldFromLive.apply(lv.x, lv.y, lv.z, w.x, w.y, w.z);
  float cx, cy, cz;
  p.modelFromWorld.apply(w.x, w.y, w.z, cx, cy, cz);
  if (cz <= 0.0f) return false;
  const float iz = 1.0f / cz;
  {
    const int mu = int(floorf(p.fx * cx * iz + p.cx + 0.5f)), mv = int(floorf(p.fy * cy * iz + p.cy + 0.5f));
    if (mu < 0 || mv < 0 || mu >= p.modelWidth || mv >= p.modelHeight) return false;
    const std::int64_t j = std::int64_t(mv) * p.modelWidth + mu;
    if (!onTangentPlane(modelVertices, p.modelWidth, p.modelHeight, mu, mv, p.modelSupport, modelVertices[j],
                        modelNormals[j], limit))
      return false;
  }
  const float u = p.levelFx * cx * iz + p.levelCx, v = p.levelFy * cy * iz + p.levelCy;
  if (!(u >= 0.0f && v >= 0.0f && u < float(p.liveWidth - 1) && v < float(p.liveHeight - 1))) return false;
  const int x0 = int(u), y0 = int(v);
  const float fu = u - float(x0), fv = v - float(y0);
  const float* row = p.modelIntensity + std::int64_t(y0) * p.liveWidth + x0;
  const float i00 = row[0], i10 = row[1], i01 = row[p.liveWidth], i11 = row[p.liveWidth + 1];
  const float value = (1.0f - fv) * ((1.0f - fu) * i00 + fu * i10) + fv * ((1.0f - fu) * i01 + fu * i11);
  // The bilinear interpolant's own derivative, so Gauss-Newton sees the function it minimises.
  const float gu = (1.0f - fv) * (i10 - i00) + fv * (i11 - i01);
  const float gv = (1.0f - fu) * (i01 - i00) + fu * (i11 - i10);
  // Through the projection (model camera frame), then rotated back to the world (R^T g).
  const float g0 = gu * p.levelFx * iz, g1 = gv * p.levelFy * iz, g2 = -(g0 * cx + g1 * cy) * iz;
  const float* m = p.modelFromWorld.r;
  const Float3 a{m[0] * g0 + m[3] * g1 + m[6] * g2, m[1] * g0 + m[4] * g1 + m[7] * g2,
                 m[2] * g0 + m[5] * g1 + m[8] * g2};
  r = value - p.photometricGain * p.liveIntensity[i];
  modelValue = value;
  pointRow(w, a, J);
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
  addRow(J, r, wgt, sums);
  sums[27] += 1.0;
  sums[28] += double(r) * double(r);
  float modelValue;
  if (p.photometricWeight > 0.0f && p.liveIntensity && p.modelIntensity &&
      photometricPair(p, i, liveVertices, liveNormals, modelVertices, modelNormals, J, r, modelValue)) {
    double pw = double(p.photometricWeight);
    const double absI = fabs(double(r));
    if (p.photometricHuber > 0.0f && absI > double(p.photometricHuber)) pw *= double(p.photometricHuber) / absI;
    addRow(J, r, pw, sums);
    sums[29] += double(modelValue);
    sums[30] += double(p.liveIntensity[i]);
    sums[31] += 1.0;
    sums[32] += pw * double(r) * double(r);
  }
}

}  // namespace hf::fusion::detail
