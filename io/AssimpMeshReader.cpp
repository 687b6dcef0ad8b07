// STL, OBJ, PLY, OFF and glTF meshes through assimp (the only file that touches assimp).
// No post-processing step runs (Triangulate would split the quads; JoinIdenticalVertices compares
// normals too): corners are welded here by exact position, after the node transforms. Faces of 1
// or 2 corners (points, lines) and faces that collapse to fewer than 3 distinct corners (no area)
// are skipped; polygons of more than 4 corners are an error.
#include <assimp/scene.h>
#include <assimp/Importer.hpp>
#include <fstream>
#include <sstream>

#include "core/Error.hpp"
#include "io/MeshBuild.hpp"
#include "io/MeshReader.hpp"

namespace flexwave {
namespace {

void add_node_meshes(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
                     meshbuild::MeshBuilder& b, const std::string& filename) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  for (unsigned k = 0; k < node.mNumMeshes; ++k) {
    if (node.mMeshes[k] >= scene.mNumMeshes) continue;
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[k]];
    std::string name = mesh.mName.C_Str();
    if (name.empty()) name = node.mName.C_Str();
    if (name.empty()) name = "body";
    const int group = b.group(name);
    std::vector<int> index(mesh.mNumVertices);
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = transform * mesh.mVertices[v];
      const Eigen::Vector3d x(p.x, p.y, p.z);
      if (!x.allFinite())
        throw InputError(filename,
                         "vertex " + std::to_string(v) + " of mesh '" + name + "' is not finite",
                         "fix the coordinates");
      index[v] = b.add_welded_node(x);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices < 3) continue;
      if (face.mNumIndices > 4)
        throw InputError(filename,
                         "face " + std::to_string(f) + " of mesh '" + name + "' has " +
                             std::to_string(face.mNumIndices) + " corners",
                         "split polygons into triangles and quadrilaterals");
      std::array<int, 4> corners{};
      for (unsigned c = 0; c < face.mNumIndices; ++c) {
        if (face.mIndices[c] >= mesh.mNumVertices)
          throw InputError(filename, "face " + std::to_string(f) + " names a missing vertex",
                           "fix the face list");
        corners[c] = index[face.mIndices[c]];
      }
      b.add_element(corners, static_cast<int>(face.mNumIndices), group);
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c)
    if (node.mChildren[c]) add_node_meshes(scene, *node.mChildren[c], transform, b, filename);
}

SurfaceMesh from_scene(const aiScene* scene, const Assimp::Importer& importer,
                       const std::string& filename) {
  if (!scene || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || !scene->mRootNode)
    throw InputError(filename, std::string("cannot be read: ") + importer.GetErrorString(),
                     "check that the file is a valid STL, OBJ, PLY, OFF or glTF file");
  meshbuild::MeshBuilder b;
  add_node_meshes(*scene, *scene->mRootNode, aiMatrix4x4(), b, filename);
  SurfaceMesh m = b.finish();
  if (m.elements.empty())
    throw InputError(filename, "has no triangles or quadrilaterals", "is this the right file?");
  return m;
}

}  // namespace

SurfaceMesh read_assimp_mesh(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(path.string(), "cannot be opened (missing file or no permission)",
                     "check the mesh path (relative to the case directory)");
  Assimp::Importer importer;
  const aiScene* scene = nullptr;
  try {
    scene = importer.ReadFile(path.string(), 0);
  } catch (const std::exception& e) {
    throw InputError(path.string(), std::string("cannot be read: ") + e.what(),
                     "check that the file is a valid STL, OBJ, PLY, OFF or glTF file");
  }
  return from_scene(scene, importer, path.string());
}

SurfaceMesh read_assimp_mesh(const std::string& buffer, const std::string& extension,
                             const std::string& filename) {
  if (buffer.empty()) throw InputError(filename, "is empty", "give a mesh file");
  Assimp::Importer importer;
  const aiScene* scene = nullptr;
  try {
    scene = importer.ReadFileFromMemory(buffer.data(), buffer.size(), 0, extension.c_str());
  } catch (const std::exception& e) {
    throw InputError(filename, std::string("cannot be read: ") + e.what(),
                     "check that the file is a valid STL, OBJ, PLY, OFF or glTF file");
  }
  return from_scene(scene, importer, filename);
}

}  // namespace flexwave
