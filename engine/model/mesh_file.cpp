// Mesh files through Assimp: every mesh of the file's node tree, placed by the nodes' transforms.
#include "engine/model/mesh_file.hpp"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "dsl/diagnostics.hpp"
#include "dsl/input_file.hpp"
#include "dsl/names.hpp"
#include "dsl/numbers.hpp"

namespace selfsim {

namespace {

// Node trees nested deeper than this are refused (the walk below is recursive).
constexpr int kMaxNodeDepth = 64;

// Coordinates (m, after scaling) a link's mesh may reach.
constexpr double kMaxMeshCoordinate = 100;

struct Collector {
  const aiScene& scene;
  Vec3 scale;
  int max_triangles;
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;

  void add_node(const aiNode& node, const aiMatrix4x4& parent, int depth) {
    if (depth > kMaxNodeDepth) {
      throw std::runtime_error("its node tree is nested more than " +
                               std::to_string(kMaxNodeDepth) + " deep");
    }
    const aiMatrix4x4 transform = parent * node.mTransformation;
    for (unsigned m = 0; m < node.mNumMeshes; ++m) {
      if (node.mMeshes[m] >= scene.mNumMeshes) throw std::runtime_error("a node names no mesh");
      add_mesh(*scene.mMeshes[node.mMeshes[m]], transform);
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c) {
      add_node(*node.mChildren[c], transform, depth + 1);
    }
  }

  void add_mesh(const aiMesh& mesh, const aiMatrix4x4& transform) {
    const int base = int(vertices.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = transform * mesh.mVertices[v];
      const Vec3 point(double(p.x) * scale.x(), double(p.y) * scale.y(), double(p.z) * scale.z());
      if (!(point.cwiseAbs().maxCoeff() <= kMaxMeshCoordinate)) {
        throw std::runtime_error("a vertex is not finite or lies farther than " +
                                 format_number(kMaxMeshCoordinate) + " m from the origin");
      }
      vertices.push_back(point);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines (SortByPType keeps none)
      std::array<int, 3> triangle{};
      for (int k = 0; k < 3; ++k) {
        if (face.mIndices[k] >= mesh.mNumVertices)
          throw std::runtime_error("a face names no vertex");
        triangle[k] = base + int(face.mIndices[k]);
      }
      // A triangle without area blocks nothing and collides with nothing.
      const Vec3 normal = (vertices[triangle[1]] - vertices[triangle[0]])
                              .cross(vertices[triangle[2]] - vertices[triangle[0]]);
      if (!(normal.squaredNorm() > 0)) continue;
      if (int(triangles.size()) >= max_triangles) {
        throw std::runtime_error("it has more than " + std::to_string(max_triangles) +
                                 " triangles (the most a mesh may have; docs/scene.md)");
      }
      triangles.push_back(triangle);
    }
  }
};

}  // namespace

std::shared_ptr<const TriangleMesh> read_mesh_file(const std::string& path,
                                                   const std::string& written, const Vec3& scale,
                                                   int max_triangles) {
  const std::string problem = input_file_problem(path);
  if (!problem.empty()) throw std::runtime_error(problem);
  std::string bytes;
  try {
    bytes = read_input_file(path, "the mesh file");
  } catch (const InputError& error) {
    throw std::runtime_error(error.diagnostic().message);
  }
  if (bytes.empty()) throw std::runtime_error("the file is empty");
  const std::size_t dot = path.find_last_of('.');
  const std::size_t slash = path.find_last_of('/');
  const std::string extension =
      dot == std::string::npos || (slash != std::string::npos && dot < slash)
          ? std::string()
          : path.substr(dot + 1);
  Assimp::Importer importer;
  // ROS's convention: z is up, whatever up axis a COLLADA file declares (Assimp would turn the
  // model to its own y-up convention); the file's unit still scales it.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene =
      importer.ReadFileFromMemory(bytes.data(), bytes.size(),
                                  aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                      aiProcess_SortByPType | aiProcess_ValidateDataStructure,
                                  extension.c_str());
  if (scene == nullptr) {
    throw std::runtime_error(std::string("not a mesh Assimp can read: ") +
                             importer.GetErrorString());
  }
  if (scene->mRootNode == nullptr) throw std::runtime_error("the file holds no meshes");
  Collector collector{*scene, scale, max_triangles, {}, {}};
  collector.add_node(*scene->mRootNode, aiMatrix4x4(), 0);
  if (collector.triangles.empty()) {
    throw std::runtime_error("the file holds no triangles (a collision mesh needs some)");
  }
  std::shared_ptr<TriangleMesh> mesh =
      TriangleMesh::build(std::move(collector.vertices), std::move(collector.triangles));
  mesh->source = written;
  mesh->scale = scale;
  return mesh;
}

}  // namespace selfsim
