#include "hf/fusion/SurfaceMesh.h"

#include <cstring>
#include <string>

#include "hf/core/Error.h"
#include "hf/io/AtomicFile.h"

namespace hf::fusion {
namespace {

template <class T>
void append(std::vector<std::uint8_t>& bytes, const T& value) {
  const std::size_t at = bytes.size();
  bytes.resize(at + sizeof(T));
  std::memcpy(bytes.data() + at, &value, sizeof(T));  // x86 and ARM hosts are little-endian
}

}  // namespace

void writePlyBinary(const std::filesystem::path& path, const SurfaceMesh& mesh) {
  const std::size_t vertices = mesh.positions.size();
  HF_REQUIRE(mesh.normals.size() == vertices && mesh.colors.size() == vertices,
             "writePlyBinary " + path.string() + ": the mesh has " + std::to_string(vertices) + " positions, " +
                 std::to_string(mesh.normals.size()) + " normals and " + std::to_string(mesh.colors.size()) +
                 " colours");
  for (const auto& t : mesh.triangles)
    for (std::uint32_t i : t)
      HF_REQUIRE(i < vertices, "writePlyBinary " + path.string() + ": a triangle refers to vertex " +
                                   std::to_string(i) + " of " + std::to_string(vertices));
  const std::string header = "ply\nformat binary_little_endian 1.0\ncomment HoughFusion TSDF mesh, metres, world frame\n"
                             "element vertex " + std::to_string(vertices) +
                             "\nproperty float x\nproperty float y\nproperty float z\n"
                             "property float nx\nproperty float ny\nproperty float nz\n"
                             "property uchar red\nproperty uchar green\nproperty uchar blue\n"
                             "element face " + std::to_string(mesh.triangles.size()) +
                             "\nproperty list uchar int vertex_indices\nend_header\n";
  std::vector<std::uint8_t> bytes(header.begin(), header.end());
  bytes.reserve(bytes.size() + vertices * 27 + mesh.triangles.size() * 13);
  for (std::size_t i = 0; i < vertices; ++i) {
    append(bytes, mesh.positions[i]);
    append(bytes, mesh.normals[i]);
    append(bytes, mesh.colors[i]);
  }
  for (const auto& t : mesh.triangles) {
    append(bytes, std::uint8_t(3));
    for (std::uint32_t i : t) append(bytes, std::int32_t(i));
  }
  io::writeFileAtomic(path, std::span<const std::uint8_t>(bytes));
}

}  // namespace hf::fusion
