#include "hf/synth/ProceduralMeshes.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "hf/core/Error.h"
#include "hf/core/Random.h"
#include "hf/synth/ProceduralTextures.h"

namespace hf::synth {
namespace {

using Eigen::Vector3f;

Mesh singleMaterial(const Material& material) {
  Mesh mesh;
  mesh.materials.push_back(material);
  return mesh;
}

void addTriangle(Mesh& mesh, int a, int b, int c) {
  mesh.triangles.emplace_back(a, b, c);
  mesh.triangleMaterials.push_back(0);
}

int addVertex(Mesh& mesh, const Vector3f& p, const Vector3f& n, const Eigen::Vector2f& uv) {
  mesh.positions.push_back(p);
  mesh.normals.push_back(n);
  mesh.uvs.push_back(uv);
  return int(mesh.positions.size()) - 1;
}

// An orthonormal frame (u, v, w) with u x v = w around the unit axis w.
void frameAround(const Vector3f& w, Vector3f& u, Vector3f& v) {
  const Vector3f helper = std::abs(w.x()) < 0.9f ? Vector3f::UnitX() : Vector3f::UnitY();
  u = helper.cross(w).normalized();
  v = w.cross(u);
}

Eigen::Affine3f rotationAbout(const Vector3f& pivot, const Vector3f& axis, float radians) {
  return Eigen::Translation3f(pivot) * Eigen::AngleAxisf(radians, axis.normalized()) * Eigen::Translation3f(-pivot);
}

Mesh transformed(Mesh mesh, const Eigen::Affine3f& transform) {
  mesh.transform(transform);
  return mesh;
}

// Sub-materials of a model: the parts of a chair share a few materials, so appending
// parts keeps one material per look.
struct Parts {
  Mesh mesh;
  void add(const Mesh& part) { mesh.append(part); }
};

Material texturedMaterial(const std::string& name, const std::string& texture, const Vector3f& srgb,
                          std::uint64_t seed) {
  Material material;
  material.name = name;
  material.albedo = Vector3f::Ones();
  material.texture = makeProceduralTexture(texture, srgb, seed, 128);
  return material;
}

Material plainMaterial(const std::string& name, const Vector3f& srgb) {
  Material material;
  material.name = name;
  material.albedo = Vector3f(srgbToLinear(srgb.x()), srgbToLinear(srgb.y()), srgbToLinear(srgb.z()));
  return material;
}

// A leg or rod between two points.
Mesh rod(const Vector3f& a, const Vector3f& b, float r0, float r1, int detail, const Material& material) {
  return makeFrustum(a, b, r0, r1, detail, material, 0.25f);
}

Mesh diningChair(int detail, std::uint64_t seed) {
  CounterRng rng(seed, 0xC1A1u, 0);
  const Vector3f woodColour(0.55f + 0.1f * rng.uniform(), 0.36f + 0.06f * rng.uniform(), 0.2f);
  const Material wood = texturedMaterial("wood", "wood", woodColour, seed);
  Parts parts;
  parts.add(makeBox({-0.21f, -0.21f, 0.43f}, {0.21f, 0.21f, 0.465f}, wood, 0.5f));
  for (float x : {-0.18f, 0.18f})
    for (float y : {-0.18f, 0.18f}) parts.add(rod({x, y, 0.0f}, {x, y, 0.43f}, 0.014f, 0.019f, detail, wood));
  for (float y : {-0.18f, 0.18f}) {
    parts.add(rod({-0.18f, y, 0.465f}, {-0.2f, y, 0.93f}, 0.019f, 0.017f, detail, wood));  // rear posts
    parts.add(rod({-0.18f, y, 0.16f}, {0.18f, y, 0.16f}, 0.009f, 0.009f, detail, wood));   // side stretchers
  }
  parts.add(rod({0.18f, -0.18f, 0.2f}, {0.18f, 0.18f, 0.2f}, 0.009f, 0.009f, detail, wood));
  parts.add(makeBox({-0.215f, -0.2f, 0.84f}, {-0.175f, 0.2f, 0.93f}, wood, 0.5f));  // top rail
  for (float y : {-0.105f, -0.035f, 0.035f, 0.105f})
    parts.add(rod({-0.19f, y, 0.465f}, {-0.197f, y, 0.84f}, 0.009f, 0.009f, detail, wood));  // spindles
  return parts.mesh;
}

Mesh officeChair(int detail, std::uint64_t seed) {
  CounterRng rng(seed, 0xC1A2u, 0);
  const float grey = 0.12f + 0.06f * rng.uniform();
  const Material fabric = texturedMaterial("fabric", "fabric", Vector3f(grey, grey, grey * 1.1f), seed);
  const Material plastic = plainMaterial("plastic", {0.07f, 0.07f, 0.075f});
  const Material metal = plainMaterial("metal", {0.55f, 0.55f, 0.57f});
  Parts parts;
  for (int k = 0; k < 5; ++k) {
    const float angle = float(k) * 2.0f * std::numbers::pi_v<float> / 5.0f;
    const Eigen::Affine3f turn(Eigen::AngleAxisf(angle, Vector3f::UnitZ()));
    parts.add(transformed(makeBox({0.03f, -0.02f, 0.06f}, {0.31f, 0.02f, 0.095f}, plastic), turn));
    const Vector3f wheel = turn * Vector3f(0.3f, 0.0f, 0.032f);
    const Vector3f side = turn.linear() * Vector3f(0.0f, 0.015f, 0.0f);
    parts.add(rod(wheel - side, wheel + side, 0.03f, 0.03f, detail, plastic));
  }
  parts.add(rod({0, 0, 0.06f}, {0, 0, 0.26f}, 0.045f, 0.04f, detail, plastic));
  parts.add(rod({0, 0, 0.26f}, {0, 0, 0.43f}, 0.022f, 0.022f, detail, metal));
  parts.add(makeBox({-0.23f, -0.25f, 0.42f}, {0.27f, 0.25f, 0.51f}, fabric, 0.5f));  // seat
  parts.add(makeBox({-0.28f, -0.04f, 0.44f}, {-0.22f, 0.04f, 0.62f}, plastic));     // back bracket
  const Mesh back = makeBox({-0.33f, -0.23f, 0.6f}, {-0.26f, 0.23f, 1.22f}, fabric, 0.5f);
  parts.add(transformed(back, rotationAbout({-0.3f, 0.0f, 0.6f}, Vector3f::UnitY(), -0.14f)));
  for (float y : {-0.27f, 0.27f}) {
    parts.add(makeBox({-0.05f, y - 0.02f, 0.47f}, {0.0f, y + 0.02f, 0.66f}, plastic));
    parts.add(makeBox({-0.14f, y - 0.04f, 0.66f}, {0.12f, y + 0.04f, 0.69f}, plastic));
  }
  return parts.mesh;
}

Mesh armchair(int detail, std::uint64_t seed) {
  CounterRng rng(seed, 0xC1A3u, 0);
  const Vector3f velvet(0.75f + 0.1f * rng.uniform(), 0.28f + 0.1f * rng.uniform(), 0.08f);
  const Material fabric = texturedMaterial("velvet", "fabric", velvet, seed);
  const Material wood = texturedMaterial("dark wood", "wood", {0.25f, 0.14f, 0.07f}, seed + 1);
  Parts parts;
  for (float x : {-0.27f, 0.27f})
    for (float y : {-0.3f, 0.3f})
      parts.add(rod({x * 1.12f, y * 1.1f, 0.0f}, {x, y, 0.17f}, 0.014f, 0.024f, detail, wood));
  parts.add(makeBox({-0.31f, -0.36f, 0.16f}, {0.33f, 0.36f, 0.38f}, fabric, 0.5f));  // seat cushion
  const Mesh back = makeBox({-0.33f, -0.36f, 0.36f}, {-0.17f, 0.36f, 0.74f}, fabric, 0.5f);
  parts.add(transformed(back, rotationAbout({-0.25f, 0.0f, 0.36f}, Vector3f::UnitY(), -0.2f)));
  for (float y : {-0.31f, 0.31f}) {
    const float outer = y > 0 ? 0.4f : -0.4f;
    parts.add(makeBox({-0.3f, std::min(y, outer), 0.3f}, {0.3f, std::max(y, outer), 0.55f}, fabric, 0.5f));
  }
  return parts.mesh;
}

Mesh table(int detail, std::uint64_t seed) {
  const Material wood = texturedMaterial("table wood", "wood", {0.62f, 0.45f, 0.28f}, seed);
  Parts parts;
  parts.add(makeBox({-0.6f, -0.4f, 0.715f}, {0.6f, 0.4f, 0.755f}, wood, 1.0f));
  for (float x : {-0.54f, 0.54f})
    for (float y : {-0.34f, 0.34f}) parts.add(rod({x, y, 0.0f}, {x, y, 0.715f}, 0.025f, 0.03f, detail, wood));
  return parts.mesh;
}

Mesh cardboardBox(int, std::uint64_t seed) {
  CounterRng rng(seed, 0xB0C5u, 0);
  const Vector3f size(0.3f + 0.2f * rng.uniform(), 0.25f + 0.15f * rng.uniform(), 0.2f + 0.2f * rng.uniform());
  const Material card = texturedMaterial("cardboard", "plaster", {0.66f, 0.5f, 0.33f}, seed);
  return makeBox({-size.x() / 2, -size.y() / 2, 0.0f}, {size.x() / 2, size.y() / 2, size.z()}, card, 0.5f);
}

Mesh bin(int detail, std::uint64_t seed) {
  CounterRng rng(seed, 0xB1A0u, 0);
  const Material plastic = plainMaterial("bin", {0.2f + 0.5f * rng.uniform(), 0.3f, 0.5f * rng.uniform() + 0.2f});
  return makeFrustum({0, 0, 0}, {0, 0, 0.36f}, 0.13f, 0.16f, detail * 2, plastic);
}

Mesh bottle(int detail, std::uint64_t seed) {
  CounterRng rng(seed, 0xB0771u, 0);
  const Material glass = plainMaterial("bottle", {0.1f, 0.35f + 0.3f * rng.uniform(), 0.2f});
  const Material cap = plainMaterial("cap", {0.85f, 0.85f, 0.85f});
  Parts parts;
  parts.add(makeFrustum({0, 0, 0}, {0, 0, 0.19f}, 0.036f, 0.036f, detail, glass));
  parts.add(makeFrustum({0, 0, 0.19f}, {0, 0, 0.25f}, 0.036f, 0.013f, detail, glass));
  parts.add(makeFrustum({0, 0, 0.25f}, {0, 0, 0.27f}, 0.015f, 0.015f, detail, cap));
  return parts.mesh;
}

Mesh bookcase(int, std::uint64_t seed) {
  const Material wood = texturedMaterial("bookcase wood", "wood", {0.5f, 0.34f, 0.2f}, seed);
  Parts parts;
  const float w = 0.4f, d = 0.16f, h = 1.8f, t = 0.02f;
  parts.add(makeBox({-d, -w, 0.0f}, {d, -w + t, h}, wood, 1.0f));
  parts.add(makeBox({-d, w - t, 0.0f}, {d, w, h}, wood, 1.0f));
  parts.add(makeBox({-d, -w, 0.0f}, {-d + t, w, h}, wood, 1.0f));
  for (int shelf = 0; shelf <= 4; ++shelf) {
    const float z = float(shelf) * (h - t) / 4.0f;
    parts.add(makeBox({-d, -w + t, z}, {d, w - t, z + t}, wood, 1.0f));
    if (shelf == 4) break;
    // Books: random widths, heights and colours along the shelf.
    float y = -w + t + 0.01f;
    for (int book = 0; y < w - t - 0.05f; ++book) {
      CounterRng rng(seed, 0xB00Cu, std::uint64_t(shelf * 64 + book));
      const float thickness = 0.02f + 0.03f * rng.uniform();
      const float height = 0.18f + 0.17f * rng.uniform();
      const float depth = 0.15f + 0.1f * rng.uniform();
      const Material cover = plainMaterial("book", {0.15f + 0.7f * rng.uniform(), 0.15f + 0.6f * rng.uniform(),
                                                    0.15f + 0.6f * rng.uniform()});
      if (rng.uniform() < 0.85f)
        parts.add(makeBox({-d + t, y, z + t}, {-d + t + depth, y + thickness, z + t + height}, cover));
      y += thickness + 0.004f;
    }
  }
  return parts.mesh;
}

Mesh cabinet(int detail, std::uint64_t seed) {
  const Material paint = texturedMaterial("painted wood", "plaster", {0.35f, 0.45f, 0.42f}, seed);
  const Material metal = plainMaterial("handle", {0.7f, 0.68f, 0.6f});
  Parts parts;
  parts.add(makeBox({-0.22f, -0.45f, 0.08f}, {0.22f, 0.45f, 0.85f}, paint, 0.5f));
  parts.add(makeBox({-0.2f, -0.43f, 0.0f}, {0.2f, 0.43f, 0.08f}, paint, 0.5f));
  for (float y : {-0.222f, 0.222f}) {
    parts.add(makeBox({0.22f, y - 0.215f, 0.11f}, {0.235f, y + 0.215f, 0.82f}, paint, 0.5f));  // doors
    const float handleY = y > 0 ? y - 0.17f : y + 0.17f;
    parts.add(rod({0.235f, handleY, 0.42f}, {0.26f, handleY, 0.42f}, 0.01f, 0.01f, detail, metal));
  }
  return parts.mesh;
}

Mesh ball(int detail, std::uint64_t seed) {
  CounterRng rng(seed, 0xBA11u, 0);
  const Material rubber = plainMaterial("ball", {0.8f, 0.2f + 0.6f * rng.uniform(), 0.15f});
  return makeSphere({0, 0, 0.11f}, 0.11f, detail * 2, rubber);
}

Mesh floorLamp(int detail, std::uint64_t seed) {
  const Material metal = plainMaterial("lamp metal", {0.15f, 0.15f, 0.15f});
  const Material shade = texturedMaterial("lamp shade", "fabric", {0.9f, 0.86f, 0.75f}, seed);
  Parts parts;
  parts.add(makeFrustum({0, 0, 0}, {0, 0, 0.03f}, 0.16f, 0.15f, detail * 2, metal));
  parts.add(rod({0, 0, 0.03f}, {0, 0, 1.35f}, 0.012f, 0.012f, detail, metal));
  parts.add(makeFrustum({0, 0, 1.3f}, {0, 0, 1.6f}, 0.22f, 0.14f, detail * 2, shade));
  return parts.mesh;
}

Mesh plant(int detail, std::uint64_t seed) {
  const Material pot = texturedMaterial("pot", "plaster", {0.7f, 0.38f, 0.24f}, seed);
  const Material leaves = texturedMaterial("leaves", "carpet", {0.2f, 0.42f, 0.15f}, seed + 1);
  Parts parts;
  parts.add(makeFrustum({0, 0, 0}, {0, 0, 0.3f}, 0.12f, 0.16f, detail * 2, pot));
  for (int k = 0; k < 5; ++k) {
    CounterRng rng(seed, 0x9A47u, std::uint64_t(k));
    const Vector3f centre(0.12f * (rng.uniform() - 0.5f), 0.12f * (rng.uniform() - 0.5f), 0.45f + 0.25f * rng.uniform());
    parts.add(makeSphere(centre, 0.13f + 0.07f * rng.uniform(), detail * 2, leaves, 0.3f));
  }
  return parts.mesh;
}

struct ModelKind {
  const char* name;
  Mesh (*make)(int detail, std::uint64_t seed);
};
constexpr ModelKind kModels[] = {
    {"dining-chair", diningChair}, {"office-chair", officeChair}, {"armchair", armchair},
    {"table", table},              {"cardboard-box", cardboardBox}, {"bin", bin},
    {"bottle", bottle},            {"bookcase", bookcase},         {"cabinet", cabinet},
    {"ball", ball},                {"floor-lamp", floorLamp},      {"plant", plant}};

}  // namespace

Mesh makeBox(const Vector3f& lo, const Vector3f& hi, const Material& material, float uvMetres) {
  HF_REQUIRE((hi.array() > lo.array()).all(), "makeBox: the box must have positive size");
  Mesh mesh = singleMaterial(material);
  const Vector3f centre = 0.5f * (lo + hi), half = 0.5f * (hi - lo);
  // Per face: outward normal n and in-plane axes s, t with s x t = n.
  const Vector3f faces[6][3] = {{Vector3f::UnitX(), Vector3f::UnitY(), Vector3f::UnitZ()},
                                {-Vector3f::UnitX(), Vector3f::UnitZ(), Vector3f::UnitY()},
                                {Vector3f::UnitY(), Vector3f::UnitZ(), Vector3f::UnitX()},
                                {-Vector3f::UnitY(), Vector3f::UnitX(), Vector3f::UnitZ()},
                                {Vector3f::UnitZ(), Vector3f::UnitX(), Vector3f::UnitY()},
                                {-Vector3f::UnitZ(), Vector3f::UnitY(), Vector3f::UnitX()}};
  for (const auto& face : faces) {
    const Vector3f& n = face[0];
    const Vector3f& s = face[1];
    const Vector3f& t = face[2];
    const float hn = std::abs(n.dot(half)), hs = std::abs(s.dot(half)), ht = std::abs(t.dot(half));
    const Vector3f c = centre + hn * n;
    const int first = int(mesh.positions.size());
    const float signs[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (const auto& sign : signs) {
      const Vector3f p = c + sign[0] * hs * s + sign[1] * ht * t;
      addVertex(mesh, p, n, Eigen::Vector2f(s.dot(p), t.dot(p)) / uvMetres);
    }
    addTriangle(mesh, first, first + 1, first + 2);
    addTriangle(mesh, first, first + 2, first + 3);
  }
  return mesh;
}

Mesh makeFrustum(const Vector3f& base, const Vector3f& top, float r0, float r1, int segments, const Material& material,
                 float uvMetres) {
  HF_REQUIRE(segments >= 3, "makeFrustum: at least 3 segments, got " + std::to_string(segments));
  const Vector3f axis = top - base;
  const float length = axis.norm();
  HF_REQUIRE(length > 0.0f && r0 >= 0.0f && r1 >= 0.0f && r0 + r1 > 0.0f, "makeFrustum: degenerate frustum");
  const Vector3f w = axis / length;
  Vector3f u, v;
  frameAround(w, u, v);
  Mesh mesh = singleMaterial(material);
  const float circumference = std::numbers::pi_v<float> * (r0 + r1);
  for (int i = 0; i <= segments; ++i) {
    const float angle = 2.0f * std::numbers::pi_v<float> * float(i) / float(segments);
    const Vector3f radial = std::cos(angle) * u + std::sin(angle) * v;
    // The side normal leans along the axis by the slope of the side.
    const Vector3f normal = (radial * length + w * (r0 - r1)).normalized();
    const float s = circumference * float(i) / float(segments) / uvMetres;
    addVertex(mesh, base + r0 * radial, normal, {s, 0.0f});
    addVertex(mesh, top + r1 * radial, normal, {s, length / uvMetres});
  }
  for (int i = 0; i < segments; ++i) {
    const int b0 = 2 * i, t0 = 2 * i + 1, b1 = 2 * i + 2, t1 = 2 * i + 3;
    addTriangle(mesh, b0, b1, t1);
    addTriangle(mesh, b0, t1, t0);
  }
  auto cap = [&](const Vector3f& centre, float radius, const Vector3f& normal) {
    if (radius <= 0.0f) return;
    const int middle = addVertex(mesh, centre, normal, {0.0f, 0.0f});
    const int first = int(mesh.positions.size());
    for (int i = 0; i < segments; ++i) {
      const float angle = 2.0f * std::numbers::pi_v<float> * float(i) / float(segments);
      const Vector3f offset = radius * (std::cos(angle) * u + std::sin(angle) * v);
      addVertex(mesh, centre + offset, normal, Eigen::Vector2f(offset.dot(u), offset.dot(v)) / uvMetres);
    }
    for (int i = 0; i < segments; ++i) {
      const int a = first + i, b = first + (i + 1) % segments;
      if (normal.dot(w) > 0.0f)
        addTriangle(mesh, middle, a, b);
      else
        addTriangle(mesh, middle, b, a);
    }
  };
  cap(top, r1, w);
  cap(base, r0, -w);
  return mesh;
}

Mesh makeSphere(const Vector3f& centre, float radius, int segments, const Material& material, float uvMetres) {
  HF_REQUIRE(segments >= 3 && radius > 0.0f, "makeSphere: needs a positive radius and at least 3 segments");
  const int rings = std::max(2, segments / 2);
  Mesh mesh = singleMaterial(material);
  for (int r = 0; r <= rings; ++r) {
    const float polar = std::numbers::pi_v<float> * float(r) / float(rings);
    for (int i = 0; i <= segments; ++i) {
      const float azimuth = 2.0f * std::numbers::pi_v<float> * float(i) / float(segments);
      const Vector3f n(std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth), -std::cos(polar));
      const Eigen::Vector2f uv(radius * azimuth, radius * polar);
      addVertex(mesh, centre + radius * n, n, uv / uvMetres);
    }
  }
  const int stride = segments + 1;
  for (int r = 0; r < rings; ++r)
    for (int i = 0; i < segments; ++i) {
      const int a = r * stride + i, b = a + 1, c = a + stride, d = c + 1;
      if (r > 0) addTriangle(mesh, a, b, d);
      if (r < rings - 1) addTriangle(mesh, a, d, c);
    }
  return mesh;
}

const std::vector<std::string>& proceduralModelNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> list;
    for (const ModelKind& kind : kModels) list.emplace_back(kind.name);
    return list;
  }();
  return names;
}

bool isProceduralModel(const std::string& name) {
  const auto& names = proceduralModelNames();
  return std::find(names.begin(), names.end(), name) != names.end();
}

Mesh makeProceduralModel(const std::string& name, int detail, std::uint64_t seed) {
  HF_REQUIRE(detail >= 3 && detail <= 1024, "procedural model detail must be in [3, 1024], got " + std::to_string(detail));
  for (const ModelKind& kind : kModels)
    if (name == kind.name) return kind.make(detail, seed);
  std::string list;
  for (const std::string& known : proceduralModelNames()) list += (list.empty() ? "" : ", ") + known;
  throw Error("unknown procedural model \"" + name + "\" (known: " + list + ")");
}

}  // namespace hf::synth
