#include "hf/synth/Renderer.h"

#include <algorithm>
#include <cmath>

#include "hf/core/Error.h"

namespace hf::synth {
namespace {

// Tiles keep neighbouring rays (which visit the same BVH nodes) on one thread.
constexpr int kTile = 16;
// Hits closer than this (metres along a unit-z ray) are ignored: the camera's own
// position is never a surface.
constexpr float kNearT = 1e-4f;

// Where a ray from inside the room leaves it; face < 0 when it leaves through a
// missing ceiling.
void roomExit(const Room& room, const Eigen::Vector3f& o, const Eigen::Vector3f& d, float& t, int& face) {
  const Eigen::Vector3f lo(-0.5f * room.size.x(), -0.5f * room.size.y(), 0.0f);
  const Eigen::Vector3f hi(0.5f * room.size.x(), 0.5f * room.size.y(), room.size.z());
  // Face of the low / high side of each axis.
  constexpr int kLowFace[3] = {int(RoomFace::WallMinusX), int(RoomFace::WallMinusY), int(RoomFace::Floor)};
  constexpr int kHighFace[3] = {int(RoomFace::WallPlusX), int(RoomFace::WallPlusY), int(RoomFace::Ceiling)};
  t = 3.0e38f;
  face = -1;
  for (int k = 0; k < 3; ++k) {
    if (d[k] == 0.0f) continue;
    const float tk = d[k] > 0.0f ? (hi[k] - o[k]) / d[k] : (lo[k] - o[k]) / d[k];
    if (tk < t) {
      t = tk;
      face = d[k] > 0.0f ? kHighFace[k] : kLowFace[k];
    }
  }
  if (face == int(RoomFace::Ceiling) && !room.ceiling) face = -1;
}

// Texture coordinates of a room point on a face: the two world axes in the face plane.
Eigen::Vector2f roomUv(int face, const Eigen::Vector3f& p) {
  switch (RoomFace(face)) {
    case RoomFace::Floor:
    case RoomFace::Ceiling: return {p.x(), p.y()};
    case RoomFace::WallMinusX:
    case RoomFace::WallPlusX: return {p.y(), p.z()};
    default: return {p.x(), p.z()};
  }
}

Eigen::Vector3f roomNormal(int face) {
  switch (RoomFace(face)) {
    case RoomFace::Floor: return Eigen::Vector3f::UnitZ();
    case RoomFace::Ceiling: return -Eigen::Vector3f::UnitZ();
    case RoomFace::WallMinusX: return Eigen::Vector3f::UnitX();
    case RoomFace::WallPlusX: return -Eigen::Vector3f::UnitX();
    case RoomFace::WallMinusY: return Eigen::Vector3f::UnitY();
    default: return -Eigen::Vector3f::UnitY();
  }
}

Eigen::Vector3f irradianceAt(const Lighting& lighting, const Eigen::Vector3f& p, const Eigen::Vector3f& n) {
  Eigen::Vector3f e = lighting.ambient;
  for (const PointLight& light : lighting.points) {
    const Eigen::Vector3f toLight = light.position - p;
    const float distance2 = std::max(toLight.squaredNorm(), 1e-4f);
    const float cosine = n.dot(toLight) / std::sqrt(distance2);
    if (cosine > 0.0f) e += light.intensity * (cosine / distance2);
  }
  for (const DirectionalLight& light : lighting.directionals) {
    const float cosine = -n.dot(light.direction);
    if (cosine > 0.0f) e += light.irradiance * cosine;
  }
  return e;
}

// Writes every output of pixel (x, y) from its closest hit (or the room face behind it).
void shadePixel(const RenderScene& scene, const Eigen::Vector3f& origin, const Eigen::Vector3f& d, float pixelAngle,
                const Hit& hit, float roomT, int face, int x, int y, RenderResult& out) {
  Eigen::Vector3f albedo, n, ng;
  std::uint32_t triangle = kNoSurface;
  std::uint16_t instance = 0, cls = 0;
  float t = hit.t;
  const float length = d.norm();
  // The size of the pixel on the surface: its angle times the distance, stretched by
  // obliquity (square root: an isotropic mipmap level between sharp and blurred).
  auto footprint = [&](float distance, const Eigen::Vector3f& normal) {
    const float cosine = std::max(0.1f, std::abs(normal.dot(d)) / length);
    return pixelAngle * distance / std::sqrt(cosine);
  };
  if (hit.hit()) {
    triangle = scene.packedTriangles()[hit.slot].id;
    ng = scene.faceNormal(triangle);
    scene.surfaceAt(triangle, hit.u, hit.v, footprint(t * length, ng), albedo, n);
    instance = scene.instanceOf(triangle);
    cls = scene.classOf(triangle);
  } else if (face >= 0) {
    t = roomT;
    triangle = kRoomSurfaceBase + std::uint32_t(face);
    const RoomSurface& surface = scene.room()->faces[std::size_t(face)];
    const Eigen::Vector3f p = origin + roomT * d;
    albedo = surface.material.albedo;
    if (surface.material.texture) {
      const Eigen::Vector2f uv = roomUv(face, p) / surface.uvMetres;
      const Texture& texture = *surface.material.texture;
      const float texelsPerMetre = float(texture.width()) / surface.uvMetres;
      const int level = Texture::levelFor(footprint(t * length, roomNormal(face)) * texelsPerMetre);
      albedo = albedo.cwiseProduct(texture.sample(uv.x(), uv.y(), level));
    }
    n = ng = roomNormal(face);
  }
  if (triangle == kNoSurface) {
    out.radiance(x, y) = Eigen::Vector3f::Zero();
    out.depth(x, y) = 0.0f;
    out.incidenceCos(x, y) = 0.0f;
  } else {
    // Both sides of a surface are lit: turn the normals towards the camera.
    if (ng.dot(d) > 0.0f) ng = -ng;
    if (n.dot(d) > 0.0f) n = -n;
    const Eigen::Vector3f p = origin + t * d;
    out.radiance(x, y) = albedo.cwiseProduct(irradianceAt(scene.lighting(), p, n));
    out.depth(x, y) = t;
    out.incidenceCos(x, y) = std::min(1.0f, -ng.dot(d) / length);
  }
  out.triangleId(x, y) = triangle;
  out.instanceId(x, y) = instance;
  out.classId(x, y) = cls;
}

}  // namespace

void RenderResult::resize(int width, int height) {
  if (!depth.sameSize(width, height)) {
    radiance.resize(width, height, Eigen::Vector3f::Zero());
    depth.resize(width, height);
    instanceId.resize(width, height);
    classId.resize(width, height);
    triangleId.resize(width, height);
    incidenceCos.resize(width, height);
  }
}

void render(const RenderScene& scene, const Intrinsics& intrinsics, const Pose& worldFromCamera, RenderResult& out) {
  HF_REQUIRE(scene.built(), "render: the scene was not built (call RenderScene::build first)");
  intrinsics.validate("render");
  const int width = intrinsics.width, height = intrinsics.height;
  out.resize(width, height);
  const Eigen::Matrix3f rotation = worldFromCamera.linear();
  const Eigen::Vector3f origin = worldFromCamera.translation();
  if (scene.room())
    HF_REQUIRE(scene.room()->contains(origin), "render: the camera at (" + std::to_string(origin.x()) + ", " +
                                                   std::to_string(origin.y()) + ", " + std::to_string(origin.z()) +
                                                   ") m is outside the room");
  const BvhNode* nodes = scene.bvh().nodes().data();
  const PackedTriangle* packed = scene.packedTriangles().data();
  const bool hasTriangles = !scene.bvh().empty();
  const int tilesX = (width + kTile - 1) / kTile, tilesY = (height + kTile - 1) / kTile;
  const int tiles = tilesX * tilesY;
  const float pixelAngle = 1.0f / std::sqrt(intrinsics.fx * intrinsics.fy);  // radians

  // Dynamic scheduling: tiles with furniture cost many times more than tiles of wall.
#pragma omp parallel for schedule(dynamic, 1)
  for (int tile = 0; tile < tiles; ++tile) {
    const int x0 = (tile % tilesX) * kTile, y0 = (tile / tilesX) * kTile;
    const int x1 = std::min(x0 + kTile, width), y1 = std::min(y0 + kTile, height);
    // 2x2 pixel blocks traced as one packet; lanes outside the image stay inactive.
    for (int by = y0; by < y1; by += 2)
      for (int bx = x0; bx < x1; bx += 2) {
        RayPacket4 packet;
        HitPacket4 hits;
        Eigen::Vector3f directions[4];
        float roomT[4];
        int faces[4];
        bool active[4];
        for (int lane = 0; lane < 4; ++lane) {
          const int x = bx + (lane & 1), y = by + (lane >> 1);
          active[lane] = x < x1 && y < y1;
          // A camera-frame direction with z = 1, so the hit distance t is the depth z.
          const Eigen::Vector3f dCamera((float(x) - intrinsics.cx) / intrinsics.fx,
                                        (float(y) - intrinsics.cy) / intrinsics.fy, 1.0f);
          const Eigen::Vector3f d = rotation * dCamera;
          directions[lane] = d;
          const Ray ray = makeRay(origin.data(), d.data());
          for (int k = 0; k < 3; ++k) {
            packet.o[k][lane] = ray.o[k];
            packet.d[k][lane] = ray.d[k];
            packet.inv[k][lane] = ray.inv[k];
          }
          roomT[lane] = 3.0e38f;
          faces[lane] = -1;
          if (scene.room()) roomExit(*scene.room(), origin, d, roomT[lane], faces[lane]);
          hits.t[lane] = !active[lane] ? -1.0f : (faces[lane] >= 0 ? roomT[lane] : 3.0e38f);
          hits.slot[lane] = -1;
          hits.u[lane] = hits.v[lane] = 0.0f;
        }
        if (hasTriangles) traverseClosest4(nodes, packed, packet, kNearT, hits);
        for (int lane = 0; lane < 4; ++lane) {
          if (!active[lane]) continue;
          Hit hit;
          hit.t = hits.t[lane];
          hit.slot = hits.slot[lane] < 0 ? ~0u : std::uint32_t(hits.slot[lane]);
          hit.u = hits.u[lane];
          hit.v = hits.v[lane];
          shadePixel(scene, origin, directions[lane], pixelAngle, hit, roomT[lane], faces[lane], bx + (lane & 1),
                     by + (lane >> 1), out);
        }
      }
  }
}

RenderResult render(const RenderScene& scene, const Intrinsics& intrinsics, const Pose& worldFromCamera) {
  RenderResult result;
  render(scene, intrinsics, worldFromCamera, result);
  return result;
}

Hit castRay(const RenderScene& scene, const Eigen::Vector3f& origin, const Eigen::Vector3f& direction, float tMin,
            float tMax) {
  HF_REQUIRE(scene.built(), "castRay: the scene was not built");
  Hit hit;
  hit.t = tMax;
  if (scene.bvh().empty()) return hit;
  const Ray ray = makeRay(origin.data(), direction.data());
  traverseClosest(scene.bvh().nodes().data(), scene.packedTriangles().data(), ray, tMin, hit);
  return hit;
}

Hit castRayBruteForce(const RenderScene& scene, const Eigen::Vector3f& origin, const Eigen::Vector3f& direction,
                      float tMin, float tMax) {
  HF_REQUIRE(scene.built(), "castRayBruteForce: the scene was not built");
  Hit hit;
  hit.t = tMax;
  const Ray ray = makeRay(origin.data(), direction.data());
  const auto& packed = scene.packedTriangles();
  for (std::uint32_t slot = 0; slot < packed.size(); ++slot) {
    float t, u, v;
    if (intersectTriangle(ray, packed[slot], tMin, hit.t, t, u, v)) {
      hit.t = t;
      hit.slot = slot;
      hit.u = u;
      hit.v = v;
    }
  }
  return hit;
}

}  // namespace hf::synth
