// OBJ files by selfsim's own reader (engine/model/obj_file): positions and faces in their forms,
// polygons cut into triangles that cover them exactly, the same mesh as the same box read as an
// STL by Assimp, and malformed lines refused with their line.
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/model/mesh_file.hpp"
#include "engine/model/obj_file.hpp"

using namespace selfsim;

namespace {

const std::string kMeshes =
    std::string(SELFSIM_SOURCE_DIR) + "/tests/data/robots/mesh_manipulator/meshes/";

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string obj_error(const std::string& text) {
  try {
    read_obj_text(text);
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "";
}

double area(const ObjGeometry& g, const std::array<int, 3>& t) {
  return (g.positions[t[1]] - g.positions[t[0]])
             .cross(g.positions[t[2]] - g.positions[t[0]])
             .norm() /
         2;
}

// Whether (x, y) lies inside the polygon of `xy` (even-odd rule).
bool inside(const std::vector<std::array<double, 2>>& xy, double x, double y) {
  bool in = false;
  for (std::size_t i = 0, j = xy.size() - 1; i < xy.size(); j = i++) {
    if ((xy[i][1] > y) != (xy[j][1] > y) &&
        x < xy[j][0] + (y - xy[j][1]) * (xy[i][0] - xy[j][0]) / (xy[i][1] - xy[j][1])) {
      in = !in;
    }
  }
  return in;
}

// A mesh's triangles as sets of corner coordinates, whatever the vertex numbering.
std::multiset<std::multiset<std::array<double, 3>>> corner_sets(const TriangleMesh& mesh) {
  std::multiset<std::multiset<std::array<double, 3>>> sets;
  for (const auto& t : mesh.triangles) {
    std::multiset<std::array<double, 3>> corners;
    for (int c : t)
      corners.insert({mesh.vertices[c].x(), mesh.vertices[c].y(), mesh.vertices[c].z()});
    sets.insert(corners);
  }
  return sets;
}

}  // namespace

TEST_CASE("an OBJ's positions and triangles are read as written, single precision", "[obj]") {
  const ObjGeometry box = read_obj_text(file_text(kMeshes + "forearm.obj"));
  REQUIRE(box.positions.size() == 8);
  REQUIRE(box.triangles.size() == 12);
  // The first face `f 1 2 4`: positions in the order the faces first use them.
  CHECK(box.triangles[0] == std::array<int, 3>{0, 1, 2});
  CHECK(box.positions[2].x() == double(-0.4f));
  CHECK(box.positions[2].z() == double(1.4f));
  CHECK(box.positions[2].z() != 1.4);
}

TEST_CASE("an OBJ box reads as the same mesh as the same box written as an STL", "[obj]") {
  // Assimp read the OBJ before selfsim's reader did: its STL reader gives the mesh it gave.
  const std::string obj = file_text(kMeshes + "forearm.obj");
  const ObjGeometry box = read_obj_text(obj);
  std::string stl = "solid box\n";
  const std::vector<std::string> lines = [&] {
    std::vector<std::string> v;
    std::string line;
    for (char c : obj + "\n") {
      if (c == '\n') {
        if (line.rfind("v ", 0) == 0) v.push_back(line.substr(2));
        line.clear();
      } else {
        line += c;
      }
    }
    return v;
  }();
  for (const auto& t : box.triangles) {
    stl += " facet normal 0 0 0\n  outer loop\n";
    for (int c : t) {
      // The positions in the order first used: find each one's line again by its value.
      for (const std::string& text : lines) {
        float x, y, z;
        REQUIRE(std::sscanf(text.c_str(), "%f %f %f", &x, &y, &z) == 3);
        if (double(x) == box.positions[c].x() && double(y) == box.positions[c].y() &&
            double(z) == box.positions[c].z()) {
          stl += "   vertex " + text + "\n";
          break;
        }
      }
    }
    stl += "  endloop\n endfacet\n";
  }
  stl += "endsolid box\n";
  const Vec3 scale(0.1, 0.1, 0.1);
  const auto from_obj = read_mesh_bytes(obj, "obj", "box.obj", scale, kMaxMeshTriangles);
  const auto from_stl = read_mesh_bytes(stl, "stl", "box.stl", scale, kMaxMeshTriangles);
  CHECK(from_obj->vertices.size() == from_stl->vertices.size());
  CHECK(from_obj->offset == from_stl->offset);
  CHECK(from_obj->half_extents == from_stl->half_extents);
  CHECK(corner_sets(*from_obj) == corner_sets(*from_stl));
  // The extension picks the reader in any case.
  CHECK(corner_sets(*read_mesh_bytes(obj, "OBJ", "box.OBJ", scale, 12)) == corner_sets(*from_obj));
}

TEST_CASE("OBJ corners in every form, counted back, W, comments and continued lines", "[obj]") {
  const ObjGeometry g = read_obj_text(
      "# a square and a triangle\n"
      "mtllib none.mtl\r\n"
      "o square\n"
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0 # the fourth\n"
      "vt 0 0\nvn 0 0 1\n"
      "g face\nusemtl red\ns off\n"
      "f 1/1 2/1/1 3//1 \\\n  4\n"
      "v 0 0 2 2\n"
      "f -1 -5 -4\n"
      "l 1 2\np 3\nf 1 2\n");
  REQUIRE(g.positions.size() == 5);
  CHECK(g.positions[4] == Vec3(0, 0, 1));  // `v 0 0 2 2`: divided by W
  // The square (convex): a fan from its first corner; then the triangle, counted back.
  REQUIRE(g.triangles.size() == 3);
  CHECK(g.triangles[0] == std::array<int, 3>{0, 1, 2});
  CHECK(g.triangles[1] == std::array<int, 3>{0, 2, 3});
  CHECK(g.triangles[2] == std::array<int, 3>{4, 0, 1});
  // A face may name a position given after it.
  CHECK(read_obj_text("f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n").triangles.size() == 1);
}

TEST_CASE("a polygon that is not convex is cut into triangles that cover it exactly", "[obj]") {
  // An arrow, a U and a comb, in the xz plane and wound either way.
  const std::vector<std::vector<std::array<double, 2>>> polygons = {
      {{0, 0}, {4, 2}, {0, 4}, {1, 2}},
      {{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}},
      {{0, 0}, {5, 0}, {5, 2}, {4, 1}, {3, 2}, {2, 1}, {1, 2}, {0, 1}},
  };
  for (const auto& polygon : polygons) {
    for (const bool reversed : {false, true}) {
      std::vector<std::array<double, 2>> xy = polygon;
      if (reversed) xy.assign(polygon.rbegin(), polygon.rend());
      std::string text;
      for (const auto& p : xy)
        text += "v " + std::to_string(p[0]) + " 7 " + std::to_string(p[1]) + "\n";
      text += "f";
      for (std::size_t i = 1; i <= xy.size(); ++i) text += " " + std::to_string(i);
      const ObjGeometry g = read_obj_text(text + "\n");
      REQUIRE(g.triangles.size() == xy.size() - 2);
      double polygon_area = 0, sum = 0;
      for (std::size_t i = 0; i < xy.size(); ++i) {
        const auto& a = xy[i];
        const auto& b = xy[(i + 1) % xy.size()];
        polygon_area += (a[0] * b[1] - b[0] * a[1]) / 2;
      }
      for (const auto& t : g.triangles) {
        sum += area(g, t);
        const Vec3 centre = (g.positions[t[0]] + g.positions[t[1]] + g.positions[t[2]]) / 3;
        CHECK(inside(xy, centre.x(), centre.z()));
        const Vec3 normal =
            (g.positions[t[1]] - g.positions[t[0]]).cross(g.positions[t[2]] - g.positions[t[0]]);
        CHECK(normal.y() * (polygon_area > 0 ? -1 : 1) > 0);  // every triangle wound as the face
      }
      CHECK(sum == Approx(std::fabs(polygon_area)));
    }
  }
}

TEST_CASE("malformed OBJ lines are refused with their line", "[obj]") {
  CHECK(obj_error("v 0 0 0\nv 1 0\n") ==
        "line 2: a vertex is `v X Y Z` (or `v X Y Z W`, or `v X Y Z R G B`), not 2 numbers");
  CHECK(obj_error("v 0 0 0x1\n").rfind("line 1: `0x1`: hex numbers are not read", 0) == 0);
  CHECK(obj_error("v 0 0 nan\n").rfind("line 1: `nan`: ", 0) == 0);
  CHECK(obj_error("v 0 0 1e39\n") == "line 1: `1e39` is too large a coordinate");
  CHECK(obj_error("v 1 1 1 0\n") == "line 1: a vertex's W is 0");
  CHECK(obj_error("v 0 0 0\n\n\\\n\nf 0 1 1\n") ==
        "line 5: face corner `0` names vertex 0: OBJ counts from 1");
  CHECK(obj_error("v 0 0 0\nf -2 1 1\n") ==
        "line 2: face corner `-2` counts back past the first vertex (1 so far)");
  CHECK(obj_error("v 0 0 0\nf 1 2 3\nf 1 1 1\n") ==
        "line 2: a face names vertex 3, but the file has 1");
  CHECK(obj_error("v 0 0 0\nf 1/2/3/4 1 1\n") ==
        "line 2: `1/2/3/4` is not a face corner (I, I/T, I/T/N or I//N)");
  CHECK(obj_error("v 0 0 0\nf 1 a 1\n") ==
        "line 2: `a` is not a face corner (I, I/T, I/T/N or I//N)");
  CHECK(obj_error("v 0 0 0\nf 1 1 1/\n") ==
        "line 2: `1/` is not a face corner (I, I/T, I/T/N or I//N)");
  std::string big = "v 0 0 0\nf";
  for (int i = 0; i <= kMaxObjFaceCorners; ++i) big += " 1";
  CHECK(obj_error(big) ==
        "line 2: a face has 257 corners, more than 256 (the most an OBJ face may have)");
}
