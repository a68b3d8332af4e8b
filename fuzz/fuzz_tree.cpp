// libFuzzer target: any bytes given to the behaviour-tree readers (JSON, or BehaviorTree.CPP v4
// XML when the text starts with '<') give a tree or an InputError; a tree that loads saves to
// JSON that loads back to the same JSON, and to XML that loads back to it too (round trips);
// then the tree runs in the competitive game's hypothetical robot for a few frames (its
// conditions evaluated on the minds, its actions ticked). Actions are described with the
// built-ins' names and ports, names checked against the game as `selfsim simulate` checks
// them, and run as scripted stand-ins (no motion planning: thousands of inputs a second).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "dsl/parser.hpp"
#include "engine/action/action.hpp"
#include "engine/bt/tree_flow.hpp"
#include "engine/bt/tree_io.hpp"
#include "engine/bt/tree_json.hpp"
#include "engine/bt/tree_xml.hpp"
#include "engine/goals/compile.hpp"
#include "engine/goals/evaluate.hpp"
#include "engine/goals/tracker.hpp"
#include "engine/model/scene.hpp"
#include "engine/sim/simulator.hpp"
#include "tests/engine/bt/test_bt_fixtures.hpp"

namespace {

using namespace selfsim;

struct Setup {
  Scene scene = load_scene(SELFSIM_SOURCE_DIR "/examples/competitive_game/scene.json");
  ActionRegistry registry;
  bt::TreeReadOptions options;
  Simulator start = Simulator::from_scene(scene);

  Setup() {
    const auto add = [&](const std::string& name, PortList ports) {
      registry.add_type(ActionType{name, std::move(ports),
                                   [] { return std::make_unique<testing::ScriptedAction>(); }});
    };
    add("grab", {port("object", PortType::kObject, ""), port("hand", PortType::kHand, "")});
    add("place", {port("object", PortType::kObject, ""), port("region", PortType::kRegion, "")});
    add("navigate", {optional_port("region", PortType::kRegion, ""),
                     optional_port("pose", PortType::kPose, "")});
    add("turn", {optional_port("heading", PortType::kAngle, ""),
                 optional_port("agent", PortType::kAgent, "")});
    add("posture", {port("hand", PortType::kHand, ""), port("posture", PortType::kPosture, "")});
    add("look_at", {port("target", PortType::kTarget, "")});
    add("point_at",
        {port("object", PortType::kObject, ""), optional_port("hand", PortType::kHand, "")});
    add("wait", {port("seconds", PortType::kSeconds, "")});
    add("note", {optional_port("count", PortType::kNumber, ""),
                 optional_port("text", PortType::kText, "")});
    registry.add<testing::ScriptedAction>("scripted");  // used by the test trees
    options.registry = &registry;
    options.scene = scene.model.get();
    options.agent = 0;
    const SceneModel* model = scene.model.get();
    options.check_clause = [model](const std::string& clause) -> std::string {
      try {
        compile_clause(*parse_clause(clause, SourcePlace{"condition", 1, 1, ""}), *model, 0);
        return "";
      } catch (const InputError& error) {
        return error.diagnostic().message;
      }
    };
  }
};

// Frames each tree runs: enough for conditions, Sequences, Parallels and Retries to act.
constexpr std::int64_t kFrames = 4;

// The most child ticks one tick of `node` can make when every action fails at once: Retry
// multiplies its child's. Trees over a bound are read but not run, because one tick of nested
// Retries does every attempt inside that tick (issue 10, "work inside one tick is unbounded"):
// three levels of 1000 attempts would hang the fuzzer on a known bug. Lower the bound once a
// tick's work is bounded by the engine.
constexpr double kMaxTickWorkForever = 1e9;  // a Repeat for ever: more than any bound
double worst_tick_work(const bt::Node& node) {
  double children = 0;
  for (const auto& child : node.children()) children += worst_tick_work(*child);
  if (node.kind() == bt::NodeKind::kRetry) {
    return 1 + static_cast<const bt::Retry&>(node).attempts() * children;
  }
  if (node.kind() == bt::NodeKind::kRepeat) {
    const int cycles = static_cast<const bt::Repeat&>(node).cycles();
    return 1 + (cycles < 0 ? kMaxTickWorkForever : cycles) * children;
  }
  return 1 + children;
}
constexpr double kMaxTickWork = 20000;

[[noreturn]] void round_trip_broken(const char* what, const std::string& a, const std::string& b) {
  std::fprintf(stderr, "%s round trip changed the tree:\n%s\n---\n%s\n", what, a.c_str(),
               b.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const Setup setup;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const bool xml = !text.empty() && text[0] == '<';
  bt::Tree tree;
  try {
    tree = xml ? bt::load_tree_xml(text, "fuzz.xml", setup.options)
               : bt::load_tree_json(text, "fuzz.json", setup.options);
  } catch (const InputError&) {
    return 0;  // bad input is expected; only crashes, hangs and broken round trips are findings
  }
  const std::string json = bt::save_tree_json(tree);
  try {
    const std::string again =
        bt::save_tree_json(bt::load_tree_json(json, "saved.json", setup.options));
    if (again != json) round_trip_broken("JSON", json, again);
    // The XML writer refuses, with an input error, a tree BehaviorTree.CPP would refuse (an
    // empty one, an id that is not a node name); one it writes reads back to the same XML, and
    // to the same JSON unless an empty control node was written as AlwaysSuccess/AlwaysFailure.
    std::string xml_text;
    try {
      xml_text = bt::save_tree_xml(tree, &setup.registry);
    } catch (const InputError&) {
      xml_text.clear();
    }
    if (!xml_text.empty()) {
      const bt::Tree reread = bt::load_tree_xml(xml_text, "saved.xml", setup.options);
      const std::string xml_again = bt::save_tree_xml(reread, &setup.registry);
      if (xml_again != xml_text) round_trip_broken("XML", xml_text, xml_again);
      const std::string from_xml = bt::save_tree_json(reread);
      const bool rewritten = json.find("\"children\": []") != std::string::npos;
      if (!rewritten && from_xml != json) round_trip_broken("XML", json, from_xml);
    }
  } catch (const InputError& error) {
    std::fprintf(stderr, "a saved tree does not load back: %s\n%s\n", error.what(), json.c_str());
    std::abort();
  }
  if (tree.empty() || worst_tick_work(tree.root()) > kMaxTickWork) return 0;
  Simulator simulator = setup.start;
  try {
    simulator.set_tree(std::move(tree));
    (void)simulator.run_until_idle(kFrames);
  } catch (const InputError&) {
    // a condition naming what the robot's minds cannot hold is refused when it runs
  }
  return 0;
}
