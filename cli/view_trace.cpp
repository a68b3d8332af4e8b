// Checks a trace before `selfsim view` puts it in a page: every part the page draws is there and
// of its type, or the error names its JSON pointer (the page then needs no checks of its own).
#include "cli/view_trace.hpp"

#include <string>
#include <vector>

#include "dsl/names.hpp"
#include "engine/model/json_input.hpp"

namespace selfsim::cli {

namespace {

void check_integer(const JsonValue& value) {
  if (!value.raw().is_number_integer()) value.expected("a whole number");
}

void check_string(const JsonValue& value) {
  if (!value.raw().is_string()) value.expected("a string");
}

void check_bool(const JsonValue& value) {
  if (!value.raw().is_boolean()) value.expected("true or false");
}

void check_vector(const JsonValue& value, std::size_t size) {
  const std::vector<JsonValue> items = value.as_array();
  if (items.size() != size) {
    value.fail("expected " + std::to_string(size) + " numbers, got " +
               std::to_string(items.size()));
  }
  for (const JsonValue& item : items) (void)item.as_number();
}

void check_strings(const JsonValue& value) {
  for (const JsonValue& item : value.as_array()) check_string(item);
}

void check_shape(const JsonValue& shape) {
  const JsonValue owner = shape.at("owner");
  const std::string kind = owner.at("kind").as_string();
  if (kind != "static" && kind != "object" && kind != "agent") {
    owner.at("kind").fail("unknown owner kind " + quoted(kind) +
                          " (expected `static`, `object` or `agent`)");
  }
  (void)owner.at("name").as_string();
  if (owner.has("part")) (void)owner.at("part").as_string();
  const std::string primitive = shape.at("primitive").as_string();
  if (primitive == "box") {
    const std::vector<JsonValue> size = shape.at("size").as_array();
    check_vector(shape.at("size"), 3);
    for (const JsonValue& extent : size) (void)extent.as_positive();
  } else if (primitive == "sphere") {
    (void)shape.at("radius").as_positive();
  } else if (primitive == "cylinder" || primitive == "capsule") {
    (void)shape.at("radius").as_positive();
    (void)shape.at("length").as_number();
  } else {
    shape.at("primitive")
        .fail("unknown primitive " + quoted(primitive) +
              " (the viewer draws `box`, `sphere`, `cylinder` and `capsule`)");
  }
  check_vector(shape.at("position"), 3);
  check_vector(shape.at("rotation"), 4);
}

void check_frame(const JsonValue& frame) {
  check_integer(frame.at("frame"));
  (void)frame.at("time_s").as_number();
  // Absent on the frames --trace-shapes-every N skips: the page draws the last frame's shapes.
  if (frame.has("shapes")) {
    for (const JsonValue& shape : frame.at("shapes").as_array()) check_shape(shape);
  }
  if (frame.has("goals")) {
    for (const JsonValue& goal : frame.at("goals").as_array()) {
      check_string(goal.at("goal"));
      check_string(goal.at("status"));
      check_integer(goal.at("frame"));
      check_bool(goal.at("holds_now"));
    }
  }
  if (frame.has("sees")) {
    for (const JsonValue& seen : frame.at("sees").as_array()) {
      check_strings(seen.at("path"));
      if (seen.has("objects")) {
        for (const JsonValue& object : seen.at("objects").as_array()) {
          check_string(object.at("object"));
        }
      }
    }
  }
  if (frame.has("running")) {
    for (const JsonValue& running : frame.at("running").as_array()) {
      check_string(running.at("action"));
      check_string(running.at("params"));
    }
  }
  if (frame.has("eyes")) {  // version 2
    for (const JsonValue& eye : frame.at("eyes").as_array()) {
      check_string(eye.at("agent"));
      check_vector(eye.at("position"), 3);
      check_vector(eye.at("forward"), 3);
      if (eye.has("up")) check_vector(eye.at("up"), 3);
      if (eye.has("fov_deg")) (void)eye.at("fov_deg").as_positive();
      if (eye.has("vfov_deg")) (void)eye.at("vfov_deg").as_positive();
      if (eye.has("range")) (void)eye.at("range").as_positive();
    }
  }
  if (frame.has("sight_lines")) {  // version 2
    for (const JsonValue& line : frame.at("sight_lines").as_array()) {
      check_strings(line.at("path"));
      check_string(line.at("target").at("name"));
      check_vector(line.at("from"), 3);
      check_vector(line.at("to"), 3);
      check_bool(line.at("visible"));
      if (line.has("in_view")) check_bool(line.at("in_view"));
      if (line.has("seen")) check_bool(line.at("seen"));
      if (line.has("world")) check_strings(line.at("world"));
      if (line.has("blocked_at") && !line.at("blocked_at").raw().is_null()) {
        check_vector(line.at("blocked_at"), 3);
      }
      if (line.has("goal") && !line.at("goal").raw().is_null()) check_string(line.at("goal"));
    }
  }
}

void check_search(const JsonValue& search) {
  for (const JsonValue& sequence : search.at("sequences").as_array()) {
    check_integer(sequence.at("id"));
    if (sequence.has("parent") && !sequence.at("parent").raw().is_null()) {
      check_integer(sequence.at("parent"));
    }
    for (const JsonValue& action : sequence.at("actions").as_array()) {
      check_string(action.at("action"));
      if (action.has("params")) {
        for (const std::string& key : action.at("params").keys()) {
          check_string(action.at("params").at(key));
        }
      }
    }
    check_string(sequence.at("end"));
  }
}

}  // namespace

void check_view_trace(const JsonDocument& document) {
  const JsonValue root = json_root(document);
  if (!root.raw().is_object()) root.expected("a selfsim trace (an object)");
  const std::string format = root.at("format").as_string();
  if (format != "selfsim-trace") {
    root.at("format").fail("not a selfsim trace: the format is " + quoted(format) +
                           ", expected `selfsim-trace`");
  }
  check_integer(root.at("version"));
  const int version = root.at("version").as_int();
  if (version < 1 || version > kViewerTraceVersion) {
    root.at("version").fail("trace version " + std::to_string(version) +
                            " is not one this viewer reads (1 to " +
                            std::to_string(kViewerTraceVersion) + ")");
  }
  if (root.has("frame_rate")) (void)root.at("frame_rate").as_positive();
  for (const JsonValue& shape : root.at("static_shapes").as_array()) check_shape(shape);
  for (const JsonValue& frame : root.at("frames").as_array()) check_frame(frame);
  if (root.has("actions")) {
    for (const JsonValue& action : root.at("actions").as_array()) {
      check_string(action.at("action"));
      check_integer(action.at("start_frame"));
      check_integer(action.at("end_frame"));
      check_string(action.at("outcome"));
    }
  }
  if (root.has("search") && !root.at("search").raw().is_null()) check_search(root.at("search"));
}

std::string escape_for_script(const std::string& json) {
  std::string escaped;
  escaped.reserve(json.size() + json.size() / 64);
  for (const char c : json) {
    // `<` stands only inside JSON strings, where \u003c means the same: no `</script` remains.
    if (c == '<') {
      escaped += "\\u003c";
    } else {
      escaped += c;
    }
  }
  return escaped;
}

}  // namespace selfsim::cli
