// Reading user-written JSON files: parse errors with line and column, field errors with the JSON
// pointer and what was expected, unknown fields with a suggestion (used by scene and sidecar).
#pragma once

#include <initializer_list>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dsl/diagnostics.hpp"
#include "dsl/numbers.hpp"
#include "engine/model/geometry.hpp"

namespace selfsim {

/// A parsed JSON document and where it came from.
struct JsonDocument {
  std::string path;
  nlohmann::json root;
};

/// Parses JSON text from `file`; any problem (a syntax error, a number too large for a double)
/// becomes `FILE:LINE:COL: error: invalid JSON: ...` with the line and a caret.
nlohmann::json parse_json_text(const std::string& text, const std::string& file);

/// Reads (read_input_file; what: e.g. "the scene file") and parses a JSON file; a syntax error
/// becomes `FILE:LINE:COL: error: invalid JSON: ...`.
JsonDocument read_json_file(const std::string& path, const std::string& what);

/// Throws InputError `FILE: error: at POINTER: MESSAGE`.
[[noreturn]] void fail_at(const std::string& file, const std::string& pointer,
                          const std::string& message);

/// The JSON type of a value as a user reads it ("a number", "a string", "an object", ...).
std::string json_type_name(const nlohmann::json& value);

/// The largest magnitude of a number in a scene or sidecar (metres, seconds, degrees, radians):
/// larger ones are errors, not overflows later.
inline constexpr double kMaxJsonNumber = 1e6;

/// A JSON value at a pointer in a document, with typed accessors that fail with the place.
class JsonValue {
 public:
  JsonValue(const JsonDocument& document, const nlohmann::json& value, std::string pointer)
      : document_(&document), value_(&value), pointer_(std::move(pointer)) {}

  const nlohmann::json& raw() const { return *value_; }
  const std::string& pointer() const { return pointer_; }
  const std::string& file() const { return document_->path; }
  [[noreturn]] void fail(const std::string& message) const;
  /// Fails with "expected WHAT, got TYPE".
  [[noreturn]] void expected(const std::string& what) const;

  // Scalars and containers of this value itself.
  double as_number() const;    ///< a number within +-kMaxJsonNumber
  double as_positive() const;  ///< a number > 0
  int as_int() const;
  bool as_bool() const;
  std::string as_string() const;  ///< a non-empty string
  std::vector<JsonValue> as_array(std::size_t min_size = 0) const;
  Vec3 as_vec3() const;  ///< [x, y, z]
  /// This string's index among `names`; fails with "unknown KIND `name`" and "did you mean".
  int as_name_among(const std::vector<std::string>& names, const std::string& kind) const;

  // Object members: each checks that this value is an object.
  bool has(const std::string& key) const;
  JsonValue at(const std::string& key) const;  ///< a required member
  /// Rejects members not in `allowed`, suggesting the closest allowed name.
  void allow_only(std::initializer_list<const char*> allowed) const;
  std::vector<std::string> keys() const;
  double number_or(const std::string& key, double fallback) const;
  std::string string_or(const std::string& key, const std::string& fallback) const;
  bool bool_or(const std::string& key, bool fallback) const;

 private:
  void require_object() const;
  const JsonDocument* document_;
  const nlohmann::json* value_;
  std::string pointer_;
};

/// The root of a document as a JsonValue (pointer "").
inline JsonValue json_root(const JsonDocument& document) {
  return JsonValue(document, document.root, "");
}

/// A shape written as {"box": [sx, sy, sz]}, {"cylinder": {"radius", "length"}}, ...
/// (docs/scene.md).
Shape read_shape(const JsonValue& value);

/// A pose written as {"xyz": [x, y, z], "rpy": [roll, pitch, yaw]} or {"xyz", "yaw"}.
Pose read_pose(const JsonValue& value);

}  // namespace selfsim
