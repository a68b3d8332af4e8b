// The Action interface and registry: registration, lookup, typed ports, expectations.
#include <catch2/catch.hpp>

#include "dsl/diagnostics.hpp"
#include "engine/action/action.hpp"
#include "engine/action/registry.hpp"
#include "engine/action/services.hpp"
#include "tests/engine/bt/test_bt_fixtures.hpp"

using namespace selfsim;
using selfsim::testing::ToyGrab;

TEST_CASE("a user action is registered by one line and made by name", "[action]") {
  ActionRegistry registry;
  registry.add<ToyGrab>("grab");
  REQUIRE(registry.names() == std::vector<std::string>{"grab"});
  REQUIRE(registry.at("grab").ports.size() == 2);
  REQUIRE(registry.create("grab") != nullptr);
}

namespace {
// An action that needs a constructor argument, as a planner-using one does.
class NeedsArgument : public ToyGrab {
 public:
  explicit NeedsArgument(int frames) : frames_(frames) {}
  std::unique_ptr<Action> clone() const override { return std::make_unique<NeedsArgument>(*this); }
  int frames_;
};
}  // namespace

TEST_CASE("an action with constructor arguments is registered with a factory", "[action]") {
  ActionRegistry registry;
  registry.add<NeedsArgument>("slow_grab", [] { return std::make_unique<NeedsArgument>(7); });
  const std::unique_ptr<Action> made = registry.create("slow_grab");
  REQUIRE(dynamic_cast<NeedsArgument&>(*made).frames_ == 7);
}

TEST_CASE("an unknown action name is an input error with a suggestion", "[action]") {
  const ActionRegistry registry = selfsim::testing::toy_registry();
  REQUIRE(registry.find("grap") == nullptr);
  REQUIRE_THROWS_WITH(registry.at("grap"),
                      Catch::EndsWith("unknown action `grap` (known actions: grab, scripted); "
                                      "did you mean `grab`?"));
  REQUIRE_THROWS_AS(registry.create("grap"), InputError);
}

TEST_CASE("registering a name twice is refused", "[action]") {
  ActionRegistry registry;
  registry.add<ToyGrab>("grab");
  REQUIRE_THROWS_AS(registry.add<ToyGrab>("grab"), std::invalid_argument);
}

TEST_CASE("typed parameters resolve names against the scene with suggestions", "[action]") {
  const auto scene = selfsim::testing::toy_scene();
  const ActionParams params{{"object", "footbal"},
                            {"hand", "right"},
                            {"wait", "2.5"},
                            {"goal", "1 2 90"},
                            {"who", "human"}};
  REQUIRE(params.object("object", *scene).error() ==
          "no object `footbal`; did you mean `football`?");
  REQUIRE(params.hand("hand", *scene, 0).value() == 1);
  REQUIRE(params.agent("who", *scene).value() == 0);
  REQUIRE(params.number("wait").value() == 2.5);
  REQUIRE(params.pose("goal").value().y == 2.0);
  REQUIRE(params.pose("goal").value().yaw == Approx(3.14159265358979 / 2));
  REQUIRE(params.text("missing").error() == "missing parameter `missing`");
  REQUIRE_FALSE(params.number("object").ok());
}

TEST_CASE("parameter sets are checked against declared ports", "[action]") {
  const auto scene = selfsim::testing::toy_scene();
  const PortList ports = ToyGrab::ports();
  std::string key;
  REQUIRE(check_params(ports, {{"object", "cylinder"}, {"hand", "left"}}, scene.get(), 0) == "");
  REQUIRE(check_params(ports, {{"objet", "cylinder"}, {"hand", "left"}}, scene.get(), 0, &key) ==
          "unknown parameter `objet` (this action takes: object, hand); did you mean `object`?");
  REQUIRE(key == "objet");
  REQUIRE(check_params(ports, {{"object", "cylinder"}}, scene.get(), 0) ==
          "missing parameter `hand` (hand: the hand to take it with)");
  REQUIRE(check_params(ports, {{"object", "cube"}, {"hand", "left"}}, scene.get(), 0) ==
          "parameter `object`: no object `cube`");
  // Without a scene only the syntax is checked.
  REQUIRE(check_params(ports, {{"object", "cube"}, {"hand", "left"}}, nullptr, -1) == "");
  REQUIRE(check_port_value(port("t", PortType::kSeconds, ""), "-1", nullptr, -1) ==
          "expected seconds (a number from 0 to 1000000), got `-1`");
  // Finite but huge values would overflow frame counts downstream (wait 1e300 s).
  REQUIRE(check_port_value(port("t", PortType::kSeconds, ""), "1e300", nullptr, -1) ==
          "expected seconds (a number from 0 to 1000000), got `1e300`");
  REQUIRE(check_port_value(port("a", PortType::kAngle, ""), "-2e6", nullptr, -1) ==
          "expected a number from -1000000 to 1000000, got `-2e6`");
  REQUIRE(check_port_value(port("p", PortType::kPose, ""), "1 2 1e9", nullptr, -1) ==
          "expected a pose `X Y YAW_DEG` (numbers within 1000000), got `1 2 1e9`");
  REQUIRE(check_port_value(port("t", PortType::kSeconds, ""), "1000000", nullptr, -1).empty());
}

