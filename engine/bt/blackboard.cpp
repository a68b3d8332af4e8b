// Blackboard values, references and scopes with SubTree remapping.
#include "engine/bt/blackboard.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace selfsim::bt {

BlackboardValue::Type BlackboardValue::type() const {
  if (std::holds_alternative<double>(value_)) return Type::kNumber;
  if (std::holds_alternative<bool>(value_)) return Type::kBool;
  return Type::kText;
}

std::string BlackboardValue::to_text() const {
  switch (type()) {
    case Type::kText:
      return as_text();
    case Type::kBool:
      return as_bool() ? "true" : "false";
    case Type::kNumber:
      break;
  }
  const double number = as_number();
  char buffer[32];
  // Whole numbers as integers ("10", not "1e+01"), the others in the shortest form that reads
  // back to the same double, so a port sees exactly the value.
  if (number == std::floor(number) && std::fabs(number) < 1e15) {
    std::snprintf(buffer, sizeof buffer, "%.0f", number);
    return buffer;
  }
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, number);
    if (std::strtod(buffer, nullptr) == number) break;
  }
  return buffer;
}

std::string BlackboardValue::describe() const {
  switch (type()) {
    case Type::kNumber:
      return "the number " + to_text();
    case Type::kBool:
      return std::string("the boolean ") + to_text();
    case Type::kText:
      break;
  }
  return "the text '" + as_text() + "'";
}

const char* value_type_name(BlackboardValue::Type type) {
  switch (type) {
    case BlackboardValue::Type::kNumber:
      return "number";
    case BlackboardValue::Type::kText:
      return "text";
    case BlackboardValue::Type::kBool:
      return "boolean";
  }
  return "?";
}

bool text_as_number(const std::string& text, double* number) {
  if (text.empty() || text.find_first_of(" \t\r\nxXpP") != std::string::npos) return false;
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(value)) return false;
  *number = value;
  return true;
}

std::string blackboard_reference(const std::string& value, const std::string& port) {
  if (value.size() < 2 || value.front() != '{' || value.back() != '}') return "";
  const std::string key = value.substr(1, value.size() - 2);
  if (key == "=") return port;
  return key;
}

const BlackboardValue* BlackboardScope::find(const std::string& key) const {
  return const_cast<BlackboardScope*>(this)->find_mutable(key);
}

BlackboardValue* BlackboardScope::find_mutable(const std::string& key) {
  if (const auto found = local_.entries.find(key); found != local_.entries.end()) {
    return &found->second;
  }
  if (parent_ == nullptr) return nullptr;
  if (const auto remap = local_.remapped.find(key); remap != local_.remapped.end()) {
    return parent_->find_mutable(remap->second);
  }
  if (local_.autoremap && !key.empty() && key[0] != '_') return parent_->find_mutable(key);
  return nullptr;
}

void BlackboardScope::set(const std::string& key, BlackboardValue value) {
  if (const auto found = local_.entries.find(key); found != local_.entries.end()) {
    found->second = std::move(value);
    return;
  }
  if (parent_ != nullptr) {
    if (const auto remap = local_.remapped.find(key); remap != local_.remapped.end()) {
      parent_->set(remap->second, std::move(value));
      return;
    }
    if (local_.autoremap && !key.empty() && key[0] != '_') {
      parent_->set(key, std::move(value));
      return;
    }
  }
  local_.entries.emplace(key, std::move(value));
}

}  // namespace selfsim::bt
