// The triangle caps of robot meshes: 200,000 a file, 1,000,000 a robot, each reached exactly by
// a binary STL the test writes (never stored), and one triangle past it refused with its place.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "dsl/diagnostics.hpp"
#include "engine/model/mesh.hpp"
#include "engine/model/robot_model.hpp"
#include "engine/model/robot_urdf.hpp"

using namespace selfsim;
namespace fs = std::filesystem;

namespace {

// A binary STL of `count` small triangles, each its own (none are joined or degenerate).
void write_stl(const fs::path& path, int count) {
  std::ofstream out(path, std::ios::binary);
  const std::string header(80, ' ');
  out.write(header.data(), 80);
  const std::uint32_t n = static_cast<std::uint32_t>(count);
  out.write(reinterpret_cast<const char*>(&n), 4);
  for (int i = 0; i < count; ++i) {
    const float x = static_cast<float>(i % 1000) * 0.001f;
    const float y = static_cast<float>(i / 1000) * 0.001f;
    const float facet[12] = {0, 0, 1, x, y, 0, x + 0.0005f, y, 0, x, y + 0.0005f, 0};
    out.write(reinterpret_cast<const char*>(facet), sizeof facet);
    const std::uint16_t attributes = 0;
    out.write(reinterpret_cast<const char*>(&attributes), 2);
  }
}

// A URDF of one link whose collisions are `mesh` at the scales 1, 2, ... `collisions`, then
// `last` if given.
void write_urdf(const fs::path& path, const fs::path& mesh, int collisions,
                const fs::path& last = {}) {
  std::ofstream out(path);
  out << "<robot name=\"big\">\n  <link name=\"base_link\">\n";
  for (int i = 1; i <= collisions; ++i) {
    out << "    <collision><geometry><mesh filename=\"" << mesh.string() << "\" scale=\"" << i
        << " " << i << " " << i << "\"/></geometry></collision>\n";
  }
  if (!last.empty()) {
    out << "    <collision><geometry><mesh filename=\"" << last.string()
        << "\"/></geometry></collision>\n";
  }
  out << "  </link>\n</robot>\n";
}

struct Folder {
  fs::path path = fs::temp_directory_path() / ("selfsim_mesh_caps_" + std::to_string(::getpid()));
  Folder() { fs::create_directories(path); }
  ~Folder() { fs::remove_all(path); }
};

std::string read_error(const fs::path& urdf, RobotModel& model) {
  try {
    read_urdf(model, urdf.string());
  } catch (const InputError& error) {
    return error.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("a mesh file of as many triangles as the cap reads; one more is refused at its place",
          "[mesh][caps]") {
  const Folder folder;
  const fs::path mesh = folder.path / "big.stl";
  const fs::path urdf = folder.path / "big.urdf";
  write_urdf(urdf, mesh, 1);
  write_stl(mesh, kMaxMeshTriangles);
  RobotModel full;
  REQUIRE(read_error(urdf, full) == "(no error)");
  REQUIRE(full.links()[full.find_link("base_link")].shapes[0].shape.mesh->triangles.size() ==
          static_cast<std::size_t>(kMaxMeshTriangles));
  write_stl(mesh, kMaxMeshTriangles + 1);
  RobotModel over;
  REQUIRE(read_error(urdf, over) ==
          urdf.string() + ":3: error: link `base_link`: mesh `" + mesh.string() +
              "`: cannot read `" + mesh.string() +
              "`: it has more than 200000 triangles (the most a mesh may have; docs/scene.md)");
}

TEST_CASE("a robot's meshes are refused past 1,000,000 triangles together, at the mesh past it",
          "[mesh][caps]") {
  // The same file at five scales is five meshes: 1,000,000 triangles read; a sixth mesh of one
  // triangle is refused before it is read. (Another file: the URDF reader places a mesh error
  // at the first element naming its file, so a sixth scale of big.stl would be placed at line 3.)
  const Folder folder;
  const fs::path mesh = folder.path / "big.stl";
  const fs::path small = folder.path / "small.stl";
  const fs::path urdf = folder.path / "big.urdf";
  write_stl(mesh, kMaxMeshTriangles);
  write_stl(small, 1);
  write_urdf(urdf, mesh, kMaxRobotTriangles / kMaxMeshTriangles);
  RobotModel full;
  REQUIRE(read_error(urdf, full) == "(no error)");
  write_urdf(urdf, mesh, kMaxRobotTriangles / kMaxMeshTriangles, small);
  RobotModel over;
  REQUIRE(read_error(urdf, over) == urdf.string() + ":8: error: link `base_link`: mesh `" +
                                        small.string() +
                                        "`: the robot's meshes have more than 1000000 triangles "
                                        "together (docs/scene.md)");
}
