// The public API of selfsim in one header: the languages, the engine, the planners, the actions.
#pragma once

// dsl: the goal and event languages.
#include "dsl/ast.hpp"
#include "dsl/diagnostics.hpp"
#include "dsl/events.hpp"
#include "dsl/lexer.hpp"
#include "dsl/names.hpp"
#include "dsl/parser.hpp"
#include "dsl/printer.hpp"

// engine: scenes, bodies, perception, minds, goals, behaviour trees, the simulator.
#include "engine/action/action.hpp"
#include "engine/action/plugin.hpp"
#include "engine/action/registry.hpp"
#include "engine/bt/tree.hpp"
#include "engine/bt/tree_io.hpp"
#include "engine/bt/tree_json.hpp"
#include "engine/bt/tree_xml.hpp"
#include "engine/goals/compile.hpp"
#include "engine/goals/evaluate.hpp"
#include "engine/goals/tracker.hpp"
#include "engine/mind/mind.hpp"
#include "engine/model/bodies.hpp"
#include "engine/model/geometry.hpp"
#include "engine/model/robot_model.hpp"
#include "engine/model/scene.hpp"
#include "engine/model/world.hpp"
#include "engine/replay/replay.hpp"
#include "engine/replay/walks.hpp"
#include "engine/sight/perception.hpp"
#include "engine/sight/sight.hpp"
#include "engine/sim/simulator.hpp"

// planners: motion planning (OMPL and FCL stay behind these headers).
#include "planners/collision.hpp"
#include "planners/motion.hpp"
#include "planners/trajectory.hpp"
#include "planners/walks.hpp"

// actions: the built-in action types and their registration.
#include "actions/builtins.hpp"
