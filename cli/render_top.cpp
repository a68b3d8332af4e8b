// `selfsim render --view top`: the scene from above (the paper's Fig. 1).
#include <algorithm>
#include <cmath>
#include <map>

#include "cli/render_views.hpp"

namespace selfsim::cli {

using nlohmann::json;

int default_frame_index(const TraceFile& file) {
  const json& frames = file.frames();
  if (frames.empty()) file.fail("/frames", "the trace has no frames to draw");
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const std::string pointer = "/frames/" + std::to_string(i);
    const json& goals = file.need(frames[i], pointer, "goals", "array");
    for (const json& goal : goals) {
      if (goal.is_object() && goal.value("status", "") == "satisfied" &&
          goal.value("goal", "").rfind("eventually ", 0) == 0) {
        return static_cast<int>(i);
      }
    }
  }
  return static_cast<int>(frames.size()) - 1;
}

namespace {

constexpr double kWidth = 900;
constexpr double kMargin = 30;
constexpr double kLegend = 150;

const char* fill_of(const std::string& kind) {
  if (kind == "static") return "#c8c8c8";
  if (kind == "object") return "#f0a030";
  return "#7090d0";
}

struct Plan {
  double min_x = 1e300, min_y = 1e300, max_x = -1e300, max_y = -1e300, scale = 1, height = 0;
  void add(const Point3& p) {
    min_x = std::min(min_x, p.x());
    max_x = std::max(max_x, p.x());
    min_y = std::min(min_y, p.y());
    max_y = std::max(max_y, p.y());
  }
  Point2 at(const Point3& p) const {
    return Point2(kMargin + (p.x() - min_x) * scale, kMargin + (max_y - p.y()) * scale);
  }
};

std::vector<Point2> footprint(const Plan& plan, const TraceShape& shape) {
  std::vector<Point2> points;
  for (const Point3& p : shape.surface) points.push_back(plan.at(p));
  return convex_hull(points);
}

}  // namespace

