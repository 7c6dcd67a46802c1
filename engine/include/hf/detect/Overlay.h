#pragma once
// Pictures of detection results: the colour image with each detection's 3D box
// projected on it, and the Hough space seen along z or y.

#include <vector>

#include "hf/core/Image.h"
#include "hf/core/Intrinsics.h"
#include "hf/core/PixelTypes.h"
#include "hf/detect/Detection.h"

namespace hf::detect {

/// The colour of class c in overlays.
Rgb8 classColour(int classId);

/// The 8 corners (camera frame, metres) of a detection's box: centre ± R·(±sx/2, ±sy/2, ±sz/2),
/// corner k has x sign from bit 0, y from bit 1, z from bit 2.
std::vector<Eigen::Vector3f> boxCorners(const Detection& detection);

/// `colour` with each detection's box (edges with both ends in front of the camera) and a
/// "class score" label drawn in its class colour.
Image<Rgb8> renderDetectionOverlay(const Image<Rgb8>& colour, const std::vector<Detection>& detections,
                                   const Intrinsics& camera);

/// The Hough space's mass summed along one axis (HoughView, Detection.h) on the host:
/// the reference for Detector::houghProjection, which sums on the device instead.
HoughProjection projectHoughSpace(const HoughSpace& space, HoughView view = HoughView::AlongZ);

/// The Hough space's mass summed along one axis, `scale` pixels per cell, as a heat map
/// normalised to its maximum (black: no votes).
Image<Rgb8> renderHoughProjection(const HoughSpace& space, int scale = 4, HoughView view = HoughView::AlongZ);
/// The same heat map from a projection (Detector::houghProjection: no grid download).
Image<Rgb8> renderHoughProjection(const HoughProjection& projection, int scale = 4);

}  // namespace hf::detect
