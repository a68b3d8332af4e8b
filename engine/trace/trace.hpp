// The simulator's state, frames, report and trace as JSON (docs/simulator.md), and the recorder.
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>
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

/// Keeps every frame in memory while attached to a simulator (Simulator::add_listener), outside
/// its snapshots: for tests and short runs (a frame of the competitive game is tens of KB).
class TraceRecorder : public SimulationListener {
 public:
  bool frame_done(const Simulator& simulator) override;
  /// Frames recorded so far.
  const std::vector<nlohmann::ordered_json>& frames() const { return frames_; }
  void clear();
  /// The trace file's JSON: the scene's static shapes once, every frame, then `actions`.
  nlohmann::ordered_json trace_json(const Simulator& simulator,
                                    const std::vector<ActionRecord>& actions) const;

 private:
  std::vector<nlohmann::ordered_json> frames_;
};

/// Writes the trace to `out` as frames are made, keeping none of them: the text of
/// TraceRecorder::trace_json(...).dump(), byte for byte, in memory that does not grow with the
/// run (the trace of `selfsim simulate --trace` and `selfsim plan --trace`). Attach it before
/// the first frame and call finish() once after the last.
class TraceWriter : public SimulationListener {
 public:
  explicit TraceWriter(std::ostream& out) : out_(out) {}
  bool frame_done(const Simulator& simulator) override;
  /// Writes `actions` and closes the JSON; the header too when no frame was made.
  void finish(const Simulator& simulator, const std::vector<ActionRecord>& actions);
  /// Frames written so far.
  long long frames() const { return frames_; }

 private:
  void begin(const Simulator& simulator);

  std::ostream& out_;
  long long frames_ = 0;
  bool begun_ = false;
};

}  // namespace selfsim
