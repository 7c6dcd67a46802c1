#include "ui/views/GlProjection.h"

#include <algorithm>
#include <cmath>

namespace hf::ui {

glm::mat4 cameraFromWorldMatrix(const Pose& worldFromCamera) {
  const Eigen::Matrix4f m = worldFromCamera.inverse().matrix();
  glm::mat4 result(1.0f);
  for (int col = 0; col < 4; ++col)
    for (int row = 0; row < 4; ++row) result[col][row] = m(row, col);
  return result;
}

glm::mat4 pinholeProjection(const Intrinsics& k, float near, float far) {
  const float w = float(k.width), h = float(k.height);
  glm::mat4 p(0.0f);  // p[col][row]
  // x_clip = (2 fx / W) x + (2 (cx + 0.5) / W - 1) z, w_clip = z: x_ndc = 2 (u + 0.5) / W - 1.
  p[0][0] = 2.0f * k.fx / w;
  p[2][0] = 2.0f * (k.cx + 0.5f) / w - 1.0f;
  // Image rows grow downwards, NDC y upwards: y_ndc = 1 - 2 (v + 0.5) / H.
  p[1][1] = -2.0f * k.fy / h;
  p[2][1] = 1.0f - 2.0f * (k.cy + 0.5f) / h;
  // z_ndc: near -> -1, far -> +1 (OpenGL's depth convention), w = z.
  p[2][2] = (far + near) / (far - near);
  p[3][2] = -2.0f * far * near / (far - near);
  p[2][3] = 1.0f;
  return p;
}

glm::mat4 worldToClip(const Pose& worldFromCamera, const Intrinsics& intrinsics, float near, float far) {
  return pinholeProjection(intrinsics, near, far) * cameraFromWorldMatrix(worldFromCamera);
}

QRect letterbox(const QSize& image, const QSize& widget) {
  if (image.isEmpty() || widget.isEmpty()) return {};
  const double scale = std::min(double(widget.width()) / image.width(), double(widget.height()) / image.height());
  const int w = std::max(1, int(std::lround(scale * image.width())));
  const int h = std::max(1, int(std::lround(scale * image.height())));
  return {(widget.width() - w) / 2, (widget.height() - h) / 2, w, h};
}

}  // namespace hf::ui
