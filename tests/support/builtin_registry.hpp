// The registry of selfsim's built-in actions, made once: the tests that read trees or plan with
// the built-ins share it instead of each registering its own.
#pragma once

#include "actions/builtins.hpp"

namespace selfsim::testing {

inline const ActionRegistry& builtin_registry() {
  static const ActionRegistry registry = [] {
    ActionRegistry made;
    register_builtin_actions(made);
    return made;
  }();
  return registry;
}

}  // namespace selfsim::testing