TEST_CASE("valid parameters list each free object for each free hand, lazily", "[action]") {
  const auto scene = selfsim::testing::toy_scene();
  WorldState world = selfsim::testing::toy_world();
  ActionQuery query;
  query.scene = scene;
  query.agent = 0;
  query.world = &world;
  ToyGrab grab;
  REQUIRE(all_valid_parameters(grab, query).size() == 4);
  REQUIRE(all_valid_parameters(grab, query, 1).size() == 1);  // the visitor stopped it
  apply_expectation(Expectation::held(0, 0, 0), world);
  const std::vector<ActionParams> left = all_valid_parameters(grab, query);
  REQUIRE(left == std::vector<ActionParams>{{{"object", "football"}, {"hand", "right"}}});
  apply_expectation(Expectation::held(1, 0, 1), world);
  REQUIRE(grab.applicable(query).reason == "both hands are full");
  REQUIRE(all_valid_parameters(grab, query).empty());
}

TEST_CASE("expectations move objects between hands and places", "[action]") {
  WorldState world = selfsim::testing::toy_world();
  apply_expectation(Expectation::held(1, 0, 1), world);
  REQUIRE(world.objects[1].holder == 0);
  REQUIRE(world.objects[1].hand == 1);
  REQUIRE(world.agents[0].held == std::vector<int>{-1, 1});
  // Taking it into the other hand releases the first.
  apply_expectation(Expectation::held(1, 0, 0), world);
  REQUIRE(world.agents[0].held == std::vector<int>{1, -1});
  Pose rest = Pose::Identity();
  rest.translation() = Vec3(2, 0, 0.8);
  apply_expectation(Expectation::placed(1, 0, rest), world);
  REQUIRE(world.objects[1].holder == -1);
  REQUIRE(world.agents[0].held == std::vector<int>{-1, -1});
  REQUIRE(world.objects[1].pose.translation().x() == 2.0);
  const auto scene = selfsim::testing::toy_scene();
  REQUIRE(describe(Expectation::held(0, 0, 1), *scene) == "cylinder held in human's right hand");
  REQUIRE(describe(Expectation::placed(0, 0, rest), *scene) == "cylinder placed in robot_goal");
}

TEST_CASE("a cloned running action keeps its progress", "[action]") {
  const auto scene = selfsim::testing::toy_scene();
  WorldState world = selfsim::testing::toy_world();
  ActionContext context;
  context.scene = scene;
  context.agent = 0;
  context.world = &world;
  selfsim::testing::ScriptedAction action;
  REQUIRE(action.start(context, {{"frames", "3"}}).status == Status::kRunning);
  REQUIRE(action.tick(context).status == Status::kRunning);
  std::unique_ptr<Action> copy = action.clone();
  REQUIRE(copy->tick(context).status == Status::kRunning);
  REQUIRE(copy->tick(context).status == Status::kSuccess);
  // The original is independent of the copy.
  REQUIRE(action.tick(context).status == Status::kRunning);
}

namespace {
// Two unrelated services, as a planner and a user's own helper would be.
struct Counter {
  int count = 0;
};
struct Clock {
  double now = 0;
};
}  // namespace

TEST_CASE("services are found by type, withdrawn by null, and copied as pointers", "[action]") {
  Counter counter;
  Clock clock;
  ActionServices services;
  REQUIRE(services.find<Counter>() == nullptr);
  services.provide(&counter);
  services.provide(&clock);
  REQUIRE(services.find<Counter>() == &counter);
  REQUIRE(services.find<Clock>() == &clock);
  // A copy points at the same service: what one branch writes through it, the other sees, so a
  // search hands each branch its own set rather than copying a service inside a value.
  const ActionServices copy = services;
  copy.find<Counter>()->count = 3;
  REQUIRE(counter.count == 3);
  Counter other;
  services.provide(&other);
  REQUIRE(services.find<Counter>() == &other);
  REQUIRE(copy.find<Counter>() == &counter);
  services.provide<Counter>(nullptr);
  REQUIRE(services.find<Counter>() == nullptr);
  REQUIRE(services.find<Clock>() == &clock);
}

TEST_CASE("an acting context offers the same state read-only to the query side", "[action]") {
  const auto scene = selfsim::testing::toy_scene();
  WorldState world = selfsim::testing::toy_world();
  world.frame = 45;
  Counter counter;
  ActionServices services;
  services.provide(&counter);
  const ActionContext context{scene, 0, &world, 1.0 / 30, 9, &services};
  const ActionQuery query = context.query();
  REQUIRE(query.world == &world);
  REQUIRE(query.agent == 0);
  REQUIRE(query.time() == Approx(1.5));
  REQUIRE(query.service<Counter>() == &counter);
  REQUIRE(query.service<Clock>() == nullptr);
  REQUIRE(ActionQuery{}.service<Counter>() == nullptr);  // no services at all
  static_assert(std::is_same_v<decltype(query.world), const WorldState*>,
                "the query side cannot write the world");
}
