// The Action interface and registry: registration, lookup, typed ports, expectations.
#include <catch2/catch.hpp>

#include "dsl/diagnostics.hpp"
#include "engine/action/action.hpp"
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
  REQUIRE(params.text("missing").error() == "missing parameter 'missing'");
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
          "missing parameter 'hand' (hand: the hand to take it with)");
  REQUIRE(check_params(ports, {{"object", "cube"}, {"hand", "left"}}, scene.get(), 0) ==
          "parameter 'object': no object `cube`");
  // Without a scene only the syntax is checked.
  REQUIRE(check_params(ports, {{"object", "cube"}, {"hand", "left"}}, nullptr, -1) == "");
  REQUIRE(check_port_value(port("t", PortType::kSeconds, ""), "-1", nullptr, -1) ==
          "expected seconds (a number from 0 to 1000000), got '-1'");
  // Finite but huge values would overflow frame counts downstream (wait 1e300 s).
  REQUIRE(check_port_value(port("t", PortType::kSeconds, ""), "1e300", nullptr, -1) ==
          "expected seconds (a number from 0 to 1000000), got '1e300'");
  REQUIRE(check_port_value(port("a", PortType::kAngle, ""), "-2e6", nullptr, -1) ==
          "expected a number from -1000000 to 1000000, got '-2e6'");
  REQUIRE(check_port_value(port("p", PortType::kPose, ""), "1 2 1e9", nullptr, -1) ==
          "expected a pose 'X Y YAW_DEG' (numbers within 1000000), got '1 2 1e9'");
  REQUIRE(check_port_value(port("t", PortType::kSeconds, ""), "1000000", nullptr, -1).empty());
}

TEST_CASE("valid parameters list each free object for each free hand, lazily", "[action]") {
  const auto scene = selfsim::testing::toy_scene();
  WorldState world = selfsim::testing::toy_world();
  ActionContext context;
  context.scene = scene;
  context.agent = 0;
  context.world = &world;
  ToyGrab grab;
  REQUIRE(all_valid_parameters(grab, context).size() == 4);
  REQUIRE(all_valid_parameters(grab, context, 1).size() == 1);  // the visitor stopped it
  apply_expectation(Expectation::held(0, 0, 0), world);
  const std::vector<ActionParams> left = all_valid_parameters(grab, context);
  REQUIRE(left == std::vector<ActionParams>{{{"object", "football"}, {"hand", "right"}}});
  apply_expectation(Expectation::held(1, 0, 1), world);
  REQUIRE(grab.applicable(context).reason == "both hands are full");
  REQUIRE(all_valid_parameters(grab, context).empty());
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
  REQUIRE(action.start(context, {{"frames", "3"}}).status == ActionStatus::kRunning);
  REQUIRE(action.tick(context).status == ActionStatus::kRunning);
  std::unique_ptr<Action> copy = action.clone();
  REQUIRE(copy->tick(context).status == ActionStatus::kRunning);
  REQUIRE(copy->tick(context).status == ActionStatus::kSuccess);
  // The original is independent of the copy.
  REQUIRE(action.tick(context).status == ActionStatus::kRunning);
}
