// The action log: a listener that writes each action's start and end.
#include "engine/sim/action_log.hpp"

#include "engine/sim/simulator.hpp"

namespace selfsim {

void ActionLog::action_started(const Simulator& simulator, const bt::ActionNode& node) {
  ActionRecord record;
  record.action = node.action();
  record.params = node.params();
  record.start_frame = simulator.frame();
  record.start_s = simulator.time();
  records_.push_back(std::move(record));
}

void ActionLog::action_ended(const Simulator& simulator, const bt::ActionNode& node,
                             const ActionResult& result) {
  close(simulator, node, result.status == Status::kSuccess ? Status::kSuccess : Status::kFailure,
        result.reason);
}

void ActionLog::action_halted(const Simulator& simulator, const bt::ActionNode& node) {
  close(simulator, node, Status::kHalted, "halted");
}

void ActionLog::close(const Simulator& simulator, const bt::ActionNode& node, Status outcome,
                      const std::string& reason) {
  // The latest open record of this action with these parameters is the one that ended.
  for (auto record = records_.rbegin(); record != records_.rend(); ++record) {
    if (record->end_frame >= 0 || record->action != node.action() ||
        record->params != node.params()) {
      continue;
    }
    record->end_frame = simulator.frame();
    record->end_s = simulator.time();
    record->outcome = outcome;
    record->reason = reason;
    return;
  }
}

}  // namespace selfsim
