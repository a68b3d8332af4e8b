// The blackboard of a behaviour tree: typed values by key, one per tree and one per SubTree,
// with SubTree remapping and _autoremap (BehaviorTree.CPP 4's rules).
#pragma once

#include <map>
#include <string>
#include <variant>

namespace selfsim::bt {

/// A blackboard value: a number, a text or a boolean. Plain data: copying a blackboard copies
/// its values, and no two copies share anything.
class BlackboardValue {
 public:
  enum class Type { kNumber, kText, kBool };
  BlackboardValue() : value_(std::string()) {}
  static BlackboardValue number(double value) { return BlackboardValue(Storage(value)); }
  static BlackboardValue text(std::string value) {
    return BlackboardValue(Storage(std::move(value)));
  }
  static BlackboardValue boolean(bool value) { return BlackboardValue(Storage(value)); }

  Type type() const;
  double as_number() const { return std::get<double>(value_); }
  const std::string& as_text() const { return std::get<std::string>(value_); }
  bool as_bool() const { return std::get<bool>(value_); }
  /// The value as a port reads it: a number in its shortest exact decimal form ("3", "0.5"),
  /// a text as it is, a boolean as "true" or "false".
  std::string to_text() const;
  /// "the number 3", "the text 'left'", "the boolean true", for messages.
  std::string describe() const;
  bool operator==(const BlackboardValue& other) const { return value_ == other.value_; }
  bool operator!=(const BlackboardValue& other) const { return value_ != other.value_; }

 private:
  using Storage = std::variant<double, std::string, bool>;
  explicit BlackboardValue(Storage value) : value_(std::move(value)) {}
  Storage value_;
};

/// "number", "text", "boolean".
const char* value_type_name(BlackboardValue::Type type);

/// The number a text spells when it is a whole decimal number ("3", "-0.5", "1e3"), for
/// arithmetic on values that came in as text (literal SubTree remappings, SetBlackboard).
bool text_as_number(const std::string& text, double* number);

/// The key of a blackboard reference `{key}` (`{=}` gives `port`, BehaviorTree.CPP's short form
/// for the port's own name), or "" when `value` is a literal.
std::string blackboard_reference(const std::string& value, const std::string& port = "");

/// One scope's entries and how it reaches its parent's: a tree's root blackboard has no
/// parent; a SubTree's maps some keys to the parent's (`remapped`) and, with `autoremap`,
/// every other key that does not start with `_`.
struct Blackboard {
  std::map<std::string, BlackboardValue> entries;
  std::map<std::string, std::string> remapped;  ///< this scope's key: the parent's key
  bool autoremap = false;

  bool operator==(const Blackboard& other) const {
    return entries == other.entries && remapped == other.remapped && autoremap == other.autoremap;
  }
};

/// The chain of scopes a tick is in, built on the stack while it runs (never stored): the
/// blackboard of the innermost SubTree, and the scope it was ticked from.
class BlackboardScope {
 public:
  BlackboardScope(Blackboard& local, BlackboardScope* parent) : local_(local), parent_(parent) {}
  /// The value of `key` seen from here (following remapping), or null when it is not set.
  const BlackboardValue* find(const std::string& key) const;
  /// Sets `key` where it lives: here, or in the parent it is remapped to; creates it here when
  /// it lives nowhere yet (BehaviorTree.CPP's `:=`).
  void set(const std::string& key, BlackboardValue value);
  /// The tree's own blackboard at the top of the chain.
  BlackboardScope& root() { return parent_ != nullptr ? parent_->root() : *this; }

 private:
  BlackboardValue* find_mutable(const std::string& key);
  Blackboard& local_;
  BlackboardScope* parent_;
};

}  // namespace selfsim::bt
