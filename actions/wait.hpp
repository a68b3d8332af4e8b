// wait: do nothing for a number of seconds of the virtual clock.
#pragma once

#include <cstdint>

#include "engine/action/action.hpp"

namespace selfsim::actions {

/// Ports: `seconds` (>= 0). Applies always. Valid parameters: one second. Runs for
/// round(seconds / dt) frames (0: succeeds at once); no expectations.
class Wait : public ClonableAction<Wait> {
 public:
  static PortList ports();

  Applicability applicable(const ActionQuery& query) const override;
  void valid_parameters(const ActionQuery& query, const ParameterVisitor& visit) const override;
  ActionResult start(ActionContext& context, const ActionParams& params) override;
  ActionResult tick(ActionContext& context) override;

 private:
  std::int64_t remaining_ = 0;
};

}  // namespace selfsim::actions
