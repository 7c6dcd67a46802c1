#include "hf/synth/MeshLoader.h"

#include <system_error>

#include "hf/Config.h"
#include "hf/core/Error.h"

#if HF_HAVE_ASSIMP
#include <assimp/GltfMaterial.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <map>

#include "hf/io/Jpeg.h"
#include "hf/io/Png.h"
#endif

namespace hf::synth {

bool meshFilesSupported() { return HF_HAVE_ASSIMP != 0; }

#if HF_HAVE_ASSIMP
namespace {

bool isJpeg(std::span<const std::uint8_t> bytes) { return bytes.size() > 2 && bytes[0] == 0xFF && bytes[1] == 0xD8; }

// An embedded texture: compressed (PNG/JPEG bytes, mHeight == 0) or raw BGRA texels.
Image<Rgb8> decodeEmbedded(const aiTexture& texture, const std::string& name) {
  if (texture.mHeight == 0) {
    const std::span<const std::uint8_t> bytes(reinterpret_cast<const std::uint8_t*>(texture.pcData), texture.mWidth);
    return isJpeg(bytes) ? io::decodeJpegRgb(bytes, name) : io::decodePngRgb(bytes, name);
  }
  Image<Rgb8> image(int(texture.mWidth), int(texture.mHeight));
  for (unsigned y = 0; y < texture.mHeight; ++y)
    for (unsigned x = 0; x < texture.mWidth; ++x) {
      const aiTexel& t = texture.pcData[y * texture.mWidth + x];
      image(int(x), int(y)) = Rgb8{t.r, t.g, t.b};
    }
  return image;
}

class TextureCache {
 public:
  TextureCache(const aiScene& scene, std::filesystem::path folder, std::string fileName)
      : scene_(scene), folder_(std::move(folder)), fileName_(std::move(fileName)) {}

  std::shared_ptr<const Texture> get(const std::string& reference) {
    if (auto it = cache_.find(reference); it != cache_.end()) return it->second;
    std::shared_ptr<const Texture> texture;
    const std::string name = fileName_ + ": texture " + reference;
    if (const aiTexture* embedded = scene_.GetEmbeddedTexture(reference.c_str())) {
      texture = std::make_shared<const Texture>(decodeEmbedded(*embedded, name), reference);
    } else {
      std::string relative = reference;
      for (char& c : relative)
        if (c == '\\') c = '/';
      const std::filesystem::path path = folder_ / relative;
      std::error_code ec;
      if (!std::filesystem::exists(path, ec))
        throw Error(fileName_ + ": texture " + reference + " not found (looked for " + path.string() + ")");
      texture = std::make_shared<const Texture>(io::readColorImage(path), reference);
    }
    cache_.emplace(reference, texture);
    return texture;
  }

