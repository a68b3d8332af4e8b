// The observer mode: a scripted world run frame by frame, minds watching it, questions answered.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "dsl/events.hpp"
#include "engine/goals/compile.hpp"
#include "engine/goals/evaluate.hpp"
#include "engine/goals/tracker.hpp"
#include "engine/mind/mind.hpp"
#include "engine/model/scene.hpp"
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
  /// Walking speed of agents in the observer mode (m/s).
  static constexpr double kWalkingSpeed = 1.4;

  /// Starts from `initial` (frame 0 is perceived at once). Every agent's mind starts knowing
  /// only its own body; perception does the rest.
  Observer(std::shared_ptr<const SceneModel> scene, WorldState initial);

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
  /// Parses and answers one question (`where is marble`, `sally believes marble in basket`).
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
    enum class Kind {
      kWalkToPoint,
      kWalkToSpot,
      kWalkToObject,
      kWalkToDrop,
      kWalkBack,
      kPick,
      kPut,
      kPlace
    };
    Kind kind = Kind::kWalkBack;
    int object = -1;
    int region = -1;
    Eigen::Vector2d point = Eigen::Vector2d::Zero();  ///< kWalkToPoint
  };
  /// A running event: its steps and where its agent stood when it began.
  struct Task {
    int agent = -1;  ///< -1 for `O is in R`
    std::vector<Step> steps;
    std::size_t next = 0;
    std::int64_t frames = 0;  ///< frames it has run
    Pose2 home;
    double home_gaze = 0;
    SourcePlace place;
    std::string source_line;
  };
  void check_names(const Event& event) const;
  void check_names(const Question& question) const;
  void start(const Event& event);
  bool busy(int agent) const;
  bool agent_inside(int agent, int region) const;
  void frame();
  bool advance(Task& task);
  void perceive_all();

  std::shared_ptr<const SceneModel> scene_;
  WorldState world_;
  std::int64_t frames_simulated_ = 0;
  std::int64_t frame_limit_ = -1;
  std::function<void(const Observer&)>
      frame_hook_;  // frames_simulated_ may not pass it (-1: no limit)
  Mind root_;
  std::vector<Task> tasks_;
  std::vector<Pose2> came_from_;  ///< per agent: where it stood before it last entered a region
  std::vector<int> entered_;      ///< per agent: the region it last entered, or -1
};

}  // namespace selfsim
