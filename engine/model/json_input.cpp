// Reading user-written JSON with precise error places (line/column, JSON pointer).
#include "engine/model/json_input.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "dsl/input_file.hpp"
#include "dsl/names.hpp"

namespace selfsim {

namespace {

// RFC 6901: "~" and "/" in a key are escaped in a pointer.
std::string escape_pointer_token(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out += c;
    }
  }
  return out;
}

// nlohmann's message reads "[json.exception.parse_error.101] parse error at line 1, column 5:
// syntax error ..."; keep only what comes after the place, which we print ourselves.
std::string parse_error_reason(const std::string& what) {
  const std::size_t column = what.find("column ");
  std::size_t start = what.find(": ", column == std::string::npos ? 0 : column);
  if (start == std::string::npos) return what;
  return what.substr(start + 2);
}

// An InputError at byte `offset` of `text`: line, column and the line itself for the caret.
[[noreturn]] void fail_at_byte(const std::string& file, const std::string& text, std::size_t offset,
                               const std::string& message) {
  throw InputError({place_at_byte(file, text, offset), message, line_at_byte(text, offset)});
}

// Thrown by DocumentBuilder out of the parser.
struct DuplicateKey {
  std::string object_pointer;
  std::string key;
};

// Builds the document from the parser's events (nlohmann's SAX interface), refusing a key given
// twice in one object (nlohmann would keep the last silently). Each event costs O(log n) at
// most, so reading is linear in the text: nlohmann's own callback parser searches the whole
// parent container at each value's end, quadratic in a wide array.
class DocumentBuilder {
 public:
  using json = nlohmann::json;
  explicit DocumentBuilder(json& root) : root_(root) {}

  bool null() { return put(nullptr); }
  bool boolean(bool value) { return put(value); }
  bool number_integer(json::number_integer_t value) { return put(value); }
  bool number_unsigned(json::number_unsigned_t value) { return put(value); }
  bool number_float(json::number_float_t value, const json::string_t& /*text*/) {
    return put(value);
  }
  bool string(json::string_t& value) { return put(std::move(value)); }
  bool binary(json::binary_t& value) { return put(json::binary(std::move(value))); }
  bool start_object(std::size_t /*size*/) {
    put(json::object());
    open_.push_back({last_, false, -1, {}});
    return true;
  }
  bool key(json::string_t& key) {
    Open& object = open_.back();
    if (object.value->contains(key)) throw DuplicateKey{pointer(), key};
    object.key = std::move(key);
    return true;
  }
  bool end_object() {
    open_.pop_back();
    return true;
  }
  bool start_array(std::size_t /*size*/) {
    put(json::array());
    open_.push_back({last_, true, -1, {}});
    return true;
  }
  bool end_array() {
    open_.pop_back();
    return true;
  }
  bool parse_error(std::size_t position, const std::string& /*token*/,
                   const nlohmann::detail::exception& error) {
    error_position = position;
    error_id = error.id;
    error_what = error.what();
    return false;
  }

  std::size_t error_position = 0;  ///< 1-based index of the last character read
  int error_id = 0;                ///< nlohmann's error id (101: syntax, 406: number overflow)
  std::string error_what;

 private:
  struct Open {
    json* value;  // the container (stable: only the innermost container grows)
    bool is_array;
    int index;        // arrays: the element being read
    std::string key;  // objects: the key being read
  };

  bool put(json value) {
    if (open_.empty()) {
      root_ = std::move(value);
      last_ = &root_;
      return true;
    }
    Open& container = open_.back();
    if (container.is_array) {
      container.value->push_back(std::move(value));
      ++container.index;
      last_ = &container.value->back();
    } else {
      json& slot = (*container.value)[container.key];
      slot = std::move(value);
      last_ = &slot;
    }
    return true;
  }

  // The pointer of the innermost open object (RFC 6901 escapes).
  std::string pointer() const {
    std::string out;
    for (std::size_t i = 0; i + 1 < open_.size(); ++i) {
      out += "/" + (open_[i].is_array ? std::to_string(open_[i].index)
                                      : escape_pointer_token(open_[i].key));
    }
    return out;
  }

  json& root_;
  json* last_ = nullptr;
  std::vector<Open> open_;
};

}  // namespace

