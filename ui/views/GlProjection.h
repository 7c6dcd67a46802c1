#pragma once
// The GL side of the model view's camera (GLM, column-major): the engine's pinhole
// camera (OpenCV convention: x right, y down, z forward; pixel centres at integers) as
// an OpenGL clip-space matrix, so GL lines land on the pixels the CPU projection
// (Intrinsics::project, BoxProjection.h) gives.

#include <QRect>
#include <QSize>
#include <glm/mat4x4.hpp>

#include "hf/core/Intrinsics.h"
#include "hf/core/Pose.h"

namespace hf::ui {

/// T_camera_world of a camera at T_world_camera, as a GLM matrix.
glm::mat4 cameraFromWorldMatrix(const Pose& worldFromCamera);
/// Camera-frame points (metres) to clip space: pixel (u, v) of `intrinsics` maps to NDC
/// x = 2(u + 0.5)/width - 1, y = 1 - 2(v + 0.5)/height; depth `near`..`far` to -1..1.
glm::mat4 pinholeProjection(const Intrinsics& intrinsics, float near, float far);
/// The render's world-to-clip matrix: pinholeProjection * cameraFromWorldMatrix.
glm::mat4 worldToClip(const Pose& worldFromCamera, const Intrinsics& intrinsics, float near, float far);
/// The rectangle (widget pixels) an image of `image` pixels fills in `widget`, aspect
/// kept and centred, as ImageCanvas places its image.
QRect letterbox(const QSize& image, const QSize& widget);

}  // namespace hf::ui
