// The action log: every action a simulation started, when it ended and how, kept by a listener.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/action/action.hpp"
#include "engine/sim/listener.hpp"

namespace selfsim {

/// How one action of a simulation went: what, with which parameters, when, and how it ended.
struct ActionRecord {
  std::string action;
  ActionParams params;
  std::int64_t start_frame = 0;
  std::int64_t end_frame = -1;  ///< -1 while running
  double start_s = 0;           ///< start_frame / frame rate
  double end_s = 0;
  Status outcome = Status::kRunning;  ///< running, success, failure or halted
  std::string reason;                 ///< why it failed
};

/// The most actions an ActionLog keeps: a tree that starts an action on every attempt of a
/// Retry, frame after frame, would otherwise grow the log without end. Later ones are counted.
inline constexpr std::size_t kMaxActionRecords = 100000;

/// Records each action's start and end while attached to a simulator (Simulator::add_listener).
/// It lives outside the simulator's state: restoring a snapshot does not rewind it, so a
/// search that branches keeps one log per branch it wants to report (or re-runs the plan).
class ActionLog : public SimulationListener {
 public:
  void action_started(const Simulator& simulator, const bt::ActionNode& node) override;
  void action_ended(const Simulator& simulator, const bt::ActionNode& node,
                    const ActionResult& result) override;
  void action_halted(const Simulator& simulator, const bt::ActionNode& node) override;

  /// Every action started so far, in start order (the first kMaxActionRecords of them).
  const std::vector<ActionRecord>& records() const { return records_; }
  /// How many actions started after the log was full (not recorded).
  std::int64_t omitted() const { return omitted_; }
  void clear() {
    records_.clear();
    open_.clear();
    omitted_ = 0;
  }

 private:
  void close(const Simulator& simulator, const bt::ActionNode& node, Status outcome,
             const std::string& reason);
  std::vector<ActionRecord> records_;
  std::vector<std::size_t> open_;  ///< indices of the records still running, in start order
  std::int64_t omitted_ = 0;
};

}  // namespace selfsim
