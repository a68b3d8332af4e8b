// The action log: a listener that writes each action's start and end.
#include "engine/sim/action_log.hpp"

#include "engine/sim/simulator.hpp"

namespace selfsim {

void ActionLog::action_started(const Simulator& simulator, const bt::ActionNode& node) {
  if (records_.size() >= kMaxActionRecords) {
    ++omitted_;
    return;
  }
  ActionRecord record;
  record.action = node.action();
  record.params = node.resolved_params();
  record.start_frame = simulator.frame();
  record.start_s = simulator.time();
  open_.push_back(records_.size());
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
  // The latest open record of this action with these parameters is the one that ended (only
  // the running ones are searched: as many as run at once, not every action ever started).
  for (std::size_t k = open_.size(); k-- > 0;) {
    ActionRecord& record = records_[open_[k]];
    if (record.action != node.action() || record.params != node.resolved_params()) continue;
    record.end_frame = simulator.frame();
    record.end_s = simulator.time();
    record.outcome = outcome;
    record.reason = reason;
    open_.erase(open_.begin() + static_cast<std::ptrdiff_t>(k));
    return;
  }
}

}  // namespace selfsim
