// A controller embedding selfsim's observer: events, then world snapshots, then questions.
#include <iostream>
#include <selfsim/engine/model/scene.hpp>
#include <selfsim/engine/replay/replay.hpp>
#include <selfsim/selfsim.hpp>
#include <string>

namespace {

/// Prints a question and its answer; returns whether the answer is the expected one.
bool check(const selfsim::Observer& observer, const std::string& question,
           const std::string& expected) {
  const std::string answer = observer.ask(question);
  std::cout << question << ": " << answer << "\n";
  if (answer == expected) return true;
  std::cerr << "embed: expected '" << expected << "'\n";
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: embed examples/false_belief/scene.json\n";
    return 2;
  }
  try {
    const selfsim::Scene scene = selfsim::load_scene(argv[1]);
    selfsim::Observer observer(scene.model, scene.initial);

    // Events, as a controller that recognises them would report them.
    observer.run_events(
        "sally enters kitchen\n"
        "anne enters kitchen\n"
        "marble is in basket\n"
        "sally exits kitchen\n");

    // Then world snapshots, as a tracker would deliver them at 30 Hz: Anne carries the marble
    // to the box, a few centimetres a frame, while Sally is outside.
    const int marble = scene.model->find_object("marble");
    const int anne = scene.model->find_agent("anne");
    const int box = scene.model->find_region("box");
    selfsim::WorldState world = observer.world();
    const selfsim::Vec3 from = world.objects[marble].pose.translation();
    const selfsim::Vec3 to = scene.model->regions[box].pose.translation();
    for (int frame = 1; frame <= 30; ++frame) {
      const double along = frame / 30.0;
      world.objects[marble].pose.translation() = from + along * (to - from);
      world.agents[anne].gaze_yaw = 3.14159265358979;  // she looks at what she does
      observer.observe(world);
    }

    bool ok = true;
    ok &= check(observer, "where is marble", "box");
    ok &= check(observer, "where does sally think marble is", "basket");
    ok &= check(observer, "where does anne think sally thinks marble is", "basket");
    ok &= check(observer, "sally believes marble in basket", "yes");
    ok &= check(observer, "anne knows marble in box", "yes");
    return ok ? 0 : 1;
  } catch (const selfsim::InputError& error) {
    std::cerr << error.what() << "\n";
    return 2;
  }
}
