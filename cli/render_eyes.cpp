// `selfsim render --view eyes`: one agent's perspective beside a reveal camera (the paper's Fig.
// 3).
#include <algorithm>
#include <cmath>
#include <set>

#include "cli/render_views.hpp"

namespace selfsim::cli {

using nlohmann::json;

namespace {

constexpr double kPanelWidth = 480;
constexpr double kPanelHeight = 360;
constexpr double kTop = 30;
constexpr double kNear = 0.05;

// A pinhole camera: looks along `forward`, `up` upward, `fov_deg` across the panel.
struct Camera {
  Point3 position, forward, up, left;
  double focal = 1;
  double offset_x = 0;
  Camera(const Point3& at, const Point3& look, const Point3& up_hint, double fov_deg, double offset)
      : position(at), forward(look.normalized()), offset_x(offset) {
    left = up_hint.cross(forward);
    if (left.norm() < 1e-9) left = Point3(0, 0, 1).cross(forward);
    if (left.norm() < 1e-9) left = Point3(0, 1, 0);
    left.normalize();
    up = forward.cross(left);
    focal = kPanelWidth / 2 / std::tan(std::clamp(fov_deg, 10.0, 170.0) * M_PI / 360);
  }
  double depth(const Point3& p) const { return (p - position).dot(forward); }
  Point2 project(const Point3& p) const {
    const Point3 v = p - position;
    const double x = std::max(v.dot(forward), kNear);
    return Point2(offset_x + kPanelWidth / 2 - v.dot(left) / x * focal,
                  kTop + kPanelHeight / 2 - v.dot(up) / x * focal);
  }
  // The outline of a shape in this camera, or empty when it is wholly behind.
  std::vector<Point2> outline(const TraceShape& shape) const {
    std::vector<Point2> points;
    for (const Point3& p : shape.surface) {
      if (depth(p) > kNear) points.push_back(project(p));
    }
    return points.size() < 3 ? std::vector<Point2>{} : convex_hull(points);
  }
};

const char* fill_of(const TraceShape& shape) {
  if (shape.kind == "static") return "#c8c8c8";
  if (shape.kind == "object") return "#f0a030";
  return "#7090d0";
}

// Draws `shapes` far to near (a painter's order), the `hidden` objects outlined on top.
void draw_panel(Svg& svg, const Camera& camera, const std::vector<TraceShape>& shapes,
                const std::set<std::string>& hidden, const std::string& skip_agent, bool reveal) {
  svg.rect(camera.offset_x, kTop, kPanelWidth, kPanelHeight, "fill=\"#f4f7fb\" stroke=\"#888\"");
  svg.raw("<svg x=\"" + num(camera.offset_x) + "\" y=\"" + num(kTop) + "\" width=\"" +
          num(kPanelWidth) + "\" height=\"" + num(kPanelHeight) + "\" viewBox=\"" +
          num(camera.offset_x) + " " + num(kTop) + " " + num(kPanelWidth) + " " +
          num(kPanelHeight) + "\">");
  std::vector<const TraceShape*> order;
  for (const TraceShape& shape : shapes) {
    if (shape.kind == "agent" && shape.name == skip_agent) continue;
    order.push_back(&shape);
  }
  std::stable_sort(order.begin(), order.end(), [&](const TraceShape* a, const TraceShape* b) {
    return (a->centre - camera.position).norm() > (b->centre - camera.position).norm();
  });
  for (const TraceShape* shape : order) {
    const std::vector<Point2> outline = camera.outline(*shape);
    if (outline.empty()) continue;
    const bool is_hidden = shape->kind == "object" && hidden.count(shape->name) > 0;
    std::string style = std::string("class=\"body\" data-owner=\"") + xml_escape(shape->name) +
                        "\" fill=\"" + fill_of(*shape) + "\" stroke=\"#444\" stroke-width=\"0.5\"";
    if (is_hidden && reveal) style += " data-hidden=\"true\"";
    svg.polygon(outline, style);
  }
  // What the agent does not see, outlined over everything: where it is, though unseen.
  for (const TraceShape* shape : order) {
    if (shape->kind != "object" || hidden.count(shape->name) == 0) continue;
    const std::vector<Point2> outline = camera.outline(*shape);
    if (outline.empty()) continue;
    svg.polygon(outline, "class=\"hidden\" data-owner=\"" + xml_escape(shape->name) +
                             "\" fill=\"none\" stroke=\"#d01010\" stroke-width=\"2\" "
                             "stroke-dasharray=\"4 2\"");
    svg.text(outline.front() + Point2(2, -4), "hidden: " + shape->name,
             "fill=\"#d01010\" font-size=\"11\"");
  }
  svg.raw("</svg>");
}

}  // namespace

std::string render_eyes(const TraceFile& file, int index, const std::string& agent) {
  const json& frame = file.frames()[index];
  const std::string pointer = "/frames/" + std::to_string(index);
  const json& eyes = file.need(frame, pointer, "eyes", "array");
  const json* eye = nullptr;
  std::string names;
  for (const json& e : eyes) {
    if (!e.is_object()) continue;
    names += (names.empty() ? "" : ", ") + e.value("agent", std::string());
    if (e.value("agent", std::string()) == agent) eye = &e;
  }
  if (eye == nullptr) {
    file.fail(pointer + "/eyes", "no eye of agent `" + agent + "` on this frame (there are: " +
                                     (names.empty() ? "none" : names) + ")");
  }
  const std::string at = pointer + "/eyes/" + std::to_string(eye - &eyes[0]);
  const std::vector<TraceShape> shapes = frame_shapes(file, index);
  // The objects present that the agent's model does not see on this frame.
  std::set<std::string> seen;
  bool modelled = false;
  const json& sees = file.need(frame, pointer, "sees", "array");
  for (const json& entry : sees) {
    if (!entry.is_object() || entry.value("path", json::array()) != json::array({agent})) continue;
    modelled = true;
    for (const json& object : entry.value("objects", json::array())) {
      if (object.is_object()) seen.insert(object.value("object", std::string()));
    }
  }
  if (!modelled) file.fail(pointer + "/sees", "no model of agent `" + agent + "` on this frame");
  std::set<std::string> hidden;
  for (const TraceShape& shape : shapes) {
    if (shape.kind == "object" && seen.count(shape.name) == 0) hidden.insert(shape.name);
  }
  const Point3 position = file.point(*eye, at, "position");
  const Camera own(position, file.point(*eye, at, "forward"), file.point(*eye, at, "up"),
                   file.number(*eye, at, "fov_deg"), 0);
  // The reveal camera: from the far side of what the agent looks at, raised, looking back.
  Point3 focus = Point3::Zero();
  int count = 0;
  for (const TraceShape& shape : shapes) {
    if (shape.kind == "agent" && shape.name == file.root().value("agent", std::string())) {
      focus += shape.centre;
      ++count;
    }
  }
  if (count == 0) {
    for (const TraceShape& shape : shapes) focus += shape.centre;
    count = std::max<int>(1, static_cast<int>(shapes.size()));
  }
  focus /= count;
  Point3 away = focus - position;
  away.z() = 0;
  if (away.norm() < 1e-6) away = Point3(1, 0, 0);
  const Point3 reveal_at = focus + away.normalized() * 2.5 + Point3(0, 0, 1.2);
  const Camera reveal(reveal_at, focus - reveal_at, Point3(0, 0, 1), 75, kPanelWidth + 20);
  Svg svg(2 * kPanelWidth + 20, kTop + kPanelHeight + 60);
  const long long number = file.need(frame, pointer, "frame", "number").get<long long>();
  svg.text(Point2(0, 18), "what " + agent + " sees, frame " + std::to_string(number),
           "font-weight=\"bold\"");
  svg.text(Point2(kPanelWidth + 20, 18), "the same frame from a reveal camera",
           "font-weight=\"bold\"");
  draw_panel(svg, own, shapes, hidden, agent, false);
  draw_panel(svg, reveal, shapes, hidden, "", true);
  // The agent's eye and its deciding sight lines, seen by the reveal camera.
  const json& lines = file.need(frame, pointer, "sight_lines", "array");
  for (std::size_t l = 0; l < lines.size(); ++l) {
    const std::string line_at = pointer + "/sight_lines/" + std::to_string(l);
    const json& line = lines[l];
    if (file.need(line, line_at, "path", "array") != json::array({agent})) continue;
    const bool visible = file.need(line, line_at, "visible", "boolean").get<bool>();
    const Point3 from = file.point(line, line_at, "from");
    const json& blocked = file.need(line, line_at, "blocked_at", "any");
    const Point3 to = blocked.is_null() ? file.point(line, line_at, "to")
                                        : file.point(line, line_at, "blocked_at");
    if (reveal.depth(from) <= kNear || reveal.depth(to) <= kNear) continue;
    svg.line(reveal.project(from), reveal.project(to),
             std::string("class=\"sight\" stroke=\"") + (visible ? "#10a010" : "#d01010") +
                 "\" stroke-width=\"1.5\"");
  }
  std::string list;
  for (const std::string& name : hidden) list += (list.empty() ? "" : ", ") + name;
  svg.text(Point2(0, kTop + kPanelHeight + 22),
           "hidden from " + agent + " (red, dashed): " + (list.empty() ? "nothing" : list),
           "font-size=\"12\"");
  return svg.str();
}

}  // namespace selfsim::cli
