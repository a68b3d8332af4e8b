// The action registry: registration, lookup and the message for an unknown name.
#include "engine/action/registry.hpp"

#include <stdexcept>

#include "dsl/diagnostics.hpp"
#include "dsl/names.hpp"

namespace selfsim {

void ActionRegistry::add_type(ActionType type) {
  if (type.name.empty()) throw std::invalid_argument("ActionRegistry: an action needs a name");
  if (!type.factory) {
    throw std::invalid_argument("ActionRegistry: action '" + type.name + "' has no factory");
  }
  if (types_.count(type.name) > 0) {
    throw std::invalid_argument("ActionRegistry: action '" + type.name + "' is already registered");
  }
  std::string name = type.name;
  types_.emplace(std::move(name), std::move(type));
}

const ActionType* ActionRegistry::find(const std::string& name) const {
  const auto found = types_.find(name);
  return found == types_.end() ? nullptr : &found->second;
}

std::string ActionRegistry::unknown_message(const std::string& name) const {
  const std::vector<std::string> known = names();
  std::string list;
  for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
  return unknown_name("action", name) +
         (list.empty() ? " (no actions are registered)" : " (known actions: " + list + ")") +
         did_you_mean(name, known);
}

const ActionType& ActionRegistry::at(const std::string& name) const {
  const ActionType* type = find(name);
  if (type == nullptr) throw InputError(Diagnostic{SourcePlace{}, unknown_message(name), ""});
  return *type;
}

std::unique_ptr<Action> ActionRegistry::create(const std::string& name) const {
  std::unique_ptr<Action> action = at(name).factory();
  if (!action) throw std::logic_error("the factory of action '" + name + "' returned null");
  return action;
}

std::vector<std::string> ActionRegistry::names() const {
  std::vector<std::string> names;
  for (const auto& entry : types_) names.push_back(entry.first);
  return names;
}

}  // namespace selfsim
