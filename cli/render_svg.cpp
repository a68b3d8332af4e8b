// Reading a trace for rendering (every member checked, errors placed) and writing SVG.
#include "cli/render_svg.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>

#include "dsl/diagnostics.hpp"

namespace selfsim::cli {

using nlohmann::json;

TraceFile::TraceFile(std::string path) : path_(std::move(path)) {
  std::ifstream in(path_, std::ios::binary);
  if (!in) throw InputError(Diagnostic{SourcePlace{path_, 0, 0, ""}, "cannot read the trace", ""});
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  try {
    root_ = json::parse(text);
  } catch (const json::parse_error& error) {
    // The byte it stopped at, as a line and column.
    const std::size_t at = std::min<std::size_t>(error.byte > 0 ? error.byte - 1 : 0, text.size());
    int line = 1, column = 1;
    for (std::size_t i = 0; i < at; ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    throw InputError(Diagnostic{SourcePlace{path_, line, column, ""},
                                "the trace is not JSON (" + std::string(error.what()) + ")", ""});
  }
  if (!root_.is_object()) fail("", "a trace is a JSON object (docs/trace.md)");
  if (text_or_empty("format") != "selfsim-trace") {
    fail("/format", "not a selfsim trace: `format` must be \"selfsim-trace\"");
  }
  const json& version = need(root_, "", "version", "number");
  if (version != 2) fail("/version", "this selfsim reads trace version 2, got " + version.dump());
  need(root_, "", "frames", "array");
}

std::string TraceFile::text_or_empty(const std::string& key) const {
  const auto found = root_.find(key);
  return found != root_.end() && found->is_string() ? found->get<std::string>() : "";
}

void TraceFile::fail(const std::string& pointer, const std::string& message) const {
  throw InputError(
      Diagnostic{SourcePlace{path_, 0, 0, pointer.empty() ? "/" : pointer}, message, ""});
}

const json& TraceFile::need(const json& parent, const std::string& pointer, const std::string& key,
                            const char* type) const {
  const std::string here = pointer + "/" + key;
  if (!parent.is_object() || !parent.contains(key)) fail(here, "missing (docs/trace.md)");
  const json& value = parent[key];
  const std::string wanted = type;
  const bool ok =
      (wanted == "array" && value.is_array()) || (wanted == "object" && value.is_object()) ||
      (wanted == "string" && value.is_string()) || (wanted == "number" && value.is_number()) ||
      (wanted == "boolean" && value.is_boolean()) || wanted == "any";
  if (!ok) fail(here, "must be " + wanted + ", got " + std::string(value.type_name()));
  return value;
}

double TraceFile::number(const json& parent, const std::string& pointer,
                         const std::string& key) const {
  const double value = need(parent, pointer, key, "number").get<double>();
  if (!std::isfinite(value)) fail(pointer + "/" + key, "must be a finite number");
  return value;
}

std::string TraceFile::text(const json& parent, const std::string& pointer,
                            const std::string& key) const {
  return need(parent, pointer, key, "string").get<std::string>();
}

Point3 TraceFile::point(const json& parent, const std::string& pointer,
                        const std::string& key) const {
  const json& value = need(parent, pointer, key, "array");
  if (value.size() != 3) fail(pointer + "/" + key, "must be [x, y, z]");
  Point3 out;
  for (int i = 0; i < 3; ++i) {
    if (!value[i].is_number() || !std::isfinite(value[i].get<double>())) {
      fail(pointer + "/" + key + "/" + std::to_string(i), "must be a finite number");
    }
    out[i] = value[i].get<double>();
  }
  return out;
}

const json& TraceFile::frames() const { return root_["frames"]; }

int TraceFile::frame_index(long long frame) const {
  const json& all = frames();
  for (std::size_t i = 0; i < all.size(); ++i) {
    const json& f = all[i];
    if (f.is_object() && f.contains("frame") && f["frame"].is_number_integer() &&
        f["frame"].get<long long>() == frame) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

int TraceFile::shapes_index(int index) const {
  for (int i = index; i >= 0; --i) {
    if (frames()[i].is_object() && frames()[i].contains("shapes")) return i;
  }
  fail("/frames/" + std::to_string(index), "no frame up to this one has `shapes`");
}

namespace {

constexpr int kRing = 16;  // points round a circle of a cylinder, capsule or sphere

void ring(std::vector<Point3>& out, double radius, double z) {
  for (int k = 0; k < kRing; ++k) {
    const double a = 2 * M_PI * k / kRing;
    out.emplace_back(radius * std::cos(a), radius * std::sin(a), z);
  }
}

}  // namespace

TraceShape read_shape(const TraceFile& file, const json& shape, const std::string& pointer,
                      bool region) {
  TraceShape out;
  if (region) {
    out.kind = "region";
    out.name = file.text(shape, pointer, "name");
  } else {
    const json& owner = file.need(shape, pointer, "owner", "object");
    out.kind = file.text(owner, pointer + "/owner", "kind");
    out.name = file.text(owner, pointer + "/owner", "name");
    if (owner.contains("part")) out.part = file.text(owner, pointer + "/owner", "part");
  }
  const std::string primitive = file.text(shape, pointer, "primitive");
  const Point3 position = file.point(shape, pointer, "position");
  const json& rotation = file.need(shape, pointer, "rotation", "array");
  if (rotation.size() != 4 ||
      !std::all_of(rotation.begin(), rotation.end(), [](const json& v) { return v.is_number(); })) {
    file.fail(pointer + "/rotation", "must be a quaternion [w, x, y, z]");
  }
  Eigen::Quaterniond q(rotation[0].get<double>(), rotation[1].get<double>(),
                       rotation[2].get<double>(), rotation[3].get<double>());
  if (!(q.norm() > 1e-9)) file.fail(pointer + "/rotation", "must not be zero");
  q.normalize();
  std::vector<Point3> local;
  if (primitive == "box") {
    const Point3 size = file.point(shape, pointer, "size");
    for (int i = 0; i < 8; ++i) {
      local.emplace_back((i & 1 ? 0.5 : -0.5) * size.x(), (i & 2 ? 0.5 : -0.5) * size.y(),
                         (i & 4 ? 0.5 : -0.5) * size.z());
    }
  } else if (primitive == "sphere") {
    const double r = file.number(shape, pointer, "radius");
    ring(local, r, 0);
    for (int k = 0; k < kRing; ++k) {
      const double a = 2 * M_PI * k / kRing;
      local.emplace_back(r * std::cos(a), 0, r * std::sin(a));
      local.emplace_back(0, r * std::cos(a), r * std::sin(a));
    }
  } else if (primitive == "cylinder" || primitive == "capsule") {
    const double r = file.number(shape, pointer, "radius");
    const double half = file.number(shape, pointer, "length") / 2;
    ring(local, r, half);
    ring(local, r, -half);
    if (primitive == "capsule") {
      for (int k = 0; k < kRing; ++k) {
        const double a = 2 * M_PI * k / kRing;
        const double z = half + r * std::abs(std::sin(a));
        local.emplace_back(r * std::cos(a), 0, z);
        local.emplace_back(r * std::cos(a), 0, -z);
        local.emplace_back(0, r * std::cos(a), z);
        local.emplace_back(0, r * std::cos(a), -z);
      }
    }
  } else {
    file.fail(pointer + "/primitive", "must be box, cylinder, sphere or capsule");
  }
  out.centre = position;
  for (const Point3& p : local) out.surface.push_back(q * p + position);
  return out;
}

std::vector<TraceShape> frame_shapes(const TraceFile& file, int index) {
  std::vector<TraceShape> out;
  const json& statics = file.need(file.root(), "", "static_shapes", "array");
  for (std::size_t i = 0; i < statics.size(); ++i) {
    out.push_back(read_shape(file, statics[i], "/static_shapes/" + std::to_string(i)));
  }
  const int with = file.shapes_index(index);
  const std::string pointer = "/frames/" + std::to_string(with);
  const json& shapes = file.need(file.frames()[with], pointer, "shapes", "array");
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    out.push_back(read_shape(file, shapes[i], pointer + "/shapes/" + std::to_string(i)));
  }
  return out;
}

std::vector<Point2> convex_hull(std::vector<Point2> points) {
  std::sort(points.begin(), points.end(), [](const Point2& a, const Point2& b) {
    return a.x() != b.x() ? a.x() < b.x() : a.y() < b.y();
  });
  if (points.size() < 3) return points;
  const auto cross = [](const Point2& o, const Point2& a, const Point2& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  std::vector<Point2> hull(2 * points.size());
  std::size_t k = 0;
  for (const Point2& p : points) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

bool goal_good_now(const std::string& goal_text, bool holds_now) {
  return goal_text.rfind("never ", 0) == 0 ? !holds_now : holds_now;
}

Svg::Svg(double width, double height) : width_(width), height_(height) {}

std::string num(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.2f", std::abs(value) < 0.005 ? 0.0 : value);
  std::string out = buffer;
  while (out.back() == '0') out.pop_back();
  if (out.back() == '.') out.pop_back();
  return out;
}

std::string xml_escape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

namespace {
std::string points_text(const std::vector<Point2>& points) {
  std::string out;
  for (const Point2& p : points) out += (out.empty() ? "" : " ") + num(p.x()) + "," + num(p.y());
  return out;
}
}  // namespace

void Svg::polygon(const std::vector<Point2>& points, const std::string& style) {
  body_ << "<polygon points=\"" << points_text(points) << "\" " << style << "/>\n";
}

void Svg::polyline(const std::vector<Point2>& points, const std::string& style) {
  body_ << "<polyline points=\"" << points_text(points) << "\" " << style << "/>\n";
}

void Svg::line(const Point2& a, const Point2& b, const std::string& style) {
  body_ << "<line x1=\"" << num(a.x()) << "\" y1=\"" << num(a.y()) << "\" x2=\"" << num(b.x())
        << "\" y2=\"" << num(b.y()) << "\" " << style << "/>\n";
}

void Svg::circle(const Point2& centre, double radius, const std::string& style) {
  body_ << "<circle cx=\"" << num(centre.x()) << "\" cy=\"" << num(centre.y()) << "\" r=\""
        << num(radius) << "\" " << style << "/>\n";
}

void Svg::rect(double x, double y, double w, double h, const std::string& style) {
  body_ << "<rect x=\"" << num(x) << "\" y=\"" << num(y) << "\" width=\"" << num(w)
        << "\" height=\"" << num(h) << "\" " << style << "/>\n";
}

void Svg::text(const Point2& at, const std::string& text, const std::string& style) {
  body_ << "<text x=\"" << num(at.x()) << "\" y=\"" << num(at.y()) << "\" " << style << ">"
        << xml_escape(text) << "</text>\n";
}

std::string Svg::str() const {
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(width_) << "\" height=\""
      << num(height_) << "\" viewBox=\"0 0 " << num(width_) << " " << num(height_)
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
      << "<rect x=\"0\" y=\"0\" width=\"" << num(width_) << "\" height=\"" << num(height_)
      << "\" fill=\"white\"/>\n"
      << body_.str() << "</svg>\n";
  return out.str();
}

}  // namespace selfsim::cli
