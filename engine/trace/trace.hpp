// The simulator's state, frames, report and trace as JSON (docs/simulator.md), and the recorder.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "engine/sim/action_log.hpp"
#include "engine/sim/listener.hpp"
#include "engine/sim/simulator.hpp"

namespace selfsim {

/// The simulator's whole state (clock, every mind down the tree with its beliefs and percepts,
/// goals, the tree's statuses): two simulators in the same state give the same text.
nlohmann::ordered_json state_json(const Simulator& simulator);

/// One frame of the trace: shapes in world coordinates, holdings, what each modelled agent
/// sees, goal statuses, the actions running.
nlohmann::ordered_json frame_json(const Simulator& simulator);

/// How the run went (what `selfsim simulate --json` prints): the tree's status, each action's
/// start and end from `actions`, the final state (where each object is, who holds it, where
/// agents stand), and each goal's status with the frame it was decided on.
nlohmann::ordered_json report_json(const Simulator& simulator,
                                   const std::vector<ActionRecord>& actions);

/// Records every frame while attached to a simulator (Simulator::add_listener), outside its
/// snapshots: the trace of `selfsim simulate --trace`.
class TraceRecorder : public SimulationListener {
 public:
  bool frame_done(const Simulator& simulator) override;
  /// Frames recorded so far.
  const std::vector<nlohmann::ordered_json>& frames() const { return frames_; }
  void clear();
  /// The trace file's JSON: the scene's static shapes once, `actions`, then every frame.
  nlohmann::ordered_json trace_json(const Simulator& simulator,
                                    const std::vector<ActionRecord>& actions) const;

 private:
  std::vector<nlohmann::ordered_json> frames_;
};

}  // namespace selfsim
