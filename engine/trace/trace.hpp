// The simulator's state, frames, report and trace as JSON (docs/simulator.md), and the recorder.
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "engine/sim/action_log.hpp"
#include "engine/sim/listener.hpp"
#include "engine/sim/simulator.hpp"

namespace selfsim {

/// The simulator's whole state (clock, every mind down the tree with its beliefs and percepts,
/// goals, the tree's statuses): two simulators in the same state give the same text.
nlohmann::ordered_json state_json(const Simulator& simulator);

/// One frame of the trace: shapes in world coordinates, holdings, eyes, what each modelled
/// agent sees, the sight lines that decided each goal, goal statuses, the actions running.
nlohmann::ordered_json frame_json(const Simulator& simulator);

/// One frame of a world watched by the tree of minds under `root` (the observer's, or the
/// hypothetical robot's), without the actions running; `goals` may be null (no goals followed).
nlohmann::ordered_json world_frame_json(const SceneModel& scene, const WorldState& world,
                                        const Mind& root, const GoalTracker* goals);

/// What a trace holds besides its frames (docs/trace.md).
struct TraceSettings {
  std::string kind = "simulate";  ///< the command that writes it: plan, simulate, replay
  /// Frames that carry `shapes`: those whose number is a multiple of it, the first and the last.
  long long shapes_every = 1;
  nlohmann::ordered_json search;  ///< plan: the sequences the search tried (null: none)
};

/// The trace's opening members, before `frames`: format, version, kind, scene, the root mind's
/// owner (`agent`, "" for the all-seeing), the goals declared (when `goals` has some), the
/// search, the static shapes.
nlohmann::ordered_json trace_header(const SceneModel& scene, const std::string& agent,
                                    const GoalTracker* goals, const TraceSettings& settings);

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

/// Writes the trace to `out` as frames are made (with `shapes_every` above 1, the last one made
/// is held until the next): with default settings the
/// text of TraceRecorder::trace_json(...).dump(), byte for byte, in memory that does not grow
/// with the run (the trace of `selfsim simulate`, `plan` and `replay --trace`). Attach it before
/// the first frame and call finish() once after the last. Without a simulator (the observer),
/// call begin(), add_frame() for each frame and finish(actions).
class TraceWriter : public SimulationListener {
 public:
  explicit TraceWriter(std::ostream& out, TraceSettings settings = {})
      : out_(out), settings_(std::move(settings)) {}
  bool frame_done(const Simulator& simulator) override;
  /// Writes `actions` and closes the JSON; the header too when no frame was made.
  void finish(const Simulator& simulator, const std::vector<ActionRecord>& actions);
  /// Writes the header (trace_header's), once.
  void begin(const nlohmann::ordered_json& header);
  /// Adds one frame (world_frame_json's or frame_json's), after begin().
  void add_frame(nlohmann::ordered_json frame);
  /// Writes the last frame, `actions` and the goals as decided at the end (arrays, as
  /// records_json and goals_json make them) and closes the JSON, after begin().
  void finish(const nlohmann::ordered_json& actions, const nlohmann::ordered_json& goals);
  bool begun() const { return begun_; }
  const TraceSettings& settings() const { return settings_; }
  /// Frames made so far.
  long long frames() const { return frames_; }

 private:
  void write_pending(bool last);

  std::ostream& out_;
  TraceSettings settings_;
  nlohmann::ordered_json pending_;  // the frame made last, written when the next comes
  long long frames_ = 0;
  long long frames_written_ = 0;
  bool begun_ = false;
};

}  // namespace selfsim
