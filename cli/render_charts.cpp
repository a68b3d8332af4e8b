// `selfsim render --view timeline` (goals against time, actions as bars) and `--view search`
// (the tree of tried sequences, the paper's Fig. 9b).
#include <algorithm>
#include <map>
#include <set>

#include "cli/render_views.hpp"

namespace selfsim::cli {

using nlohmann::json;

namespace {

const char* status_colour(const std::string& status) {
  if (status == "satisfied") return "#10a010";
  if (status == "failed") return "#d01010";
  return "#b0b0b0";
}

std::string params_text(const json& params) {
  std::string out;
  if (!params.is_object()) return out;
  for (const auto& [key, value] : params.items()) {
    if (key == "seed") continue;
    out += " " + key + "=" + (value.is_string() ? value.get<std::string>() : value.dump());
  }
  return out;
}

}  // namespace

std::string render_timeline(const TraceFile& file) {
  constexpr double kLabel = 360, kWidth = 1000, kRow = 22, kTop = 50;
  const json& frames = file.frames();
  if (frames.empty()) file.fail("/frames", "the trace has no frames to draw");
  const long long first = file.need(frames[0], "/frames/0", "frame", "number").get<long long>();
  const std::string last_at = "/frames/" + std::to_string(frames.size() - 1);
  const long long last = file.need(frames.back(), last_at, "frame", "number").get<long long>();
  const double rate = file.number(file.root(), "", "frame_rate");
  const double span = std::max<double>(1, static_cast<double>(last - first + 1));
  const auto x_of = [&](double frame) {
    return kLabel + (frame - static_cast<double>(first)) / span * (kWidth - kLabel - 20);
  };
  const json& goals0 = file.need(frames[0], "/frames/0", "goals", "array");
  const json& actions = file.need(file.root(), "", "actions", "array");
  const double height = kTop + kRow * static_cast<double>(goals0.size() + actions.size() + 2) + 40;
  Svg svg(kWidth, height);
  svg.text(Point2(10, 20),
           "timeline of " + file.root().value("scene", std::string()) + " (" +
               file.root().value("kind", std::string()) + ")",
           "font-weight=\"bold\"");
  // Seconds along the top.
  const double seconds = span / rate;
  const double step = seconds > 20 ? 5 : seconds > 5 ? 1 : 0.5;
  for (double s = 0; s <= seconds + 1e-9; s += step) {
    const double x = x_of(static_cast<double>(first) + s * rate);
    svg.line(Point2(x, kTop - 8), Point2(x, height - 30), "stroke=\"#eee\"");
    svg.text(Point2(x - 8, kTop - 12), num(s) + " s", "font-size=\"10\" fill=\"#666\"");
  }
  double y = kTop;
  for (std::size_t g = 0; g < goals0.size(); ++g) {
    const std::string text = goals0[g].value("goal", std::string());
    svg.text(Point2(10, y + 14), text, "font-size=\"11\"");
    svg.raw("<g class=\"goal\" data-goal=\"" + xml_escape(text) + "\">");
    // Runs of one status, frame by frame.
    std::size_t start = 0;
    for (std::size_t i = 1; i <= frames.size(); ++i) {
      const auto status_at = [&](std::size_t k) {
        const std::string at = "/frames/" + std::to_string(k);
        const json& list = file.need(frames[k], at, "goals", "array");
        if (g >= list.size()) file.fail(at + "/goals", "fewer goals than on the first frame");
        return list[g].value("status", std::string("pending"));
      };
      if (i < frames.size() && status_at(i) == status_at(start)) continue;
      const double x0 = x_of(frames[start].value("frame", 0.0));
      const double x1 = x_of(frames[i - 1].value("frame", 0.0) + 1);
      const std::string status = status_at(start);
      svg.rect(x0, y + 3, std::max(0.5, x1 - x0), kRow - 6,
               std::string("class=\"status\" data-status=\"") + status + "\" fill=\"" +
                   status_colour(status) + "\"");
      start = i;
    }
    svg.raw("</g>");
    y += kRow;
  }
  // The goals as decided at the end, after the last frame.
  const json& final_goals = file.root().value("goals", json::array());
  if (final_goals.is_array() && final_goals.size() == goals0.size()) {
    for (std::size_t g = 0; g < final_goals.size(); ++g) {
      const std::string status = final_goals[g].value("status", std::string("pending"));
      svg.text(Point2(kWidth - 18, kTop + kRow * static_cast<double>(g) + 15),
               status == "satisfied" ? "met"
               : status == "failed"  ? "failed"
                                     : "?",
               std::string("font-size=\"9\" fill=\"") + status_colour(status) + "\"");
    }
  }
  y += kRow / 2;
  for (std::size_t a = 0; a < actions.size(); ++a) {
    const std::string at = "/actions/" + std::to_string(a);
    const std::string name = file.text(actions[a], at, "action");
    const double start = file.number(actions[a], at, "start_frame");
    double end = file.number(actions[a], at, "end_frame");
    if (end < 0) end = static_cast<double>(last);
    svg.text(Point2(10, y + 14), name + params_text(actions[a].value("params", json::object())),
             "font-size=\"11\"");
    svg.rect(x_of(start), y + 3, std::max(1.0, x_of(end) - x_of(start)), kRow - 6,
             "class=\"action\" data-action=\"" + xml_escape(name) + "\" fill=\"#6080c0\"");
    y += kRow;
  }
  svg.text(Point2(10, height - 10),
           "goals: grey pending, green met, red failed; blue bars: actions", "font-size=\"10\"");
  return svg.str();
}

namespace {

const char* end_colour(const std::string& end) {
  if (end == "met") return "#10a010";
  if (end == "violated") return "#d01010";
  if (end == "unmet") return "#a0a0a0";
  if (end == "action_failed") return "#e08000";
  if (end == "repeated") return "#8050c0";
  return "#303030";
}

}  // namespace

std::string render_search(const TraceFile& file) {
  if (!file.root().contains("search")) {
    file.fail("/search", "no search in this trace: only `selfsim plan --trace` writes one");
  }
  const json& search = file.need(file.root(), "", "search", "object");
  const json& sequences = file.need(search, "/search", "sequences", "array");
  const long long chosen = static_cast<long long>(file.number(search, "/search", "chosen"));
  std::map<long long, std::vector<long long>> children;
  std::map<long long, long long> parent_of;
  std::map<long long, const json*> by_id;
  for (std::size_t i = 0; i < sequences.size(); ++i) {
    const std::string at = "/search/sequences/" + std::to_string(i);
    const long long id = static_cast<long long>(file.number(sequences[i], at, "id"));
    const long long parent = static_cast<long long>(file.number(sequences[i], at, "parent"));
    if (by_id.count(id)) file.fail(at + "/id", "a second sequence with id " + std::to_string(id));
    if (parent >= id) file.fail(at + "/parent", "a parent must come before its sequence");
    file.text(sequences[i], at, "end");
    by_id[id] = &sequences[i];
    parent_of[id] = parent;
    children[by_id.count(parent) ? parent : -1].push_back(id);
  }
  // Leaves in order along x; a parent above the middle of its children; depth down.
  std::map<long long, double> x;
  std::map<long long, int> depth;
  double leaves = 0;
  int deepest = 0;
  std::vector<std::pair<long long, int>> stack{{-1, 0}};
  std::vector<long long> post;
  while (!stack.empty()) {
    auto [id, d] = stack.back();
    stack.pop_back();
    depth[id] = d;
    deepest = std::max(deepest, d);
    post.push_back(id);
    const std::vector<long long>& kids = children[id];
    for (auto k = kids.rbegin(); k != kids.rend(); ++k) stack.push_back({*k, d + 1});
  }
  for (long long id : post) {
    if (children[id].empty()) x[id] = leaves++;
  }
  for (auto id = post.rbegin(); id != post.rend(); ++id) {
    const std::vector<long long>& kids = children[*id];
    if (kids.empty()) continue;
    x[*id] = (x[kids.front()] + x[kids.back()]) / 2;
  }
  const double gap = std::clamp(900.0 / std::max(1.0, leaves), 14.0, 60.0);
  const double width = std::max(500.0, gap * leaves + 80);
  const double row = 70;
  const double height = 60 + row * deepest + 120;
  const auto at = [&](long long id) { return Point2(40 + x[id] * gap, 50 + row * depth[id]); };
  std::set<long long> chosen_path;
  for (long long id = chosen; id >= 0 && by_id.count(id); id = parent_of[id])
    chosen_path.insert(id);
  Svg svg(width, height);
  svg.text(Point2(10, 20),
           "search: " + search.value("strategy", std::string()) + ", " +
               std::to_string(sequences.size()) + " sequences tried" +
               (search.value("omitted", 0) > 0
                    ? " (" + std::to_string(search.value("omitted", 0)) + " more not recorded)"
                    : ""),
           "font-weight=\"bold\"");
  for (const auto& [id, parent] : parent_of) {
    const long long from = by_id.count(parent) ? parent : -1;
    const bool on_path = chosen_path.count(id) > 0;
    svg.line(at(from), at(id),
             std::string("stroke=\"") + (on_path ? "#10a010" : "#999") + "\" stroke-width=\"" +
                 (on_path ? "3" : "1") + "\"");
  }
  svg.circle(at(-1), 6, "class=\"start\" fill=\"white\" stroke=\"black\"");
  svg.text(at(-1) + Point2(-12, -10), "start", "font-size=\"10\"");
  for (const auto& [id, sequence] : by_id) {
    const std::string end = sequence->value("end", std::string());
    const json& steps = sequence->value("actions", json::array());
    std::string label;
    if (steps.is_array() && !steps.empty() && steps.back().is_object()) {
      label = steps.back().value("action", std::string()) +
              params_text(steps.back().value("params", json::object()));
    }
    svg.raw("<g class=\"sequence\" data-id=\"" + std::to_string(id) + "\" data-end=\"" +
            xml_escape(end) + "\"><title>" +
            xml_escape(std::to_string(id) + ": " + label + " (" + end + ")") + "</title>");
    svg.circle(at(id), 6, std::string("fill=\"") + end_colour(end) + "\" stroke=\"black\"");
    svg.raw("</g>");
    svg.text(at(id) + Point2(4, 14), label,
             "font-size=\"8\" transform=\"rotate(35 " + num(at(id).x() + 4) + " " +
                 num(at(id).y() + 14) + ")\"");
  }
  double lx = 10;
  for (const char* end : {"met", "violated", "unmet", "action_failed", "repeated", "cut"}) {
    svg.circle(Point2(lx + 6, height - 16), 5, std::string("fill=\"") + end_colour(end) + "\"");
    svg.text(Point2(lx + 14, height - 12), end, "font-size=\"10\"");
    lx += 100;
  }
  return svg.str();
}

}  // namespace selfsim::cli
