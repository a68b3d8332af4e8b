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
#include "engine/action.hpp"
#include "engine/bodies.hpp"
#include "engine/bt.hpp"
#include "engine/bt_io.hpp"
#include "engine/bt_json.hpp"
#include "engine/bt_xml.hpp"
#include "engine/geometry.hpp"
#include "engine/goal_eval.hpp"
#include "engine/mind.hpp"
#include "engine/observer.hpp"
#include "engine/perception.hpp"
#include "engine/robot_model.hpp"
#include "engine/scene.hpp"
#include "engine/sight.hpp"
#include "engine/simulator.hpp"
#include "engine/world.hpp"

// planners: motion planning (OMPL and FCL stay behind these headers).
#include "planners/collision.hpp"
#include "planners/motion.hpp"
#include "planners/trajectory.hpp"

// actions: the built-in action types and their registration.
#include "actions/builtins.hpp"