std::string render_top(const TraceFile& file, int index) {
  const json& frames = file.frames();
  const std::vector<TraceShape> shapes = frame_shapes(file, index);
  std::vector<TraceShape> regions;
  if (file.root().contains("regions")) {
    const json& all = file.need(file.root(), "", "regions", "array");
    for (std::size_t i = 0; i < all.size(); ++i) {
      regions.push_back(read_shape(file, all[i], "/regions/" + std::to_string(i), true));
    }
  }
  // Each moving thing's path: an object's centre, an agent's first shape, frame by frame.
  std::map<std::pair<std::string, std::string>, std::vector<Point3>> paths;
  std::vector<std::pair<std::string, std::string>> order;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (!frames[i].is_object() || !frames[i].contains("shapes")) continue;
    const std::string pointer = "/frames/" + std::to_string(i);
    const json& list = file.need(frames[i], pointer, "shapes", "array");
    std::map<std::pair<std::string, std::string>, bool> done;
    for (std::size_t k = 0; k < list.size(); ++k) {
      const TraceShape shape = read_shape(file, list[k], pointer + "/shapes/" + std::to_string(k));
      const auto key = std::make_pair(shape.kind, shape.name);
      if (done[key]) continue;
      done[key] = true;
      if (!paths.count(key)) order.push_back(key);
      paths[key].push_back(shape.centre);
    }
  }
  Plan plan;
  for (const TraceShape& shape : shapes)
    for (const Point3& p : shape.surface) plan.add(p);
  for (const TraceShape& region : regions)
    for (const Point3& p : region.surface) plan.add(p);
  for (const auto& [key, points] : paths)
    for (const Point3& p : points) plan.add(p);
  const double span = std::max({plan.max_x - plan.min_x, plan.max_y - plan.min_y, 1e-3});
  plan.scale = (kWidth - 2 * kMargin) / span;
  const double height = 2 * kMargin + (plan.max_y - plan.min_y) * plan.scale + kLegend;
  Svg svg(kWidth, height);
  const json& frame = frames[index];
  const std::string pointer = "/frames/" + std::to_string(index);
  svg.text(Point2(kMargin, 18),
           "top view, frame " +
               std::to_string(file.need(frame, pointer, "frame", "number").get<long long>()) +
               " (" + num(file.number(frame, pointer, "time_s")) + " s) of " +
               file.root().value("scene", std::string()),
           "font-weight=\"bold\"");
  svg.raw("<g class=\"regions\">");
  for (const TraceShape& region : regions) {
    const std::vector<Point2> outline = footprint(plan, region);
    svg.polygon(outline, "class=\"region\" data-name=\"" + xml_escape(region.name) +
                             "\" fill=\"#eef6ee\" stroke=\"#8a8\" stroke-dasharray=\"4 3\"");
    svg.text(outline.empty() ? plan.at(region.centre) : outline.front() + Point2(3, -3),
             region.name, "fill=\"#585\" font-size=\"10\"");
  }
  svg.raw("</g>\n<g class=\"bodies\">");
  for (const TraceShape& shape : shapes) {
    svg.polygon(footprint(plan, shape), std::string("class=\"body\" data-owner=\"") +
                                            xml_escape(shape.name) + "\" fill=\"" +
                                            fill_of(shape.kind) +
                                            "\" fill-opacity=\"0.8\" stroke=\"#555\" "
                                            "stroke-width=\"0.5\"");
  }
  svg.raw("</g>\n<g class=\"paths\">");
  for (const auto& key : order) {
    const std::vector<Point3>& points = paths[key];
    double moved = 0;
    for (const Point3& p : points) moved = std::max(moved, (p - points.front()).norm());
    if (moved < 1e-6) continue;
    std::vector<Point2> line;
    for (const Point3& p : points) line.push_back(plan.at(p));
    const bool object = key.first == "object";
    svg.polyline(line, "class=\"path\" data-owner=\"" + xml_escape(key.second) +
                           "\" fill=\"none\" stroke=\"" + (object ? "#c06000" : "#2040a0") +
                           "\" stroke-width=\"2\" stroke-opacity=\"0.7\"");
    svg.circle(line.back(), 3, std::string("fill=\"") + (object ? "#c06000" : "#2040a0") + "\"");
    svg.text(line.back() + Point2(4, -4), key.second, "font-size=\"10\"");
  }
  svg.raw("</g>\n<g class=\"fields-of-view\">");
  const std::string acting = file.root().value("agent", std::string());
  const json& eyes = file.need(frame, pointer, "eyes", "array");
  for (std::size_t e = 0; e < eyes.size(); ++e) {
    const std::string at = pointer + "/eyes/" + std::to_string(e);
    const std::string agent = file.text(eyes[e], at, "agent");
    if (agent == acting) continue;
    const Point3 eye = file.point(eyes[e], at, "position");
    const Point3 forward = file.point(eyes[e], at, "forward");
    const double half = file.number(eyes[e], at, "fov_deg") * M_PI / 360;
    const double reach = std::min(file.number(eyes[e], at, "range"), span * 1.5);
    const double heading = std::atan2(forward.y(), forward.x());
    std::vector<Point2> wedge{plan.at(eye)};
    for (int k = 0; k <= 24; ++k) {
      const double a = heading - half + 2 * half * k / 24;
      wedge.push_back(plan.at(eye + reach * Point3(std::cos(a), std::sin(a), 0)));
    }
    svg.polygon(wedge, "class=\"fov\" data-agent=\"" + xml_escape(agent) +
                           "\" fill=\"#ffe060\" fill-opacity=\"0.18\" stroke=\"#c0a000\" "
                           "stroke-width=\"0.8\"");
  }
  svg.raw("</g>\n<g class=\"sight-lines\">");
  std::map<std::string, bool> good;
  const json& goals = file.need(frame, pointer, "goals", "array");
  for (std::size_t g = 0; g < goals.size(); ++g) {
    const std::string at = pointer + "/goals/" + std::to_string(g);
    const std::string text = file.text(goals[g], at, "goal");
    good[text] = goal_good_now(text, file.need(goals[g], at, "holds_now", "boolean").get<bool>());
  }
  const json& lines = file.need(frame, pointer, "sight_lines", "array");
  for (std::size_t l = 0; l < lines.size(); ++l) {
    const std::string at = pointer + "/sight_lines/" + std::to_string(l);
    const json& line = lines[l];
    const std::string goal = file.text(line, at, "goal");
    const std::string colour = good[goal] ? "#10a010" : "#d01010";
    const Point2 from = plan.at(file.point(line, at, "from"));
    const Point2 to = plan.at(file.point(line, at, "to"));
    const json& blocked = file.need(line, at, "blocked_at", "any");
    const Point2 stop = blocked.is_null() ? to : plan.at(file.point(line, at, "blocked_at"));
    const json& target = file.need(line, at, "target", "object");
    svg.line(from, stop,
             "class=\"sight\" data-goal=\"" + xml_escape(goal) + "\" data-target=\"" +
                 xml_escape(file.text(target, at + "/target", "name")) + "\" stroke=\"" + colour +
                 "\" stroke-width=\"2\"");
    if (!blocked.is_null()) {
      svg.line(stop, to, "stroke=\"" + colour + "\" stroke-width=\"1\" stroke-dasharray=\"3 3\"");
      svg.circle(stop, 3.5, "class=\"blocked\" fill=\"none\" stroke=\"" + colour + "\"");
    }
  }
  svg.raw("</g>");
  double y = height - kLegend + 20;
  svg.text(Point2(kMargin, y),
           "goals on this frame (sight lines: green = as the goal wants, "
           "red = not; dashed past the point where they are blocked):",
           "font-size=\"11\"");
  for (std::size_t g = 0; g < goals.size(); ++g) {
    y += 16;
    const std::string text = goals[g].value("goal", std::string());
    svg.rect(kMargin, y - 9, 10, 10,
             std::string("fill=\"") + (good[text] ? "#10a010" : "#d01010") + "\"");
    svg.text(Point2(kMargin + 16, y), text + ": " + goals[g].value("status", std::string()),
             "font-size=\"11\"");
  }
  return svg.str();
}

}  // namespace selfsim::cli
