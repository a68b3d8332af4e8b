// Plugins: shared libraries that register actions through one exported C entry point, loaded
// by `--plugin LIB.so` or by load_plugin() (docs/actions.md, "Plugins").
#pragma once

#include <string>

#include "engine/action/registry.hpp"

namespace selfsim {

/// The plugin interface's version. A plugin is built with the value of the selfsim it was compiled
/// against and loaded only by a selfsim with the same value: raised whenever Action,
/// ActionRegistry or anything they pass by value changes layout.
inline constexpr int kPluginAbiVersion = 1;

/// The exported entry point's name and type: called with the loader's kPluginAbiVersion, it
/// registers the plugin's actions only when that equals its own, and returns its own.
inline constexpr const char* kPluginEntryPoint = "selfsim_register_actions";
using PluginEntryPoint = int (*)(int host_abi_version, ActionRegistry* registry);

/// Loads the shared library at `path` and registers its actions in `registry`, all or none.
/// Throws InputError `PATH: error: ...` naming the library when the file is missing or no shared
/// library, exports no entry point, was built for another kPluginAbiVersion, throws while
/// registering, or registers a name `registry` already has. The library stays loaded until the
/// process ends (its actions' code lives there).
void load_plugin(const std::string& path, ActionRegistry& registry);

}  // namespace selfsim

/// Defines a plugin's entry point; the block that follows registers its actions:
///
///   SELFSIM_REGISTER_ACTIONS(registry) { registry.add<Wave>("wave"); }
#define SELFSIM_REGISTER_ACTIONS(registry)                                                \
  static void selfsim_plugin_register(::selfsim::ActionRegistry& registry);               \
  extern "C" __attribute__((visibility("default"))) int selfsim_register_actions(         \
      int host_abi_version, ::selfsim::ActionRegistry* into) {                            \
    if (host_abi_version == ::selfsim::kPluginAbiVersion) selfsim_plugin_register(*into); \
    return ::selfsim::kPluginAbiVersion;                                                  \
  }                                                                                       \
  static void selfsim_plugin_register(::selfsim::ActionRegistry& registry)
