// Reading a mesh file (STL, COLLADA, OBJ, through Assimp) into a robot link's triangles.
#pragma once

#include <memory>
#include <string>

#include "engine/model/mesh.hpp"

namespace selfsim {

/// Reads the mesh file at `path` (STL, COLLADA .dae, OBJ: OBJ by read_obj_text, any other
/// format Assimp reads, chosen by the file's extension and contents), every vertex multiplied
/// by `scale`, into a centred mesh
/// whose `source` is `written` (the name the URDF gives). At most `max_triangles` triangles
/// (kMaxMeshTriangles or what the robot's budget leaves). On any problem (unreadable, not a
/// mesh, no triangles, too many, not finite) throws `std::runtime_error` with the reason, for
/// the caller to place at the URDF element.
std::shared_ptr<const TriangleMesh> read_mesh_file(const std::string& path,
                                                   const std::string& written, const Vec3& scale,
                                                   int max_triangles);

/// read_mesh_file on a file's bytes: `extension` (without the dot, any case; may be empty) picks
/// the format as the file's name would.
std::shared_ptr<const TriangleMesh> read_mesh_bytes(const std::string& bytes,
                                                    const std::string& extension,
                                                    const std::string& written, const Vec3& scale,
                                                    int max_triangles);

}  // namespace selfsim
