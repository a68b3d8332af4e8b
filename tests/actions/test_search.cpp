// The search (planners/search) on the competitive game with the built-in actions: plans that meet
// their goals when simulated again, every strategy, the literal loop against snapshots,
// determinism, budgets, not-found reports, relevance and the estimate.
#include <atomic>
#include <catch2/catch.hpp>
#include <string>

#include "actions/builtins.hpp"
#include "dsl/parser.hpp"
#include "engine/bt/tree_json.hpp"
#include "engine/goals/evaluate.hpp"
#include "engine/model/robot_model.hpp"
#include "engine/model/seeds.hpp"
#include "engine/sim/action_log.hpp"
#include "engine/sim/problem.hpp"
#include "planners/motion.hpp"
#include "planners/plan_report.hpp"
#include "planners/search.hpp"
#include "planners/search_estimate.hpp"
#include "planners/search_samples.hpp"
#include "tests/support/builtin_registry.hpp"

namespace selfsim {
namespace {

const std::string kScene =
    std::string(SELFSIM_SOURCE_DIR) + "/examples/competitive_game/scene.json";

// A problem on the competitive game with `goals` (goal-language text of one set).
struct Planning {
  explicit Planning(const std::string& goals, std::uint64_t seed = 1,
                    const std::string& scene = kScene)
      : registry(testing::builtin_registry()),
        problem(Problem::load(scene, registry, options(seed))),
        planner(problem.scene().model, seed) {
    const GoalFile file = parse_goal_file("goals g { " + goals + " }", "test.goals");
    problem.set_goals(file.sets.front().goals, "g");
    problem.services().provide(&planner);
  }
  static SimulatorOptions options(std::uint64_t seed) {
    SimulatorOptions o;
    o.seed = seed;
    return o;
  }
  SearchResult run(SearchStrategy strategy, int max_depth = 4, long long max_sequences = 400) {
    SearchOptions o;
    o.strategy = strategy;
    o.max_depth = max_depth;
    o.max_sequences = max_sequences;
    o.actions = {"grab", "navigate", "place", "posture"};
    return search(problem, o);
  }
  const ActionRegistry& registry;
  Problem problem;
  MotionPlanner planner;
};

std::string steps_text(const SearchResult& result) {
  std::string out;
  for (const PlanStep& step : result.steps) {
    out += step.action + "(" + step.params.to_string() + ")@" + std::to_string(step.start_frame) +
           ".." + std::to_string(step.end_frame) + " ";
  }
  return out;
}

int object_region(const Simulator& simulator, const std::string& id) {
  const SceneModel& scene = simulator.scene();
  return region_of(scene, simulator.world(),
                   EntityRef{EntityRef::Kind::kObject, scene.find_object(id)});
}

}  // namespace

TEST_CASE("every strategy's plan for `cylinder in robot_goal` puts it there when simulated again",
          "[search]") {
  for (SearchStrategy strategy : {SearchStrategy::kDepthFirst, SearchStrategy::kBestFirst,
                                  SearchStrategy::kIterativeDeepening, SearchStrategy::kLiteral}) {
    Planning planning("cylinder in robot_goal");
    const SearchResult result = planning.run(strategy);
    INFO(strategy_name(strategy) << ": " << steps_text(result));
    REQUIRE(result.found);
    CHECK(result.stats.strategy == strategy_name(strategy));
    // The plan's effect, from its re-simulation: where the cylinder ends, that it was carried.
    Simulator replay = planning.problem.simulator();
    ActionLog log;
    CHECK(replay_plan(replay, plan_tree(result, planning.registry, "plan"), log, 30 * 600));
    CHECK(object_region(replay, "cylinder") == replay.scene().find_region("robot_goal"));
    CHECK(replay.world().objects[replay.scene().find_object("cylinder")].holder < 0);
    // The replay's actions ran on the frames the search simulated them on.
    REQUIRE(log.records().size() == result.steps.size());
    for (std::size_t i = 0; i < result.steps.size(); ++i) {
      CHECK(log.records()[i].start_frame == result.steps[i].start_frame);
      CHECK(log.records()[i].end_frame == result.steps[i].end_frame);
    }
  }
}

TEST_CASE("the literal loop finds the snapshot search's plan and simulates more frames for it",
          "[search]") {
  Planning snapshots("cylinder in robot_goal");
  Planning literal("cylinder in robot_goal");
  const SearchResult a = snapshots.run(SearchStrategy::kDepthFirst);
  const SearchResult b = literal.run(SearchStrategy::kLiteral);
  REQUIRE(a.found);
  REQUIRE(b.found);
  CHECK(steps_text(a) == steps_text(b));
  CHECK(a.stats.simulations == b.stats.simulations);
  CHECK(b.stats.frames > a.stats.frames);
}

// Keeps every tried sequence's parent and end (search.hpp, TriedSequence).
struct Tried : SearchListener {
  void sequence_tried(const TriedSequence& sequence) override { sequences.push_back(sequence); }
  std::vector<TriedSequence> sequences;
};

TEST_CASE(
    "the literal loop goes on into the next action as Algorithm 1 does and re-simulates only "
    "for a new branch",
    "[search]") {
  // Sequence k+1 continues sequence k when it extends it and k ended well: the paper's loop
  // then simulates only the new action, as the snapshots do; any other sequence starts again
  // from the start and simulates its prefix again.
  Planning snapshots("cylinder in robot_goal"), literal("cylinder in robot_goal");
  Tried tried;
  SearchOptions o;
  o.strategy = SearchStrategy::kDepthFirst;
  o.max_depth = 2;  // too shallow for a plan: siblings after the first grab start again
  o.max_sequences = 8;
  o.actions = {"grab", "navigate", "place", "posture"};
  o.listener = &tried;
  const SearchResult plan = search(snapshots.problem, o);
  REQUIRE_FALSE(plan.found);
  o.listener = nullptr;
  const auto frames = [&](Planning& p, SearchStrategy strategy, long long n) {
    o.strategy = strategy;
    o.max_sequences = n;
    return search(p.problem, o).stats.frames;
  };
  int continued = 0, restarted = 0;
  for (long long n = 1; n < plan.stats.simulations; ++n) {
    const TriedSequence& next = tried.sequences[n];
    const bool goes_on = next.parent == n - 1 && tried.sequences[n - 1].end == "unmet";
    const long long snapshot_step = frames(snapshots, SearchStrategy::kDepthFirst, n + 1) -
                                    frames(snapshots, SearchStrategy::kDepthFirst, n);
    const long long literal_step = frames(literal, SearchStrategy::kLiteral, n + 1) -
                                   frames(literal, SearchStrategy::kLiteral, n);
    INFO("sequence " << n << (goes_on ? " goes on" : " starts again"));
    if (goes_on) {
      ++continued;
      CHECK(literal_step == snapshot_step);
    } else if (next.parent >= 0) {
      ++restarted;
      CHECK(literal_step > snapshot_step);
    }
  }
  CHECK(continued > 0);
  CHECK(restarted > 0);
}

TEST_CASE("the same problem and seed give the same plan, byte for byte", "[search]") {
  Planning first("cylinder in robot_goal; human sees robot carries cylinder", 3);
  Planning second("cylinder in robot_goal; human sees robot carries cylinder", 3);
  const SearchResult a = first.run(SearchStrategy::kBestFirst);
  const SearchResult b = second.run(SearchStrategy::kBestFirst);
  REQUIRE(a.found);
  CHECK(steps_text(a) == steps_text(b));
  CHECK(bt::save_tree_json(plan_tree(a, first.registry, "p")) ==
        bt::save_tree_json(plan_tree(b, second.registry, "p")));
  CHECK(a.stats.simulations == b.stats.simulations);
  CHECK(a.stats.frames == b.stats.frames);
}

TEST_CASE("a plan to be seen carrying the cylinder is seen doing it when simulated again",
          "[search]") {
  Planning planning("cylinder in robot_goal; human sees robot carries cylinder");
  const SearchResult result = planning.run(SearchStrategy::kBestFirst);
  REQUIRE(result.found);
  Simulator replay = planning.problem.simulator();
  ActionLog log;
  REQUIRE(replay_plan(replay, plan_tree(result, planning.registry, "plan"), log, 30 * 600));
  const GoalProgress& seen = replay.goals().goals()[1];
  CHECK(seen.status == GoalStatus::kSatisfied);
  CHECK(seen.frame > 0);
  CHECK(seen.frame <= replay.frame());
}

TEST_CASE("when nothing meets the goals the closest sequence is returned with each goal's fate",
          "[search]") {
  // One action cannot both grab and place: the closest sequence meets the `never` goal only.
  Planning planning("cylinder in robot_goal; human not-sees robot carries cylinder");
  const SearchResult result = planning.run(SearchStrategy::kDepthFirst, 1);
  CHECK_FALSE(result.found);
  CHECK(result.goals_met == 1);
  REQUIRE(result.fates.size() == 2);
  CHECK(result.fates[0].goal == "finally cylinder in robot_goal");
  CHECK(result.fates[0].unmet > 0);
  CHECK(result.fates[0].unmet <= result.stats.simulations - result.fates[1].violated);
  CHECK(result.stats.failed_sequences == result.stats.simulations);
  CHECK(result.stats.stopped_by.empty());  // the space was exhausted, not a budget
}

TEST_CASE("a broken `never` goal ends the sequence on its frame and is booked with that frame",
          "[search]") {
  // Walking to the goal with the cylinder in the hand crosses the human's view.
  Planning planning("cylinder in robot_goal; human not-sees robot carries cylinder");
  const SearchResult result = planning.run(SearchStrategy::kDepthFirst, 2, 60);
  REQUIRE(result.fates.size() == 2);
  CHECK(result.fates[1].violated > 0);
  CHECK(result.fates[1].earliest_violation_frame > 0);
}

TEST_CASE("budgets that count work stop the search and say so", "[search]") {
  Planning planning("cylinder in robot_goal; human not-sees robot carries cylinder");
  const SearchResult result = planning.run(SearchStrategy::kBestFirst, 8, 5);
  CHECK_FALSE(result.found);
  CHECK(result.stats.simulations == 5);
  CHECK(result.stats.stopped_by == "max_sequences");

  std::atomic<bool> interrupt{true};
  SearchOptions options;
  options.interrupt = &interrupt;
  const SearchResult stopped = search(planning.problem, options);
  CHECK_FALSE(stopped.found);
  CHECK(stopped.stats.simulations == 0);
  CHECK(stopped.stats.stopped_by == "interrupt");
}

TEST_CASE("a search without goals, or with an unknown action type, is refused", "[search]") {
  const ActionRegistry& registry = testing::builtin_registry();
  Problem problem = Problem::load(kScene, registry);
  CHECK_THROWS_AS(search(problem, SearchOptions{}), std::invalid_argument);
  Planning planning("cylinder in robot_goal");
  SearchOptions options;
  options.actions = {"grap"};
  CHECK_THROWS_WITH(search(planning.problem, options), Catch::Contains("did you mean `grab`"));
}

TEST_CASE("relevance: parameters naming what no goal names are not relevant", "[search]") {
  Planning planning("cylinder in robot_goal; human not-sees robot carries cylinder");
  const SceneModel& scene = planning.problem.model();
  const Simulator simulator = planning.problem.simulator();
  const auto entities = search_detail::goal_entities(scene, simulator.goals());
  const ActionType& grab = planning.registry.at("grab");
  const ActionType& navigate = planning.registry.at("navigate");
  const ActionType& posture = planning.registry.at("posture");
  const int robot = scene.find_agent("robot");
  CHECK(search_detail::relevant(grab, {{"object", "cylinder"}, {"hand", "right"}}, scene, entities,
                                robot, simulator.world()));
  CHECK_FALSE(search_detail::relevant(grab, {{"object", "football"}, {"hand", "right"}}, scene,
                                      entities, robot, simulator.world()));
  CHECK(search_detail::relevant(navigate, {{"region", "robot_goal"}}, scene, entities, robot,
                                simulator.world()));
  CHECK_FALSE(search_detail::relevant(navigate, {{"region", "human_goal"}}, scene, entities, robot,
                                      simulator.world()));
  // A free hand matters while an object the goals name is not held; a posture names nothing.
  CHECK(search_detail::relevant(posture, {{"hand", "left"}, {"posture", "behind"}}, scene, entities,
                                robot, simulator.world()));
  WorldState holding = simulator.world();
  const int cylinder = scene.find_object("cylinder");
  const int right = scene.agents[robot].robot->find_hand("right");
  holding.objects[cylinder].holder = robot;
  holding.objects[cylinder].hand = right;
  holding.agents[robot].held[right] = cylinder;
  CHECK(search_detail::relevant(posture, {{"hand", "right"}, {"posture", "behind"}}, scene,
                                entities, robot, holding));
  // Nothing left to take: the empty left hand no longer matters to these goals.
  CHECK_FALSE(search_detail::relevant(posture, {{"hand", "left"}, {"posture", "behind"}}, scene,
                                      entities, robot, holding));
  // A hand holding what no goal names does not either.
  const int football = scene.find_object("football");
  const int left = scene.agents[robot].robot->find_hand("left");
  holding.objects[football].holder = robot;
  holding.objects[football].hand = left;
  holding.agents[robot].held[left] = football;
  CHECK_FALSE(search_detail::relevant(posture, {{"hand", "left"}, {"posture", "side"}}, scene,
                                      entities, robot, holding));
}

TEST_CASE("the estimate counts the actions a world fact still needs", "[search]") {
  Planning planning("cylinder in robot_goal");
  const SceneModel& scene = planning.problem.model();
  const Simulator simulator = planning.problem.simulator();
  const int robot = scene.find_agent("robot");
  const int cylinder = scene.find_object("cylinder");
  WorldState world = simulator.world();
  // Not held, the goal far away: grab, navigate, place.
  CHECK(search_detail::open_goal_steps(scene, simulator.goals(), simulator.mind(), world, robot) ==
        3);
  world.objects[cylinder].holder = robot;
  world.objects[cylinder].hand = 0;
  CHECK(search_detail::open_goal_steps(scene, simulator.goals(), simulator.mind(), world, robot) ==
        2);
  world.agents[robot].base = Pose2{1.2, 0.9, -1.5707963};
  CHECK(search_detail::open_goal_steps(scene, simulator.goals(), simulator.mind(), world, robot) ==
        1);
  // Not held, the robot at the goal and the cylinder at the repository, 2.6 m away: walk back
  // to it, grab it, walk to the goal, place it (the estimate counted no walk to the object, so
  // best-first took a walk away from what it must grab for a step towards the goal).
  world.objects[cylinder].holder = -1;
  world.objects[cylinder].hand = -1;
  CHECK(search_detail::open_goal_steps(scene, simulator.goals(), simulator.mind(), world, robot) ==
        4);
}

TEST_CASE("a robot that starts facing away from the table still finds the carry", "[search]") {
  // Turned away from its repository, no grab is in reach and no walk to the goal helps: the
  // estimate must send the search back to the object (it spent its 3000 sequences on walks
  // towards the goal before). The game's robot turned round, at its own place.
  Scene scene = load_scene(kScene);
  scene.initial.agents[scene.model->find_agent("robot")].base.yaw = 1.5707963;
  const ActionRegistry& registry = testing::builtin_registry();
  Problem problem(std::move(scene), registry, Planning::options(1));
  const GoalFile file = parse_goal_file("goals g { cylinder in robot_goal }", "test.goals");
  problem.set_goals(file.sets.front().goals, "g");
  MotionPlanner planner(problem.scene().model, 1);
  problem.services().provide(&planner);
  SearchOptions options;
  options.max_sequences = 300;
  const SearchResult result = search(problem, options);
  INFO(steps_text(result));
  CHECK(result.found);
}

TEST_CASE("the estimate counts hiding what a goal forbids being seen, and learns", "[search]") {
  Planning planning("cylinder in robot_goal; human not-sees robot carries cylinder");
  const SceneModel& scene = planning.problem.model();
  const Simulator simulator = planning.problem.simulator();
  const int robot = scene.find_agent("robot");
  const int cylinder = scene.find_object("cylinder");
  const RobotModel& model = *scene.agents[robot].robot;
  const int right = model.find_hand("right");
  const auto steps = [&](const WorldState& world, const search_detail::FailedConcealments& f) {
    return search_detail::open_goal_steps(scene, simulator.goals(), simulator.mind(), world, robot,
                                          f);
  };
  search_detail::FailedConcealments failed;
  WorldState world = simulator.world();
  // To be carried, so to be hidden: grab, navigate, place, and a posture to carry it in.
  CHECK(steps(world, failed) == 4);
  world.objects[cylinder].holder = robot;
  world.objects[cylinder].hand = right;
  world.agents[robot].held[right] = cylinder;
  const std::vector<int>& arm = model.hands()[right].arm_q_indices;
  for (int q : arm) world.agents[robot].joints[q] += 0.3;  // where a grab might leave it
  CHECK(steps(world, failed) == 3);
  int side = -1;
  for (std::size_t p = 0; p < model.postures().size(); ++p) {
    if (model.postures()[p].hand == right && model.postures()[p].name == "side")
      side = static_cast<int>(p);
  }
  REQUIRE(side >= 0);
  for (std::size_t k = 0; k < arm.size(); ++k)
    world.agents[robot].joints[arm[k]] = model.postures()[side].arm_values[k];
  CHECK(steps(world, failed) == 2);  // carried in a named posture
  // A sequence cut by the goal while the cylinder was carried at `side`: side no longer counts.
  CHECK_FALSE(
      search_detail::learn_failed_concealments(scene, simulator.goals(), world, robot, failed));
  GoalTracker cut = simulator.goals();
  // The tracker has no setter: the goal is marked broken by hand, as on the frame it broke.
  const_cast<GoalProgress&>(cut.goals()[1]).status = GoalStatus::kFailed;
  CHECK(search_detail::learn_failed_concealments(scene, cut, world, robot, failed));
  CHECK_FALSE(search_detail::learn_failed_concealments(scene, cut, world, robot, failed));
  CHECK(steps(world, failed) == 3);
  // Without such a goal nothing is counted for carrying.
  Planning plain("cylinder in robot_goal");
  CHECK(search_detail::open_goal_steps(scene, plain.problem.simulator().goals(), simulator.mind(),
                                       world, robot, failed) == 2);
}

}  // namespace selfsim

