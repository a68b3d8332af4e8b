// Mesh files: OBJ by our own reader, the other formats through Assimp (every mesh of the file's
// node tree, placed by the nodes' transforms).
#include "engine/model/mesh_file.hpp"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <array>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "dsl/diagnostics.hpp"
#include "dsl/input_file.hpp"
#include "dsl/names.hpp"
#include "dsl/numbers.hpp"
#include "engine/model/obj_file.hpp"

namespace selfsim {

namespace {

// Node trees nested deeper than this are refused (the walk below is recursive).
constexpr int kMaxNodeDepth = 64;

// Coordinates (m, after scaling) a link's mesh may reach.
constexpr double kMaxMeshCoordinate = 100;

// The triangles of a file being read, scaled and checked, whatever format gives them.
struct Collector {
  Vec3 scale;
  int max_triangles;
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;

  void add_vertex(double x, double y, double z) {
    const Vec3 point(x * scale.x(), y * scale.y(), z * scale.z());
    if (!(point.cwiseAbs().maxCoeff() <= kMaxMeshCoordinate)) {
      throw std::runtime_error("a vertex is not finite or lies farther than " +
                               format_number(kMaxMeshCoordinate) + " m from the origin");
    }
    vertices.push_back(point);
  }

  // Corners are indices into `vertices`.
  void add_triangle(const std::array<int, 3>& triangle) {
    // A triangle without area blocks nothing and collides with nothing.
    const Vec3 normal = (vertices[triangle[1]] - vertices[triangle[0]])
                            .cross(vertices[triangle[2]] - vertices[triangle[0]]);
    if (!(normal.squaredNorm() > 0)) return;
    if (int(triangles.size()) >= max_triangles) {
      throw std::runtime_error("it has more than " + std::to_string(max_triangles) +
                               " triangles (the most a mesh may have; docs/scene.md)");
    }
    triangles.push_back(triangle);
  }
};

// Every mesh of an Assimp scene's node tree, placed by the nodes' transforms.
struct SceneWalk {
  const aiScene& scene;
  Collector& out;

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
    const int base = int(out.vertices.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = transform * mesh.mVertices[v];
      out.add_vertex(double(p.x), double(p.y), double(p.z));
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
      out.add_triangle(triangle);
    }
  }
};

// STL, COLLADA and the other formats through Assimp.
void read_with_assimp(const std::string& bytes, const std::string& extension, Collector& out) {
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
  SceneWalk{*scene, out}.add_node(*scene->mRootNode, aiMatrix4x4(), 0);
}

// OBJ by our own reader: Assimp's fills a 16 MB buffer for every file it reads (4 ms each).
void read_obj(const std::string& bytes, Collector& out) {
  const ObjGeometry obj = read_obj_text(bytes);
  for (const Vec3& p : obj.positions) out.add_vertex(p.x(), p.y(), p.z());
  for (const std::array<int, 3>& triangle : obj.triangles) out.add_triangle(triangle);
}

bool is_obj(const std::string& extension) {
  return extension.size() == 3 && std::tolower(static_cast<unsigned char>(extension[0])) == 'o' &&
         std::tolower(static_cast<unsigned char>(extension[1])) == 'b' &&
         std::tolower(static_cast<unsigned char>(extension[2])) == 'j';
}

}  // namespace

std::shared_ptr<const TriangleMesh> read_mesh_bytes(const std::string& bytes,
                                                    const std::string& extension,
                                                    const std::string& written, const Vec3& scale,
                                                    int max_triangles) {
  if (bytes.empty()) throw std::runtime_error("the file is empty");
  Collector collector{scale, max_triangles, {}, {}};
  if (is_obj(extension)) {
    read_obj(bytes, collector);
  } else {
    read_with_assimp(bytes, extension, collector);
  }
  if (collector.triangles.empty()) {
    throw std::runtime_error("the file holds no triangles (a collision mesh needs some)");
  }
  std::shared_ptr<TriangleMesh> mesh =
      TriangleMesh::build(std::move(collector.vertices), std::move(collector.triangles));
  mesh->source = written;
  mesh->scale = scale;
  return mesh;
}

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
  const std::size_t dot = path.find_last_of('.');
  const std::size_t slash = path.find_last_of('/');
  const std::string extension =
      dot == std::string::npos || (slash != std::string::npos && dot < slash)
          ? std::string()
          : path.substr(dot + 1);
  return read_mesh_bytes(bytes, extension, written, scale, max_triangles);
}

}  // namespace selfsim
