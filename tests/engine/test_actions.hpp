// Scripted test actions shared by the engine's tests: timed outcomes, a toy grab, a straight
// drive, a drop at a region, a joint-space posture (no planning: the engine is under test).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "engine/action/action.hpp"
#include "engine/action/registry.hpp"
#include "engine/model/geometry.hpp"

namespace selfsim::testing {

/// Runs for `frames` ticks (0: done at start), then ends with `outcome` (success / failure).
class ScriptedAction : public ClonableAction<ScriptedAction> {
 public:
  static PortList ports() {
    return {optional_port("frames", PortType::kNumber, "ticks before it ends"),
            optional_port("outcome", PortType::kText, "success or failure"),
            optional_port("label", PortType::kText, "a name for the log")};
  }
  Applicability applicable(const ActionQuery&) const override { return Applicability::yes(); }
  void valid_parameters(const ActionQuery&, const ParameterVisitor& visit) const override {
    visit(ActionParams{{"frames", "1"}});
  }
  ActionResult start(ActionContext&, const ActionParams& params) override {
    frames_left_ = params.has("frames") ? static_cast<int>(params.number("frames").value()) : 1;
    succeed_ = !params.has("outcome") || params.text("outcome").value() == "success";
    ticks_ = 0;
    return frames_left_ == 0 ? end() : ActionResult::running();
  }
  ActionResult tick(ActionContext&) override {
    ++ticks_;
    return --frames_left_ <= 0 ? end() : ActionResult::running();
  }
  int ticks() const { return ticks_; }

 private:
  ActionResult end() const {
    return succeed_ ? ActionResult::success() : ActionResult::failure("scripted failure");
  }
  int frames_left_ = 0;
  int ticks_ = 0;
  bool succeed_ = true;
};

/// A toy grab: takes `object` into `hand` after `frames` frames (0: at once, when it starts);
/// refuses with both hands full.
class ToyGrab : public ClonableAction<ToyGrab> {
 public:
  explicit ToyGrab(int frames = 3) : frames_(frames) {}
  static PortList ports() {
    return {port("object", PortType::kObject, "the object to take"),
            port("hand", PortType::kHand, "the hand to take it with")};
  }
  Applicability applicable(const ActionQuery& query) const override {
    for (int held : query.believed().agents[query.agent].held) {
      if (held < 0) return Applicability::yes();
    }
    return Applicability::no("both hands are full");
  }
  void valid_parameters(const ActionQuery& query, const ParameterVisitor& visit) const override {
    const SceneModel& scene = query.scene_model();
    const WorldState& world = query.believed();
    const std::vector<int>& held = world.agents[query.agent].held;
    const char* hands[] = {"left", "right"};
    for (std::size_t object = 0; object < scene.objects.size(); ++object) {
      if (world.objects[object].holder >= 0) continue;
      for (std::size_t hand = 0; hand < held.size(); ++hand) {
        if (held[hand] >= 0) continue;
        if (!visit(ActionParams{{"object", scene.objects[object].id}, {"hand", hands[hand]}})) {
          return;
        }
      }
    }
  }
  ActionResult start(ActionContext& context, const ActionParams& params) override {
    const Expected<int> object = params.object("object", context.scene_model());
    if (!object.ok()) return ActionResult::failure(object.error());
    frames_left_ = frames_;
    return frames_ == 0 ? ActionResult::success() : ActionResult::running();
  }
  ActionResult tick(ActionContext&) override {
    return --frames_left_ <= 0 ? ActionResult::success() : ActionResult::running();
  }
  std::vector<Expectation> expectations(const ActionQuery& query,
                                        const ActionParams& params) const override {
    const SceneModel& scene = query.scene_model();
    return {Expectation::held(params.object("object", scene).value(), query.agent,
                              params.hand("hand", scene, query.agent).value())};
  }

 private:
  int frames_ = 3;
  int frames_left_ = 0;
};

/// Moves the actor's base in a straight line to `pose` over `frames` frames (no planning).
class Drive : public ClonableAction<Drive> {
 public:
  static PortList ports() {
    return {port("pose", PortType::kPose, "where to go"),
            port("frames", PortType::kNumber, "how many frames it takes")};
  }
  Applicability applicable(const ActionQuery&) const override { return Applicability::yes(); }
  void valid_parameters(const ActionQuery&, const ParameterVisitor&) const override {}
  ActionResult start(ActionContext& context, const ActionParams& params) override {
    from_ = context.believed().agents[context.agent].base;
    to_ = params.pose("pose").value();
    frames_ = static_cast<int>(params.number("frames").value());
    done_ = 0;
    return ActionResult::running();
  }
  ActionResult tick(ActionContext& context) override {
    ++done_;
    const double s = static_cast<double>(done_) / frames_;
    Pose2& base = context.believed().agents[context.agent].base;
    base.x = from_.x + s * (to_.x - from_.x);
    base.y = from_.y + s * (to_.y - from_.y);
    base.yaw = from_.yaw + s * wrap_angle(to_.yaw - from_.yaw);
    return done_ >= frames_ ? ActionResult::success() : ActionResult::running();
  }

 private:
  Pose2 from_, to_;
  int frames_ = 1;
  int done_ = 0;
};

/// Puts `object` down at the centre of `region` at once.
class Drop : public ClonableAction<Drop> {
 public:
  static PortList ports() {
    return {port("object", PortType::kObject, "what to put down"),
            port("region", PortType::kRegion, "where")};
  }
  Applicability applicable(const ActionQuery&) const override { return Applicability::yes(); }
  void valid_parameters(const ActionQuery&, const ParameterVisitor&) const override {}
  ActionResult start(ActionContext&, const ActionParams&) override {
    return ActionResult::success();
  }
  ActionResult tick(ActionContext&) override { return ActionResult::success(); }
  std::vector<Expectation> expectations(const ActionQuery& context,
                                        const ActionParams& params) const override {
    const SceneModel& scene = context.scene_model();
    const int region = params.region("region", scene).value();
    return {Expectation::placed(params.object("object", scene).value(), region,
                                scene.regions[region].pose)};
  }
};

// Moves one arm to a named posture over 15 frames, joint by joint in a straight line.
class JointPosture : public ClonableAction<JointPosture> {
 public:
  static PortList ports() {
    return {port("hand", PortType::kHand, "the arm's hand"),
            port("posture", PortType::kPosture, "the named posture")};
  }
  Applicability applicable(const ActionQuery&) const override { return Applicability::yes(); }
  void valid_parameters(const ActionQuery&, const ParameterVisitor&) const override {}
  ActionResult start(ActionContext& context, const ActionParams& params) override {
    const SceneModel& scene = context.scene_model();
    const int hand = params.hand("hand", scene, context.agent).value();
    const RobotModel& robot = *scene.agents[context.agent].robot;
    const RobotPosture& posture =
        robot.postures()[params.posture("posture", scene, context.agent, hand).value()];
    from_ = context.believed().agents[context.agent].joints;
    to_ = from_;
    const std::vector<int>& indices = robot.hands()[hand].arm_q_indices;
    for (std::size_t i = 0; i < indices.size(); ++i) to_[indices[i]] = posture.arm_values[i];
    done_ = 0;
    return ActionResult::running();
  }
  ActionResult tick(ActionContext& context) override {
    ++done_;
    const double s = done_ / 15.0;
    context.believed().agents[context.agent].joints = from_ + s * (to_ - from_);
    return done_ >= 15 ? ActionResult::success() : ActionResult::running();
  }

 private:
  Eigen::VectorXd from_, to_;
  int done_ = 0;
};

}  // namespace selfsim::testing