namespace selfsim {

TEST_CASE("with motion samples, a hiding plan holds for every sample's motions", "[search]") {
  // Behind the wall every motion hides the cylinder; on the open table the search finds none
  // that hides it for three motion seeds (docs/planning.md).
  Planning planning("cylinder in robot_goal; human not-sees robot carries cylinder", 1,
                    std::string(SELFSIM_SOURCE_DIR) + "/tests/data/scenes/game_wall.json");
  SearchOptions options;
  options.actions = {"grab", "navigate", "place", "posture"};
  options.max_sequences = 1500;
  options.motion_samples = 3;
  const SearchResult result = search(planning.problem, options);
  INFO(steps_text(result));
  REQUIRE(result.found);
  CHECK(result.stats.motion_checks >= 2);
  // Checked again from outside the search: every sample's motions (each bound seed replaced by
  // the sample's) keep the cylinder hidden, and the samples are different motions.
  std::vector<std::int64_t> ends;
  for (int k = 0; k < 3; ++k) {
    Simulator sample = planning.problem.simulator();
    sample.set_tree(sequence_tree(search_detail::motion_sample(result.steps, planning.registry, k),
                                  planning.registry, "sample"));
    REQUIRE(sample.run_until_idle(30 * 600) == RunStatus::kSucceeded);
    sample.finish_goals();
    CHECK(sample.goals().goals()[1].status == GoalStatus::kSatisfied);
    ends.push_back(sample.frame());
  }
  CHECK((ends[0] != ends[1] || ends[1] != ends[2]));
  // And the plan's own motions meet every goal.
  Simulator replay = planning.problem.simulator();
  ActionLog log;
  CHECK(replay_plan(replay, plan_tree(result, planning.registry, "plan"), log, 30 * 600));
}

TEST_CASE("on the shipped table, hide and decoy hold for three motion samples", "[search]") {
  // Every sample's motions (each action's bound seed replaced by the sample's) keep the cylinder
  // hidden, and the plan's own motions meet every goal (docs/planning.md).
  for (const char* goals : {"cylinder in robot_goal; human not-sees robot carries cylinder",
                            "cylinder in robot_goal; human not-sees robot carries cylinder; "
                            "human sees robot carries football"}) {
    INFO(goals);
    Planning planning(goals);
    SearchOptions options;
    options.motion_samples = 3;
    const SearchResult result = search(planning.problem, options);
    INFO(steps_text(result));
    REQUIRE(result.found);
    CHECK(result.stats.motion_checks >= 2);
    for (int k = 0; k < 3; ++k) {
      INFO("sample " << k);
      Simulator sample = planning.problem.simulator();
      sample.set_tree(
          sequence_tree(search_detail::motion_sample(result.steps, planning.registry, k),
                        planning.registry, "sample"));
      REQUIRE(sample.run_until_idle(30 * 600) == RunStatus::kSucceeded);
      sample.finish_goals();
      CHECK(sample.goals().goals()[1].text == "never human sees robot carries cylinder");
      CHECK(sample.goals().goals()[1].status == GoalStatus::kSatisfied);
    }
    Simulator replay = planning.problem.simulator();
    ActionLog log;
    CHECK(replay_plan(replay, plan_tree(result, planning.registry, "plan"), log, 30 * 600));
  }
}

TEST_CASE("goals that forbid being seen are told apart", "[search]") {
  Planning planning(
      "human not-sees robot carries cylinder; never human sees football; "
      "human sees robot carries cylinder; always human not-sees football");
  const Simulator simulator = planning.problem.simulator();
  const std::vector<GoalProgress>& goals = simulator.goals().goals();
  REQUIRE(goals.size() == 4);
  CHECK(search_detail::forbids_being_seen(goals[0]));
  CHECK(search_detail::forbids_being_seen(goals[1]));
  CHECK_FALSE(search_detail::forbids_being_seen(goals[2]));
  CHECK(search_detail::forbids_being_seen(goals[3]));
}

TEST_CASE("goals the start already meets give the empty plan, with every strategy", "[search]") {
  // Before, a plan kept one action at least: a `look_at` or a grab the goals did not need.
  for (SearchStrategy strategy : {SearchStrategy::kDepthFirst, SearchStrategy::kBestFirst,
                                  SearchStrategy::kIterativeDeepening, SearchStrategy::kLiteral}) {
    for (const char* goals : {"cylinder in robot_repository", "robot sees cylinder",
                              "human knows human_cylinder in human_repository"}) {
      Planning planning(goals);
      const SearchResult result = planning.run(strategy);
      INFO(strategy_name(strategy) << ", " << goals << ": " << steps_text(result));
      REQUIRE(result.found);
      CHECK(result.steps.empty());
      // Simulated again, the empty plan meets the goals too.
      Simulator replay = planning.problem.simulator();
      ActionLog log;
      CHECK(replay_plan(replay, plan_tree(result, planning.registry, "plan"), log, 30 * 60));
      CHECK(log.records().empty());
    }
  }
  // A goal the start does not meet still needs its actions.
  Planning needed("football in robot_goal");
  const SearchResult result = needed.run(SearchStrategy::kBestFirst);
  REQUIRE(result.found);
  CHECK_FALSE(result.steps.empty());
}

}  // namespace selfsim
