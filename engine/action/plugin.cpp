// Loading plugins: dlopen, the entry point, the ABI check, and registration all or none.
#include "engine/action/plugin.hpp"

#include <dlfcn.h>

#include <exception>
#include <filesystem>
#include <system_error>
#include <vector>

#include "dsl/diagnostics.hpp"
#include "dsl/names.hpp"

namespace selfsim {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& message) {
  throw InputError(Diagnostic{SourcePlace{path, 0, 0, ""}, message, ""});
}

}  // namespace

void load_plugin(const std::string& path, ActionRegistry& registry) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (!std::filesystem::exists(status)) fail(path, "cannot load the plugin: no such file");
  if (!std::filesystem::is_regular_file(status)) {
    fail(path, "cannot load the plugin: it is not a regular file");
  }
  // A name without a slash would be looked up in the system's library paths, not here.
  const std::string where = path.find('/') == std::string::npos ? "./" + path : path;
  void* library = dlopen(where.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (library == nullptr) {
    const char* reason = dlerror();
    fail(path, std::string("cannot load the plugin: ") + (reason ? reason : "dlopen failed"));
  }
  // Never closed: the registered factories and the actions they make run the library's code.
  void* symbol = dlsym(library, kPluginEntryPoint);
  if (symbol == nullptr) {
    fail(path, std::string("not a selfsim plugin: it exports no ") + quoted(kPluginEntryPoint) +
                   " (define it with SELFSIM_REGISTER_ACTIONS, docs/actions.md)");
  }
  const auto entry = reinterpret_cast<PluginEntryPoint>(symbol);
  // Into a scratch registry first, so that a plugin that fails half-way registers nothing.
  ActionRegistry scratch;
  int plugin_abi = 0;
  try {
    plugin_abi = entry(kPluginAbiVersion, &scratch);
  } catch (const std::exception& thrown) {
    fail(path, std::string("the plugin failed while registering its actions: ") + thrown.what());
  } catch (...) {
    fail(path,
         "the plugin failed while registering its actions (it threw a non-standard exception)");
  }
  if (plugin_abi != kPluginAbiVersion) {
    fail(path, "the plugin was built for selfsim plugin ABI " + std::to_string(plugin_abi) +
                   ", this selfsim loads ABI " + std::to_string(kPluginAbiVersion) +
                   ": rebuild it against this selfsim");
  }
  const std::vector<std::string> names = scratch.names();
  for (const std::string& name : names) {
    if (registry.find(name) != nullptr) {
      fail(path, "the plugin registers the action " + quoted(name) +
                     ", which is already registered (built in, or by an earlier plugin)");
    }
  }
  for (const std::string& name : names) registry.add_type(*scratch.find(name));
}

}  // namespace selfsim