nlohmann::json parse_json_text(const std::string& text, const std::string& file) {
  // nlohmann stops at a NUL as at the end of the input: whatever follows would be ignored.
  const std::size_t nul = text.find('\0');
  if (nul != std::string::npos) fail_at_byte(file, text, nul, "invalid JSON: a NUL byte");
  nlohmann::json document;
  DocumentBuilder builder(document);
  bool parsed = false;
  try {
    parsed = nlohmann::json::sax_parse(text, &builder);
  } catch (const DuplicateKey& duplicate) {
    fail_at(
        file, duplicate.object_pointer.empty() ? "/" : duplicate.object_pointer,
        "the key " + selfsim::quoted(duplicate.key) + " is given twice (JSON keeps only the last)");
  }
  if (parsed) return document;
  const std::size_t last = builder.error_position == 0 ? 0 : builder.error_position - 1;
  if (builder.error_id == 406) {
    // A number too large for a double ("1e400"): the parser stops just after it.
    std::size_t begin = std::min(last + 1, text.size());
    while (begin > 0 && std::strchr("0123456789+-.eE", text[begin - 1]) != nullptr) --begin;
    std::size_t end = begin;
    while (end < text.size() && std::strchr("0123456789+-.eE", text[end]) != nullptr) ++end;
    fail_at_byte(file, text, begin,
                 "invalid JSON: the number " + text.substr(begin, end - begin) + " is too large");
  }
  fail_at_byte(file, text, std::min(last, text.size()),
               "invalid JSON: " + parse_error_reason(builder.error_what));
}

JsonDocument read_json_file(const std::string& path, const std::string& what) {
  JsonDocument document;
  document.path = path;
  document.root = parse_json_text(read_input_file(path, what), path);
  return document;
}

void fail_at(const std::string& file, const std::string& pointer, const std::string& message) {
  Diagnostic diagnostic;
  diagnostic.place.file = file;
  diagnostic.place.json_pointer = pointer.empty() ? "/" : pointer;
  diagnostic.message = message;
  throw InputError(diagnostic);
}

std::string json_type_name(const nlohmann::json& value) {
  switch (value.type()) {
    case nlohmann::json::value_t::null:
      return "null";
    case nlohmann::json::value_t::object:
      return "an object";
    case nlohmann::json::value_t::array:
      return "an array";
    case nlohmann::json::value_t::string:
      return "a string";
    case nlohmann::json::value_t::boolean:
      return "a boolean";
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned:
    case nlohmann::json::value_t::number_float:
      return "a number";
    default:
      return "an unsupported value";
  }
}

void JsonValue::fail(const std::string& message) const { fail_at(file(), pointer_, message); }

void JsonValue::expected(const std::string& what) const {
  fail("expected " + what + ", got " + json_type_name(*value_));
}

double JsonValue::as_number() const {
  if (!value_->is_number()) expected("a number");
  const double number = value_->get<double>();
  // Finite is not enough: 1e300 m boxes overflow every geometry routine downstream (FCL's
  // bounding volumes, degrees to radians), so a scene's numbers stay within a million.
  if (!(std::abs(number) <= kMaxJsonNumber)) {
    fail("expected a number from -1000000 to 1000000, got " + value_->dump());
  }
  return number;
}

double JsonValue::as_positive() const {
  if (!value_->is_number()) expected("a positive number");
  const double number = as_number();
  if (!(number > 0)) fail("expected a positive number, got " + value_->dump());
  return number;
}

int JsonValue::as_int() const {
  if (!value_->is_number_integer()) expected("an integer");
  const long long number = value_->get<long long>();
  if (number < -1000000 || number > 1000000) fail("integer out of range: " + value_->dump());
  return static_cast<int>(number);
}

bool JsonValue::as_bool() const {
  if (!value_->is_boolean()) expected("true or false");
  return value_->get<bool>();
}

std::string JsonValue::as_string() const {
  if (!value_->is_string()) expected("a string");
  std::string text = value_->get<std::string>();
  if (text.empty()) fail("expected a non-empty string");
  return text;
}

std::vector<JsonValue> JsonValue::as_array(std::size_t min_size) const {
  if (!value_->is_array()) expected("an array");
  if (value_->size() < min_size) {
    fail("expected an array of at least " + std::to_string(min_size) + " elements, got " +
         std::to_string(value_->size()));
  }
  std::vector<JsonValue> items;
  for (std::size_t i = 0; i < value_->size(); ++i) {
    items.emplace_back(*document_, (*value_)[i], pointer_ + "/" + std::to_string(i));
  }
  return items;
}

