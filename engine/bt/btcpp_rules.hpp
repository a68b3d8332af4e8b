// What BehaviorTree.CPP 4.x accepts in names: node types, tree ids and port names
// (docs/behaviour-trees.md, "What BehaviorTree.CPP 4.x accepts").
#pragma once

#include <string>
#include <vector>

namespace selfsim::bt {

/// The node types every BehaviorTree.CPP 4.10 factory registers (src/bt_factory.cpp), which a
/// tree id or an action may not be called.
const std::vector<std::string>& btcpp_builtin_nodes();

/// True for an attribute BehaviorTree.CPP reserves: `name`, `ID`, `_autoremap` and the pre-
/// and post-condition scripts (`_skipIf`, `_onSuccess`, ...).
bool btcpp_reserved_attribute(const std::string& name);

/// Why BehaviorTree.CPP refuses `name` as a node type or tree id, or "": empty, `Root`/`root`,
/// or a forbidden character (space, control characters, `<>&"'/\:*?|.`).
std::string btcpp_model_name_problem(const std::string& name);

/// Why BehaviorTree.CPP refuses `name` as a port name, or "": empty, not starting with a
/// letter, a forbidden character, or a reserved attribute.
std::string btcpp_port_name_problem(const std::string& name);

/// The seconds of selfsim's `wait` for BehaviorTree.CPP's `<Sleep msec="MSEC"/>`, exact as
/// text (`1500` -> `1.5`, `20` -> `0.02`), or "" with `problem` set when MSEC is not whole
/// milliseconds from 0 to 4294967295 (Sleep's port is an `unsigned`).
std::string sleep_seconds(const std::string& msec, std::string* problem);

}  // namespace selfsim::bt
