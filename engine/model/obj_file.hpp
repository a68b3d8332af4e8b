// OBJ mesh files read by selfsim itself (not through Assimp): the `v` positions and the `f`
// faces, triangulated.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "engine/model/geometry.hpp"

namespace selfsim {

/// The most corners one OBJ face may have, and the most all of a file's faces may have together.
inline constexpr int kMaxObjFaceCorners = 256;
inline constexpr int kMaxObjCorners = 800000;

/// An OBJ file's geometry: the positions its faces use, in the order they first use them, and
/// the faces' triangles as indices into them (a polygon split into triangles in its plane: a fan
/// when it is convex, ears cut off when it is not).
struct ObjGeometry {
  std::vector<Vec3> positions;
  std::vector<std::array<int, 3>> triangles;
};

/// Reads an OBJ file's text. `v X Y Z` (also `v X Y Z W`, divided by W, and `v X Y Z R G B`, the
/// colour ignored) gives a position, read at single precision as Assimp reads the other formats;
/// `f A B C ...` a face, each corner `I`, `I/T`, `I/T/N` or `I//N` with I from 1 (or negative,
/// counted back from the last position so far). Faces of one or two corners (points, lines) and
/// every other statement (`vt`, `vn`, `o`, `g`, `s`, `usemtl`, `mtllib`, `l`, `p`, ...) are not
/// geometry a collision mesh uses and are skipped; `#` starts a comment and a line ending in `\`
/// goes on on the next. On a malformed line, throws `std::runtime_error` starting "line N: ".
ObjGeometry read_obj_text(const std::string& text);

}  // namespace selfsim