 private:
  const aiScene& scene_;
  std::filesystem::path folder_;
  std::string fileName_;
  std::map<std::string, std::shared_ptr<const Texture>> cache_;
};

Eigen::Vector3f linearColour(const aiColor4D& c) { return {c.r, c.g, c.b}; }

Material convertMaterial(const aiMaterial& source, TextureCache& textures) {
  Material material;
  aiString name;
  if (source.Get(AI_MATKEY_NAME, name) == AI_SUCCESS) material.name = name.C_Str();

  // glTF materials carry a base colour texture and factor; OBJ/DAE a diffuse map and Kd.
  aiString path;
  aiTextureType textureType = aiTextureType_NONE;
  for (aiTextureType type : {aiTextureType_BASE_COLOR, aiTextureType_DIFFUSE})
    if (source.GetTextureCount(type) > 0 && source.GetTexture(type, 0, &path) == AI_SUCCESS) {
      textureType = type;
      break;
    }
  aiColor4D factor(0.8f, 0.8f, 0.8f, 1.0f);
  const bool hasBaseColour = source.Get(AI_MATKEY_BASE_COLOR, factor) == AI_SUCCESS;
  if (textureType != aiTextureType_NONE) {
    material.texture = textures.get(path.C_Str());
    // An OBJ's Kd beside map_Kd is usually an exporter default (0.8), not a tint; a
    // glTF base colour factor is a real tint.
    material.albedo = hasBaseColour ? linearColour(factor) : Eigen::Vector3f::Ones();
    aiUVTransform transform;
    if (source.Get(AI_MATKEY_UVTRANSFORM(textureType, 0), transform) == AI_SUCCESS) {
      const float c = std::cos(transform.mRotation), s = std::sin(transform.mRotation);
      material.uvTransform << transform.mScaling.x * c, -transform.mScaling.y * s, transform.mTranslation.x,
          transform.mScaling.x * s, transform.mScaling.y * c, transform.mTranslation.y;
    }
  } else if (hasBaseColour) {
    material.albedo = linearColour(factor);
  } else if (aiColor4D diffuse; source.Get(AI_MATKEY_COLOR_DIFFUSE, diffuse) == AI_SUCCESS) {
    material.albedo = linearColour(diffuse);
  }
  material.albedo = material.albedo.cwiseMax(0.0f).cwiseMin(1.0f);
  return material;
}

}  // namespace

Mesh loadMeshFile(const std::filesystem::path& path) {
  const std::string fileName = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw Error("mesh file " + fileName + " not found");
  Assimp::Importer importer;
  // PreTransformVertices bakes node transforms into one flat list of meshes; normals are
  // generated where the file has none, with a crease angle so boxes stay faceted.
  importer.SetPropertyFloat(AI_CONFIG_PP_GSN_MAX_SMOOTHING_ANGLE, 60.0f);
  constexpr unsigned kFlags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_GenSmoothNormals |
                              aiProcess_PreTransformVertices | aiProcess_SortByPType | aiProcess_FindDegenerates |
                              aiProcess_FindInvalidData;
  const aiScene* scene = importer.ReadFile(fileName, kFlags);
  if (!scene || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || !scene->HasMeshes())
    throw Error("cannot load mesh file " + fileName + ": " +
                (scene && !scene->HasMeshes() ? std::string("it holds no meshes") : importer.GetErrorString()));

  TextureCache textures(*scene, path.parent_path(), fileName);
  Mesh result;
  for (unsigned m = 0; m < scene->mNumMaterials; ++m) result.materials.push_back(convertMaterial(*scene->mMaterials[m], textures));
  if (result.materials.empty()) result.materials.emplace_back();

  const bool anyUvs = [&] {
    for (unsigned i = 0; i < scene->mNumMeshes; ++i)
      if (scene->mMeshes[i]->HasTextureCoords(0)) return true;
    return false;
  }();
  const bool anyColours = [&] {
    for (unsigned i = 0; i < scene->mNumMeshes; ++i)
      if (scene->mMeshes[i]->HasVertexColors(0)) return true;
    return false;
  }();
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    const aiMesh& mesh = *scene->mMeshes[i];
    if (!(mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;  // points and lines
    const int base = int(result.positions.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D& p = mesh.mVertices[v];
      result.positions.emplace_back(p.x, p.y, p.z);
      if (mesh.HasNormals())
        result.normals.emplace_back(mesh.mNormals[v].x, mesh.mNormals[v].y, mesh.mNormals[v].z);
      else
        result.normals.emplace_back(0.0f, 0.0f, 0.0f);
      if (anyUvs) {
        if (mesh.HasTextureCoords(0))
          result.uvs.emplace_back(mesh.mTextureCoords[0][v].x, mesh.mTextureCoords[0][v].y);
        else
          result.uvs.emplace_back(0.0f, 0.0f);
      }
      if (anyColours) {
        if (mesh.HasVertexColors(0)) {
          const aiColor4D& c = mesh.mColors[0][v];
          result.colours.emplace_back(c.r, c.g, c.b);
        } else {
          result.colours.emplace_back(1.0f, 1.0f, 1.0f);
        }
      }
    }
    const std::uint32_t material = mesh.mMaterialIndex < result.materials.size() ? mesh.mMaterialIndex : 0;
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;
      result.triangles.emplace_back(base + int(face.mIndices[0]), base + int(face.mIndices[1]), base + int(face.mIndices[2]));
      result.triangleMaterials.push_back(material);
    }
  }
  if (result.triangles.empty()) throw Error("mesh file " + fileName + " holds no triangles");
  result.validate("mesh file " + fileName);
  return result;
}

#else

Mesh loadMeshFile(const std::filesystem::path& path) {
  throw Error("cannot load mesh file " + path.string() +
              ": this build has no Assimp (configure with HF_WITH_ASSIMP=ON after installing libassimp-dev), "
              "use a procedural model instead");
}

#endif

}  // namespace hf::synth
