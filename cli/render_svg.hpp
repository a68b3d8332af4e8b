// What `selfsim render` draws with: a trace read with placed errors, shapes as outlines, SVG text.
#pragma once

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace selfsim::cli {

using Point2 = Eigen::Vector2d;
using Point3 = Eigen::Vector3d;

/// A trace file as read for rendering: every member asked for is checked, and a missing or
/// mistyped one is an InputError placed at its JSON pointer in the file (exit status 2).
class TraceFile {
 public:
  /// Reads and parses `path` (an unparsable file: `PATH:LINE:COL: error: ...`) and checks its
  /// format and version.
  explicit TraceFile(std::string path);
  const nlohmann::json& root() const { return root_; }
  const std::string& path() const { return path_; }
  /// `parent[key]` of the given type ("array", "object", "string", "number", "boolean"),
  /// `pointer` being where `parent` is.
  const nlohmann::json& need(const nlohmann::json& parent, const std::string& pointer,
                             const std::string& key, const char* type) const;
  /// A number, string, boolean of `parent[key]`.
  double number(const nlohmann::json& parent, const std::string& pointer,
                const std::string& key) const;
  std::string text(const nlohmann::json& parent, const std::string& pointer,
                   const std::string& key) const;
  /// `[x, y, z]` at `parent[key]`.
  Point3 point(const nlohmann::json& parent, const std::string& pointer,
               const std::string& key) const;
  /// Throws the input error `message` at `pointer`.
  [[noreturn]] void fail(const std::string& pointer, const std::string& message) const;
  /// The frames, and the index of frame number `frame` (-1: none such).
  const nlohmann::json& frames() const;
  int frame_index(long long frame) const;
  /// The index of the last frame at or before `index` that carries `shapes`.
  int shapes_index(int index) const;

 private:
  std::string text_or_empty(const std::string& key) const;
  std::string path_;
  nlohmann::json root_;
};

/// A placed primitive of the trace, with points on its surface for outlines.
struct TraceShape {
  std::string kind;  ///< owner kind: static, object, agent (regions: "region")
  std::string name;
  std::string part;
  std::vector<Point3> surface;  ///< points on its surface in world coordinates
  Point3 centre = Point3::Zero();
};

/// Reads one SHAPE (or region) of the trace at `pointer`.
TraceShape read_shape(const TraceFile& file, const nlohmann::json& shape,
                      const std::string& pointer, bool region = false);
/// Every static shape and every shape of frame `index` (of the last frame with shapes before).
std::vector<TraceShape> frame_shapes(const TraceFile& file, int index);

/// The convex hull of points, counter-clockwise.
std::vector<Point2> convex_hull(std::vector<Point2> points);

/// A goal's verdict on one frame, for colours: whether the clause's value on this frame is the
/// one its modality wants (`never`: false; the others: true).
bool goal_good_now(const std::string& goal_text, bool holds_now);

/// SVG text, built element by element; numbers rounded to 0.01 of a unit, names escaped.
class Svg {
 public:
  Svg(double width, double height);
  /// `<polygon>` / `<polyline>` of `points` with the attributes `style` (already SVG text).
  void polygon(const std::vector<Point2>& points, const std::string& style);
  void polyline(const std::vector<Point2>& points, const std::string& style);
  void line(const Point2& a, const Point2& b, const std::string& style);
  void circle(const Point2& centre, double radius, const std::string& style);
  void rect(double x, double y, double w, double h, const std::string& style);
  void text(const Point2& at, const std::string& text, const std::string& style);
  /// An element written as given (a group's opening or closing tag).
  void raw(const std::string& text) { body_ << text << "\n"; }
  std::string str() const;

 private:
  double width_, height_;
  std::ostringstream body_;
};

/// `text` escaped for XML attributes and text.
std::string xml_escape(const std::string& text);
/// A number as SVG writes it (two decimals, no trailing zeros).
std::string num(double value);

}  // namespace selfsim::cli
