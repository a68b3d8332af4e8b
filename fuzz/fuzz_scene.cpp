// libFuzzer target: any bytes given to the scene loader as a scene file give a scene or an
// InputError (with its place), never a crash or a hang. The input is written to
// scenes/fuzz/scene.json under the working directory, so that the examples' robot path
// "../../robots/..." resolves to ./robots (scripts/fuzz.sh links it to the repository's).
// A scene that loads is perceived from every agent once, as `selfsim see` would.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "dsl/diagnostics.hpp"
#include "engine/model/bodies.hpp"
#include "engine/model/scene.hpp"
#include "engine/sight/perception.hpp"
#include "engine/sight/sight.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = [] {
    std::filesystem::create_directories("scenes/fuzz");
    return std::string("scenes/fuzz/scene.json");
  }();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    const selfsim::Scene scene = selfsim::load_scene(path);
    const selfsim::SightIndex index(selfsim::world_shapes(*scene.model, scene.initial));
    for (int agent = 0; agent < static_cast<int>(scene.model->agents.size()); ++agent) {
      (void)selfsim::perceive(*scene.model, scene.initial, index, agent);
    }
  } catch (const selfsim::InputError&) {
    // bad input is expected
  }
  return 0;
}
