// wait: counts frames of the virtual clock down to zero.
#include "actions/wait.hpp"

#include <cmath>

namespace selfsim::actions {

PortList Wait::ports() { return {port("seconds", PortType::kSeconds, "how long to wait")}; }

Applicability Wait::applicable(const ActionQuery& query) const {
  (void)query;
  return Applicability::yes();
}

void Wait::valid_parameters(const ActionQuery& query, const ParameterVisitor& visit) const {
  (void)query;
  visit(ActionParams{{"seconds", "1"}});
}

ActionResult Wait::start(ActionContext& context, const ActionParams& params) {
  const Expected<double> seconds = params.number("seconds");
  if (!seconds.ok()) return ActionResult::failure(seconds.error());
  if (seconds.value() < 0) return ActionResult::failure("seconds must be >= 0");
  remaining_ = std::llround(seconds.value() / context.dt);
  return remaining_ == 0 ? ActionResult::success() : ActionResult::running();
}

ActionResult Wait::tick(ActionContext& context) {
  (void)context;
  if (remaining_ > 0) --remaining_;
  return remaining_ == 0 ? ActionResult::success() : ActionResult::running();
}

}  // namespace selfsim::actions
