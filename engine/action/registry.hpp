// The action registry: action types by name, each with its declared ports and a factory.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "engine/action/action.hpp"

namespace selfsim {

/// Makes a fresh instance of an action type.
using ActionFactory = std::function<std::unique_ptr<Action>()>;

/// A registered action type: its name, its declared ports and how to make one.
struct ActionType {
  std::string name;
  PortList ports;
  ActionFactory factory;
};

namespace detail {
template <class T, class = void>
struct HasPorts : std::false_type {};
template <class T>
struct HasPorts<T, std::void_t<decltype(T::ports())>>
    : std::is_convertible<decltype(T::ports()), PortList> {};
}  // namespace detail

/// The action types by name. Built-ins and a user's own actions register the same way:
/// `registry.add<Grab>("grab")`, or with a factory for constructor arguments.
class ActionRegistry {
 public:
  /// Registers T (default-constructed) under `name`.
  template <class T>
  void add(const std::string& name) {
    check_type<T>();
    if constexpr (kIsAction<T>) {
      static_assert(std::is_default_constructible_v<T>,
                    "this action has no default constructor: register it with a factory, "
                    "registry.add<T>(name, [&] { return std::make_unique<T>(args...); })");
      add_type(ActionType{name, T::ports(), [] { return std::make_unique<T>(); }});
    }
  }

  /// Registers T made by `factory` (for actions needing constructor arguments, e.g. settings).
  template <class T, class Factory>
  void add(const std::string& name, Factory factory) {
    check_type<T>();
    static_assert(std::is_invocable_v<Factory>, "the factory must be callable with no arguments");
    if constexpr (kIsAction<T> && std::is_invocable_v<Factory>) {
      add_type(ActionType{name, T::ports(),
                          [factory]() -> std::unique_ptr<Action> { return factory(); }});
    }
  }

  /// Registers a type described by hand (bindings, tests). Throws std::invalid_argument when the
  /// name is empty or taken.
  void add_type(ActionType type);

  /// The type named `name`, or nullptr.
  const ActionType* find(const std::string& name) const;
  /// The type named `name`; throws InputError "unknown action `grap` (...); did you mean `grab`?".
  const ActionType& at(const std::string& name) const;
  /// A fresh instance of `name` (throws like at()).
  std::unique_ptr<Action> create(const std::string& name) const;
  /// The registered names, sorted.
  std::vector<std::string> names() const;
  /// The message for an unknown name, with "did you mean" and the known names.
  std::string unknown_message(const std::string& name) const;

 private:
  template <class T>
  static constexpr bool kIsAction =
      std::is_base_of_v<Action, T>&& detail::HasPorts<T>::value && !std::is_abstract_v<T>;

  template <class T>
  static void check_type() {
    static_assert(std::is_base_of_v<Action, T>,
                  "an action type must derive from selfsim::Action (or ClonableAction<T>)");
    static_assert(detail::HasPorts<T>::value,
                  "an action type must declare its parameters: `static PortList ports()`");
    static_assert(!std::is_abstract_v<T>,
                  "this action type does not implement every pure virtual of selfsim::Action: "
                  "applicable, valid_parameters, start, tick and clone (ClonableAction<T> "
                  "gives clone)");
  }

  std::map<std::string, ActionType> types_;
};

}  // namespace selfsim
