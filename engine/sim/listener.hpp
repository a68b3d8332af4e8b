// Listeners: what a simulation tells the outside (actions starting and ending, frames done).
#pragma once

#include "engine/action/action.hpp"
#include "engine/bt/tree.hpp"

namespace selfsim {

class Simulator;

/// Told what happens while a simulator runs. Listeners are not part of the simulator's state:
/// snapshots neither copy nor restore them, so the action log, the trace and a search's own
/// bookkeeping can watch a simulation without branches of it sharing anything they write.
class SimulationListener {
 public:
  virtual ~SimulationListener() = default;
  /// An action node started, on the current frame, before it advanced.
  virtual void action_started(const Simulator& simulator, const bt::ActionNode& node) {
    (void)simulator;
    (void)node;
  }
  /// It finished (success, or failure with the reason) on the current frame.
  virtual void action_ended(const Simulator& simulator, const bt::ActionNode& node,
                            const ActionResult& result) {
    (void)simulator;
    (void)node;
    (void)result;
  }
  /// It was halted while running.
  virtual void action_halted(const Simulator& simulator, const bt::ActionNode& node) {
    (void)simulator;
    (void)node;
  }
  /// A frame is done (minds and goals updated); return false to stop run_until_idle.
  virtual bool frame_done(const Simulator& simulator) {
    (void)simulator;
    return true;
  }
};

}  // namespace selfsim
