// Action statuses and the enumeration of valid parameter sets.
#include "engine/action/action.hpp"

namespace selfsim {

const char* action_status_name(ActionStatus status) {
  switch (status) {
    case ActionStatus::kRunning:
      return "running";
    case ActionStatus::kSuccess:
      return "success";
    case ActionStatus::kFailure:
      return "failure";
  }
  return "?";
}

std::vector<ActionParams> all_valid_parameters(const Action& action, const ActionQuery& query,
                                               std::size_t limit) {
  std::vector<ActionParams> all;
  if (limit == 0) return all;
  action.valid_parameters(query, [&](const ActionParams& params) {
    all.push_back(params);
    return all.size() < limit;
  });
  return all;
}

}  // namespace selfsim