Vec3 JsonValue::as_vec3() const {
  if (!value_->is_array() || value_->size() != 3) expected("an array of 3 numbers [x, y, z]");
  const std::vector<JsonValue> items = as_array();
  return Vec3(items[0].as_number(), items[1].as_number(), items[2].as_number());
}

void JsonValue::require_object() const {
  if (!value_->is_object()) expected("an object");
}

bool JsonValue::has(const std::string& key) const {
  require_object();
  return value_->contains(key);
}

JsonValue JsonValue::at(const std::string& key) const {
  require_object();
  const auto found = value_->find(key);
  if (found == value_->end()) fail("missing field " + selfsim::quoted(key));
  return JsonValue(*document_, *found, pointer_ + "/" + escape_pointer_token(key));
}

void JsonValue::allow_only(std::initializer_list<const char*> allowed) const {
  require_object();
  std::vector<std::string> names(allowed.begin(), allowed.end());
  for (const auto& item : value_->items()) {
    bool known = false;
    for (const std::string& name : names) known = known || name == item.key();
    if (known) continue;
    fail_at(file(), pointer_ + "/" + escape_pointer_token(item.key()),
            unknown_name("field", item.key()) + did_you_mean(item.key(), names));
  }
}

int JsonValue::as_name_among(const std::vector<std::string>& names, const std::string& kind) const {
  const NameLookup found = look_up_name(as_string(), names, kind);
  if (!found.found()) fail(found.problem);
  return found.index;
}

std::vector<std::string> JsonValue::keys() const {
  require_object();
  std::vector<std::string> out;
  for (const auto& item : value_->items()) out.push_back(item.key());
  return out;
}

double JsonValue::number_or(const std::string& key, double fallback) const {
  return has(key) ? at(key).as_number() : fallback;
}

std::string JsonValue::string_or(const std::string& key, const std::string& fallback) const {
  return has(key) ? at(key).as_string() : fallback;
}

bool JsonValue::bool_or(const std::string& key, bool fallback) const {
  return has(key) ? at(key).as_bool() : fallback;
}

Shape read_shape(const JsonValue& value) {
  const std::vector<std::string> types = {"box", "cylinder", "sphere", "capsule"};
  const std::string type = value.at("type").as_string();
  if (type == "box") {
    value.allow_only({"type", "size"});
    const JsonValue size = value.at("size");
    const std::vector<JsonValue> items = size.as_array();
    if (items.size() != 3) size.expected("an array of 3 positive numbers [x, y, z]");
    return Shape::box(items[0].as_positive(), items[1].as_positive(), items[2].as_positive());
  }
  if (type == "sphere") {
    value.allow_only({"type", "radius"});
    return Shape::sphere(value.at("radius").as_positive());
  }
  if (type == "cylinder" || type == "capsule") {
    value.allow_only({"type", "radius", "length"});
    const double radius = value.at("radius").as_positive();
    const double length = value.at("length").as_positive();
    return type == "cylinder" ? Shape::cylinder(radius, length) : Shape::capsule(radius, length);
  }
  value.at("type").fail(unknown_name("shape type", type) +
                        " (expected box, cylinder, sphere or capsule)" + did_you_mean(type, types));
}

Pose read_pose(const JsonValue& value) {
  value.allow_only({"xyz", "rpy", "yaw", "yaw_deg"});
  Pose pose = Pose::Identity();
  if (value.has("xyz")) pose.translation() = value.at("xyz").as_vec3();
  const int rotations =
      (value.has("rpy") ? 1 : 0) + (value.has("yaw") ? 1 : 0) + (value.has("yaw_deg") ? 1 : 0);
  if (rotations > 1)
    value.fail("give only one of " + selfsim::quoted("rpy") + ", " + selfsim::quoted("yaw") +
               " and " + selfsim::quoted("yaw_deg"));
  Vec3 rpy = Vec3::Zero();
  if (value.has("rpy")) rpy = value.at("rpy").as_vec3();
  if (value.has("yaw")) rpy.z() = value.at("yaw").as_number();
  if (value.has("yaw_deg")) rpy.z() = value.at("yaw_deg").as_number() * M_PI / 180;
  // URDF convention: fixed-axis roll about x, then pitch about y, then yaw about z.
  pose.linear() =
      (Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
       Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()))
          .toRotationMatrix();
  return pose;
}

}  // namespace selfsim
