// OBJ files read line by line: positions and faces; polygons cut into triangles in their plane.
#include "engine/model/obj_file.hpp"

#include <array>
#include <cfloat>
#include <cmath>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "dsl/numbers.hpp"

namespace selfsim {

namespace {

// Point-in-triangle tests the ear cutting of a file's non-convex faces may make together: a
// polygon of n corners takes about n * n, so a file of ordinary faces stays far below it, and a
// file built to make each cut look at every corner is refused instead of taking minutes.
constexpr long kMaxEarTests = 64L * kMaxObjCorners;

[[noreturn]] void fail(int line, const std::string& what) {
  throw std::runtime_error("line " + std::to_string(line) + ": " + what);
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

std::vector<std::string> split_words(const std::string& line) {
  std::vector<std::string> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !is_space(line[i])) ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

// A coordinate at single precision (the precision Assimp reads STL and COLLADA at).
float coordinate(const std::string& word, int line) {
  const std::optional<double> value = parse_decimal(word);
  if (!value) fail(line, "`" + word + "`: " + decimal_problem(word));
  if (!(std::fabs(*value) <= FLT_MAX)) fail(line, "`" + word + "` is too large a coordinate");
  return static_cast<float>(*value);
}

// An index field of a face corner: an optional minus and up to nine digits; false if not one.
bool read_index(const std::string& field, long& value) {
  const bool negative = !field.empty() && field[0] == '-';
  const std::size_t digits = field.size() - (negative ? 1 : 0);
  if (digits == 0 || digits > 9) return false;
  value = 0;
  for (std::size_t i = negative ? 1 : 0; i < field.size(); ++i) {
    if (field[i] < '0' || field[i] > '9') return false;
    value = value * 10 + (field[i] - '0');
  }
  if (negative) value = -value;
  return true;
}

// The position index (from 0) a corner `I[/T[/N]]` names; `count` positions are read so far.
// A positive index past them is checked when the whole file is read.
long corner_index(const std::string& word, long count, int line) {
  std::vector<std::string> fields(1);
  for (const char c : word) {
    if (c == '/') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  long index = 0, other = 0;
  bool ok = fields.size() <= 3 && read_index(fields[0], index);
  for (std::size_t f = 1; ok && f < fields.size(); ++f) {
    ok = (fields[f].empty() && f == 1 && fields.size() == 3) || read_index(fields[f], other);
  }
  if (!ok) fail(line, "`" + word + "` is not a face corner (I, I/T, I/T/N or I//N)");
  if (index == 0) fail(line, "face corner `" + word + "` names vertex 0: OBJ counts from 1");
  if (index < 0) {
    if (-index > count) {
      fail(line, "face corner `" + word + "` counts back past the first vertex (" +
                     std::to_string(count) + " so far)");
    }
    return count + index;
  }
  return index - 1;
}

struct Face {
  int line;
  std::size_t first;  // in the corner list
  int count;
};

// Cuts one polygon into triangles, appended to `out` in the polygon's winding.
class Triangulator {
 public:
  Triangulator(const std::vector<Vec3>& positions, std::vector<std::array<int, 3>>& out)
      : positions_(positions), out_(out) {}

  void add(const int* corners, int n, int line) {
    if (n == 3) {
      out_.push_back({corners[0], corners[1], corners[2]});
      return;
    }
    project(corners, n);
    bool convex = true;
    for (int i = 0; i < n && convex; ++i) convex = turn(i, (i + 1) % n, (i + 2) % n) >= 0;
    ring_.resize(n);
    for (int i = 0; i < n; ++i) ring_[i] = i;
    if (!convex) cut_ears(line);
    // What is left (all of a convex polygon, or one no ear could be cut from): a fan.
    for (std::size_t i = 1; i + 1 < ring_.size(); ++i) {
      out_.push_back({corners[ring_[0]], corners[ring_[i]], corners[ring_[i + 1]]});
    }
    corners_ = nullptr;
  }

 private:
  // The polygon in the coordinate plane its normal is closest to, counterclockwise.
  void project(const int* corners, int n) {
    corners_ = corners;
    Vec3 normal = Vec3::Zero();
    const Vec3& origin = positions_[corners[0]];
    for (int i = 1; i + 1 < n; ++i) {
      normal += (positions_[corners[i]] - origin).cross(positions_[corners[i + 1]] - origin);
    }
    int axis = 0;
    normal.cwiseAbs().maxCoeff(&axis);
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const double flip = normal[axis] < 0 ? -1 : 1;
    flat_.resize(n);
    for (int i = 0; i < n; ++i) {
      flat_[i] = {positions_[corners[i]][u], flip * positions_[corners[i]][v]};
    }
  }

  // Above 0 when a -> b -> c turns left (counterclockwise).
  double turn(int a, int b, int c) const {
    const auto& p = flat_[a];
    const auto& q = flat_[b];
    const auto& r = flat_[c];
    return (q[0] - p[0]) * (r[1] - q[1]) - (q[1] - p[1]) * (r[0] - q[0]);
  }

  bool is_ear(std::size_t at, int line) {
    const std::size_t m = ring_.size();
    const int a = ring_[(at + m - 1) % m], b = ring_[at], c = ring_[(at + 1) % m];
    if (!(turn(a, b, c) > 0)) return false;
    for (const int q : ring_) {
      if (q == a || q == b || q == c) continue;
      if (++tests_ > kMaxEarTests) {
        fail(line, "the file's faces that are not convex take more than " +
                       std::to_string(kMaxEarTests) + " tests to cut into triangles");
      }
      // A corner inside the ear or on its edges (the diagonal cut too) forbids it, unless it
      // lies on one of the ear's own corners.
      if (flat_[q] == flat_[a] || flat_[q] == flat_[b] || flat_[q] == flat_[c]) continue;
      if (turn(a, b, q) >= 0 && turn(b, c, q) >= 0 && turn(c, a, q) >= 0) return false;
    }
    return true;
  }

  void cut_ears(int line) {
    std::size_t at = 0, misses = 0;
    while (ring_.size() > 3 && misses < ring_.size()) {
      if (is_ear(at, line)) {
        const std::size_t m = ring_.size();
        out_.push_back({corners_[ring_[(at + m - 1) % m]], corners_[ring_[at]],
                        corners_[ring_[(at + 1) % m]]});
        ring_.erase(ring_.begin() + static_cast<std::ptrdiff_t>(at));
        at = (at + ring_.size() - 1) % ring_.size();  // the corner before may be an ear now
        misses = 0;
      } else {
        at = (at + 1) % ring_.size();
        ++misses;
      }
    }
  }

  const std::vector<Vec3>& positions_;
  std::vector<std::array<int, 3>>& out_;
  const int* corners_ = nullptr;
  std::vector<std::array<double, 2>> flat_;
  std::vector<int> ring_;
  long tests_ = 0;
};

}  // namespace

ObjGeometry read_obj_text(const std::string& text) {
  ObjGeometry geometry;
  std::vector<int> corners;
  std::vector<Face> faces;
  long highest = -1;  // the highest positive index a corner names, and where
  int highest_line = 0;
  std::size_t at = 0;
  int line_number = 0;
  while (at < text.size()) {
    // One statement: a line, and the lines after it while it ends in a backslash.
    const int line = line_number + 1;
    std::string statement;
    for (bool more = true; more && at < text.size();) {
      std::size_t end = text.find('\n', at);
      if (end == std::string::npos) end = text.size();
      std::size_t stop = end;
      while (stop > at && is_space(text[stop - 1])) --stop;
      more = stop > at && text[stop - 1] == '\\';
      statement.append(text, at, more ? stop - at - 1 : end - at);
      statement += ' ';
      at = end + 1;
      ++line_number;
    }
    const std::size_t hash = statement.find('#');
    if (hash != std::string::npos) statement.resize(hash);
    const std::vector<std::string> words = split_words(statement);
    if (words.empty()) continue;
    if (words[0] == "v") {
      const std::size_t n = words.size() - 1;
      if (n != 3 && n != 4 && n != 6) {
        fail(line, "a vertex is `v X Y Z` (or `v X Y Z W`, or `v X Y Z R G B`), not " +
                       std::to_string(n) + " numbers");
      }
      float x = coordinate(words[1], line), y = coordinate(words[2], line),
            z = coordinate(words[3], line);
      for (std::size_t k = 4; k <= n; ++k) coordinate(words[k], line);
      if (n == 4) {
        const float w = coordinate(words[4], line);
        if (w == 0) fail(line, "a vertex's W is 0");
        x /= w;
        y /= w;
        z /= w;
      }
      geometry.positions.emplace_back(double(x), double(y), double(z));
    } else if (words[0] == "f") {
      const int n = static_cast<int>(words.size()) - 1;
      if (n > kMaxObjFaceCorners) {
        fail(line, "a face has " + std::to_string(n) + " corners, more than " +
                       std::to_string(kMaxObjFaceCorners) + " (the most an OBJ face may have)");
      }
      if (corners.size() + std::size_t(n) > std::size_t(kMaxObjCorners)) {
        fail(line, "the faces have more than " + std::to_string(kMaxObjCorners) +
                       " corners together (the most an OBJ file may have)");
      }
      const long count = static_cast<long>(geometry.positions.size());
      faces.push_back({line, corners.size(), n});
      for (int k = 1; k <= n; ++k) {
        const long index = corner_index(words[k], count, line);
        if (index > highest) {
          highest = index;
          highest_line = line;
        }
        corners.push_back(static_cast<int>(index));
      }
    }
    // Every other statement (texture coordinates, normals, groups, materials, lines, points,
    // curves) gives nothing a collision mesh uses.
  }
  if (highest >= static_cast<long>(geometry.positions.size())) {
    fail(highest_line, "a face names vertex " + std::to_string(highest + 1) +
                           ", but the file has " + std::to_string(geometry.positions.size()));
  }
  // Only the positions the faces use, in the order they first use them (as Assimp gave them).
  std::vector<int> renumbered(geometry.positions.size(), -1);
  std::vector<Vec3> used;
  for (const Face& face : faces) {
    if (face.count < 3) continue;
    for (int k = 0; k < face.count; ++k) {
      int& corner = corners[face.first + std::size_t(k)];
      if (renumbered[corner] < 0) {
        renumbered[corner] = static_cast<int>(used.size());
        used.push_back(geometry.positions[corner]);
      }
      corner = renumbered[corner];
    }
  }
  geometry.positions = std::move(used);
  Triangulator triangulator(geometry.positions, geometry.triangles);
  for (const Face& face : faces) {
    if (face.count >= 3) triangulator.add(&corners[face.first], face.count, face.line);
  }
  return geometry;
}

}  // namespace selfsim
