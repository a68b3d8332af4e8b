// Action statuses and the enumeration of valid parameter sets.
#include "engine/action/action.hpp"

namespace selfsim {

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
