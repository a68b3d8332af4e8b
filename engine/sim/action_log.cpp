// The action log: a listener that writes each action's start and end.
#include "engine/sim/action_log.hpp"

#include "engine/sim/simulator.hpp"

namespace selfsim {

const char* outcome_name(ActionRecord::Outcome outcome) {
  switch (outcome) {
    case ActionRecord::Outcome::kRunning:
      return "running";
    case ActionRecord::Outcome::kSuccess:
      return "success";
    case ActionRecord::Outcome::kFailure:
      return "failure";
    case ActionRecord::Outcome::kHalted:
      return "halted";
  }
  return "?";
}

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
  close(simulator, node,
        result.status == ActionStatus::kSuccess ? ActionRecord::Outcome::kSuccess
                                                : ActionRecord::Outcome::kFailure,
        result.reason);
}

void ActionLog::action_halted(const Simulator& simulator, const bt::ActionNode& node) {
  close(simulator, node, ActionRecord::Outcome::kHalted, "halted");
}

void ActionLog::close(const Simulator& simulator, const bt::ActionNode& node,
                      ActionRecord::Outcome outcome, const std::string& reason) {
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
