// Plugins that must be refused, one per BAD_PLUGIN value: 1 exports no entry point, 2 was built
// for another plugin ABI, 3 throws while registering, 4 registers a built-in's name.
#include <stdexcept>

#include "actions/wait.hpp"
#include "engine/action/plugin.hpp"

#if BAD_PLUGIN == 1
extern "C" __attribute__((visibility("default"))) int selfsim_register_action(int, void*) {
  return selfsim::kPluginAbiVersion;  // a near miss of the entry point's name
}
#elif BAD_PLUGIN == 2
extern "C" __attribute__((visibility("default"))) int selfsim_register_actions(
    int, selfsim::ActionRegistry* registry) {
  registry->add<selfsim::actions::Wait>("waiting");
  return selfsim::kPluginAbiVersion + 41;
}
#elif BAD_PLUGIN == 3
SELFSIM_REGISTER_ACTIONS(registry) {
  registry.add<selfsim::actions::Wait>("waiting");  // then fails: none of it may stay
  throw std::runtime_error("the plugin's settings file is missing");
}
#elif BAD_PLUGIN == 4
SELFSIM_REGISTER_ACTIONS(registry) { registry.add<selfsim::actions::Wait>("wait"); }
#endif
