#include <gtest/gtest.h>

#include <fstream>

#include "TestSupport.h"
#include "hf/core/Error.h"
#include "hf/io/Png.h"
#include "hf/synth/MeshLoader.h"

namespace hf::synth {
namespace {

void writeText(const std::filesystem::path& path, const std::string& text) { std::ofstream(path) << text; }

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

#define HF_REQUIRE_ASSIMP() \
  if (!meshFilesSupported()) GTEST_SKIP() << "built without Assimp"

TEST(MeshLoader, ObjWithMtlLoadsTrianglesUvsAndItsTexture) {
  HF_REQUIRE_ASSIMP();
  const auto dir = test::freshTempDir("obj");
  io::writePng(dir / "wood.png", Image<Rgb8>(4, 4, Rgb8{200, 100, 50}));
  writeText(dir / "quad.mtl", "newmtl wood\nKd 1 1 1\nmap_Kd wood.png\n");
  writeText(dir / "quad.obj",
            "mtllib quad.mtl\nv 0 0 0\nv 2 0 0\nv 2 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
            "usemtl wood\nf 1/1 2/2 3/3 4/4\n");
  const Mesh mesh = loadMeshFile(dir / "quad.obj");
  EXPECT_EQ(mesh.triangleCount(), 2u);
  EXPECT_EQ(mesh.uvs.size(), mesh.positions.size());
  ASSERT_FALSE(mesh.materials.empty());
  bool textured = false;
  for (const auto& material : mesh.materials) textured |= material.texture != nullptr;
  EXPECT_TRUE(textured);
  EXPECT_NEAR(mesh.bounds().sizes().x(), 2.0f, 1e-6f);
}

TEST(MeshLoader, ColladaLoadsItsTriangle) {
  HF_REQUIRE_ASSIMP();
  const auto dir = test::freshTempDir("dae");
  writeText(dir / "tri.dae", R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="tri" name="tri"><mesh>
      <source id="tri-pos"><float_array id="tri-pos-array" count="9">0 0 0 1 0 0 0 3 0</float_array>
        <technique_common><accessor source="#tri-pos-array" count="3" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
        </accessor></technique_common></source>
      <vertices id="tri-vtx"><input semantic="POSITION" source="#tri-pos"/></vertices>
      <triangles count="1"><input semantic="VERTEX" source="#tri-vtx" offset="0"/><p>0 1 2</p></triangles>
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes><visual_scene id="scene"><node id="n">
    <instance_geometry url="#tri"/></node></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)");
  const Mesh mesh = loadMeshFile(dir / "tri.dae");
  ASSERT_EQ(mesh.triangleCount(), 1u);
  const Eigen::Vector3f size = mesh.bounds().sizes();
  // Assimp may turn a Z-up file to its Y-up convention; the extents survive either way.
  EXPECT_NEAR(std::max(size.y(), size.z()), 3.0f, 1e-5f);
  EXPECT_NEAR(size.x(), 1.0f, 1e-5f);
}

TEST(MeshLoader, GltfChairNormalisesToMetresStandingOnZ0) {
  HF_REQUIRE_ASSIMP();
  HF_REQUIRE_SHARED_DATA(dir, "models/chair4_SheenChair/glTF");
  Mesh mesh = loadMeshFile(dir / "SheenChair.gltf");
  EXPECT_GT(mesh.triangleCount(), 1000u);
  const Eigen::Vector3f size = normaliseToObjectFrame(mesh, ModelFrame{UpAxis::Y, 1.0f, 0.0f, 0.0f}, "chair4");
  const Eigen::AlignedBox3f box = mesh.bounds();
  EXPECT_NEAR(box.min().z(), 0.0f, 1e-5f);
  EXPECT_NEAR(box.center().x(), 0.0f, 1e-4f);
  EXPECT_NEAR(box.center().y(), 0.0f, 1e-4f);
  EXPECT_GT(size.z(), 0.6f) << "a chair is taller than 60 cm";
  EXPECT_LT(size.z(), 1.3f) << "and lower than 1.3 m";
}

TEST(MeshLoader, MissingFileOrTextureIsNamed) {
  HF_REQUIRE_ASSIMP();
  const auto dir = test::freshTempDir("bad");
  EXPECT_NE(errorOf([&] { loadMeshFile(dir / "absent.obj"); }).find("absent.obj"), std::string::npos);
  writeText(dir / "q.mtl", "newmtl m\nmap_Kd missing-texture.png\n");
  writeText(dir / "q.obj", "mtllib q.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl m\nf 1/1 2/2 3/3\n");
  const std::string message = errorOf([&] { loadMeshFile(dir / "q.obj"); });
  EXPECT_NE(message.find("missing-texture.png"), std::string::npos) << message;
  writeText(dir / "empty.obj", "# nothing\n");
  EXPECT_NE(errorOf([&] { loadMeshFile(dir / "empty.obj"); }).find("empty.obj"), std::string::npos);
}

}  // namespace
}  // namespace hf::synth
