// libFuzzer target: any bytes given to the event-script parser give a script or an InputError;
// a script that parses is then run in the false-belief world for a few simulated frames, which
// must answer every question or refuse the script with an InputError (unknown names,
// impossible events, more frames than the budget), never crash or hang.
#include <cstdint>
#include <string>

#include "dsl/events.hpp"
#include "engine/model/scene.hpp"
#include "engine/replay/replay.hpp"

namespace {

const selfsim::Scene& false_belief_world() {
  static const selfsim::Scene scene =
      selfsim::load_scene(SELFSIM_SOURCE_DIR "/examples/false_belief/scene.json");
  return scene;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  selfsim::EventScript script;
  try {
    script = selfsim::parse_event_script(text, "fuzz.events");
  } catch (const selfsim::InputError&) {
    return 0;  // bad input is expected; only crashes and hangs are findings
  }
  // Running costs simulated frames (four minds perceiving on each): a budget of a few keeps
  // each input quick while every kind of event starts and every question is answered.
  constexpr std::int64_t kFrames = 6;
  const selfsim::Scene& scene = false_belief_world();
  try {
    selfsim::Observer observer(scene.model, scene.initial);
    observer.limit_frames(kFrames);
    (void)observer.replay(script, {});
  } catch (const selfsim::InputError&) {
  }
  return 0;
}
