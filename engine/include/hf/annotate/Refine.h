#pragma once
// Refining a roughly placed box against the model (the window's "refine" command): the
// model points inside the box grown by a fraction (and above its supporting plane) are
// cropped, their largest connected part is fitted as one-click placement fits a clicked
// object (Placement.h: minimum-area footprint rectangle, height, margin), and the crop is
// taken again around the new box until it settles, which lets a box off by more than the
// growth walk onto its object. The yaw keeps the rough box's front (+x) side.
//
//   RefineResult r = refineBox(modelPoints, roughBox);
//   show r.fitness, r.rmse; on accept: session.setBox(r.box)

#include <Eigen/Core>
#include <span>

#include "hf/annotate/BoxesFile.h"
#include "hf/annotate/Placement.h"

namespace hf::annotate {

struct RefineOptions {
  /// The crop: each edge of the current box grown by this fraction (half a side each)...
  float cropGrowth = 0.2f;
  /// ...and at least this much a side, metres.
  float minCropMargin = 0.03f;
  int maxIterations = 10;
  /// Converged when the box moves less than this (metres, centre and size)...
  float convergedDistance = 0.001f;
  /// ...and turns less than this (degrees).
  float convergedDegrees = 0.1f;
  /// Points within this distance (metres) of the box's surface count in the RMSE.
  float nearSurface = 0.05f;
  /// The plane and the fit (floorMargin, connectDistance, fitMargin, trimFraction,
  /// searchRadius and plane RANSAC settings; maxTiltDegrees is measured from the rough
  /// box's z axis).
  PlacementOptions fit;
};

struct RefineResult {
  WorldBox box;               ///< the refined box (id, class and model of the rough one)
  /// Of the model points cropped around the refined box (above the plane), the fraction
  /// inside it: 1 when the box holds everything near it.
  float fitness = 0.0f;
  /// Root mean square distance (metres) from the box's surface of the cropped points
  /// within RefineOptions::nearSurface of it.
  float rmse = 0.0f;
  int objectPoints = 0;       ///< points the final fit used
  int iterations = 0;
  bool converged = false;
  SupportPlane plane;         ///< the supporting plane found under the box
};

/// Aligns `rough` to `modelPoints` (world, metres: the model's surface, e.g. renders of it
/// from several sides). Throws hf::Error when there is no supporting plane under the box
/// or no model point above it in the crop.
RefineResult refineBox(std::span<const Eigen::Vector3f> modelPoints, const WorldBox& rough,
                       const RefineOptions& options = {});

/// Distance (metres) from `point` (world) to the surface of `box`: inside, to the
/// nearest face; outside, to the box.
float distanceToBoxSurface(const WorldBox& box, const Eigen::Vector3f& point);

}  // namespace hf::annotate
