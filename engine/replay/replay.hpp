// The observer mode: a scripted world run frame by frame, minds watching it, questions answered.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "dsl/events.hpp"
#include "engine/goals/compile.hpp"
#include "engine/goals/evaluate.hpp"
#include "engine/goals/tracker.hpp"
#include "engine/mind/mind.hpp"
#include "engine/model/scene.hpp"
#include "engine/replay/walks.hpp"
#include "engine/sight/sight.hpp"

namespace selfsim {

/// A question as asked, and its answer (`yes` / `no`, a region's name, or `unknown`).
struct QuestionAnswer {
  std::string question;
  std::string answer;
};

/// Runs events in a world (agents walk, objects are carried, perception runs every frame) and
/// answers questions from the root mind: the all-seeing view, or the scene's root robot.
class Observer {
 public:
  /// Walking speed of agents in the observer mode (m/s) when the scene gives none.
  static constexpr double kWalkingSpeed = 1.4;

  /// Starts from `initial` (frame 0 is perceived at once). Every agent's mind starts knowing
  /// only its own body; perception does the rest. People's walks are planned by `walks` (not
  /// owned; planners/walks.hpp has the planned ones), or go in straight lines without one.
  Observer(std::shared_ptr<const SceneModel> scene, WorldState initial,
           WalkPlanner* walks = nullptr);

  /// Runs a whole script: events in order (an `at` time starts an event then, alongside the
  /// running ones), each question answered once the events before it are done, then `extra`
  /// questions at the end. Names are resolved before anything runs (InputError on any).
  std::vector<QuestionAnswer> replay(const EventScript& script,
                                     const std::vector<Question>& extra = {});
  /// Runs one event to its end (for controllers that feed events one by one).
  void run_event(const Event& event);
  /// Parses and runs the events of `text` (one event a line; questions are not allowed).
  void run_events(const std::string& text);
  /// The world becomes `snapshot` for one frame and every mind perceives it.
  void observe(const WorldState& snapshot);
  /// The answer to a question on the current frame (InputError for bad names or depth).
  std::string answer(const Question& question) const;
  /// Parses and answers one question (`where is marble`, `sally believes marble in basket`,
  /// `where was marble when anne moves marble to box`: the past as the replay kept it).
  std::string ask(const std::string& question) const;

  const SceneModel& scene() const { return *scene_; }
  const WorldState& world() const { return world_; }
  const Mind& root() const { return root_; }
  /// Seconds on the virtual clock.
  double time_seconds() const { return static_cast<double>(world_.frame) / scene_->frame_rate; }
  /// Frames actually simulated so far (stretches where nothing runs are skipped, not simulated).
  std::int64_t frames_simulated() const { return frames_simulated_; }
  /// Simulates at most `frames` more frames (-1: no limit): a frame beyond them throws
  /// InputError ("the events need more than N simulated frames"). For callers that must bound
  /// their work, such as the event-script fuzzer.
  void limit_frames(std::int64_t frames);
  /// Called with this observer after every frame once every mind has perceived it (a trace's
  /// writer, say; frame 0, perceived by the constructor, is the caller's to take). Outside the
  /// observer's state: it never changes what is perceived.
  void set_frame_hook(std::function<void(const Observer&)> hook) { frame_hook_ = std::move(hook); }

 private:
  /// One part of an event for one agent; walks take frames, the others one frame.
  struct Step {
    enum class Kind { kWalk, kLookRound, kPick, kPut, kPlace, kDoor };
    /// Where a walk goes.
    enum class Goal { kPlaceIn, kObject, kDrop, kPoint, kDoorSide, kHome };
    Kind kind = Kind::kWalk;
    Goal goal = Goal::kHome;
    int object = -1;
    int region = -1;
    int door = -1;
    bool close = false;                               ///< kDoor: closes (else opens)
    Eigen::Vector2d point = Eigen::Vector2d::Zero();  ///< kPoint
    double face = 0;                                  ///< kPoint: heading on arrival
  };
  /// A running event: its steps, where its agent stood when it began, the walk under way.
  struct Task {
    int agent = -1;  ///< -1 for `O is in R`
    Event::Kind kind = Event::Kind::kEnters;
    std::vector<Step> steps;
    std::size_t next = 0;
    std::int64_t frames = 0;  ///< frames it has run
    Pose2 home;
    double home_gaze = 0;
    SourcePlace place;
    std::string source_line;
    std::string text;                    ///< the event as written, for messages
    std::vector<Eigen::Vector2d> route;  ///< the walk under way (empty: none planned)
    std::size_t leg = 0;                 ///< the route's next point
    double arrive_face = 0;              ///< heading on arriving
    int looked = 0;                      ///< kLookRound: people looked at so far
    int replans = 0;                     ///< walks planned again toward something that moved
    int leaves = -1;                     ///< `exits`: the room it leaves
    /// Where every agent stood when the walk under way was planned (its plan avoids them there).
    std::vector<Eigen::Vector2d> planned_around;
    int waited = 0;  ///< frames the walk under way has waited for someone in its way
  };
  /// The root mind as it was once an event ended, at a wanted time, or at the beginning.
  struct Moment {
    std::int64_t frame = 0;
    int line = 0;       ///< the ended event's line (0: none)
    std::string event;  ///< the ended event's words ("": none)
    Mind root;
  };
  void check_names(const Event& event) const;
  void check_names(const Question& question) const;
  /// The moment a question about the past asks about (InputError when there is none).
  const Moment& moment_of(const Question& question) const;
  /// Whether a script item before `before` is an event the past question `question` names.
  void check_moment(const EventScript& script, std::size_t before, const Question& question) const;
  void start(const Event& event);
  bool busy(int agent) const;
  bool agent_inside(int agent, int region) const;
  void frame();
  bool advance(Task& task);
  bool walk(Task& task, const Step& step);
  /// Whether a walker stepping to `to` would come too near someone who has moved since its
  /// walk was planned (walks.cpp in engine/replay); `blocker` is who.
  bool step_blocked(const Task& task, const Eigen::Vector2d& to, int& blocker) const;
  /// Whether `agent` is walking in a task that started before `task`.
  bool walking_before(const Task& task, int agent) const;
  bool look_round(Task& task, const Step& step);
  void plan_walk(Task& task, const Step& step);
  void attend();
  void perceive_all();

  std::shared_ptr<const SceneModel> scene_;
  WalkPlanner* walks_ = nullptr;
  WorldState world_;
  std::int64_t frames_simulated_ = 0;
  std::int64_t frame_limit_ = -1;  // frames_simulated_ may not pass it (-1: no limit)
  std::function<void(const Observer&)> frame_hook_;  // called on every frame perceived
  Mind root_;
  std::vector<Task> tasks_;
  /// Per agent: where it stood before it walked into each region it is in.
  std::vector<std::map<int, Pose2>> came_from_;
  std::vector<double> rest_gaze_;  ///< per agent: where it looks while nothing draws its eyes
  std::vector<Moment> history_;    ///< the beginning first, then in the order they happened
  std::vector<std::int64_t> wanted_frames_;  ///< frames questions ask about (`at SECONDS`)
};

}  // namespace selfsim
