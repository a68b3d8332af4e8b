// A controller embedding selfsim: the observer (events, then world snapshots, then questions)
// and, given the competitive game, the hypothetical robot imagining a carry through a Problem.
#include <iostream>
#include <selfsim/actions/builtins.hpp>
#include <selfsim/engine/model/scene.hpp>
#include <selfsim/engine/replay/replay.hpp>
#include <selfsim/engine/sim/action_log.hpp>
#include <selfsim/engine/sim/problem.hpp>
#include <selfsim/planners/motion.hpp>
#include <selfsim/planners/walks.hpp>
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

/// Imagines the hand-written hidden carry of the competitive game (`game_dir`) against its
/// `hide` goals, built as the command line builds it: a Problem with the built-in actions and
/// the motion planner as a service. Returns whether every goal was met.
bool imagine_hidden_carry(const std::string& game_dir) {
  selfsim::ActionRegistry registry;
  selfsim::register_builtin_actions(registry);
  selfsim::Problem problem = selfsim::Problem::load(game_dir + "/scene.json", registry);
  selfsim::MotionPlanner planner(problem.scene().model, 1);
  problem.services().provide(&planner);
  problem.load_goals(game_dir + "/game.goals", "hide");
  selfsim::Simulator simulator = problem.simulator();
  simulator.set_tree(problem.load_tree(game_dir + "/trees/carry_hidden.json"));
  selfsim::ActionLog log;
  simulator.add_listener(&log);
  simulator.run_until_idle();
  simulator.finish_goals();
  bool met = true;
  std::cout << "imagined carry_hidden: " << log.records().size() << " actions, "
            << simulator.frame() << " frames\n";
  for (const selfsim::GoalProgress& goal : simulator.goals().goals()) {
    std::cout << "  " << goal.text << ": " << selfsim::goal_status_name(goal.status) << "\n";
    met &= goal.status == selfsim::GoalStatus::kSatisfied;
  }
  return met;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 && argc != 3) {
    std::cerr << "usage: embed examples/false_belief/scene.json [examples/competitive_game]\n";
    return 2;
  }
  try {
    const selfsim::Scene scene = selfsim::load_scene(argv[1]);
    // People walk on planned ways, through doorways, as the command line has them walk.
    selfsim::PlannedWalks walks;
    selfsim::Observer observer(scene.model, scene.initial, &walks);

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
    if (argc == 3 && !imagine_hidden_carry(argv[2])) {
      std::cerr << "embed: the hidden carry should meet every hide goal\n";
      ok = false;
    }
    return ok ? 0 : 1;
  } catch (const selfsim::InputError& error) {
    std::cerr << error.what() << "\n";
    return 2;
  }
}
