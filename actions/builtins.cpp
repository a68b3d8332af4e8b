// The built-in action types, each registered by one line.
#include "actions/builtins.hpp"

#include "actions/grab.hpp"
#include "actions/look_at.hpp"
#include "actions/navigate.hpp"
#include "actions/place.hpp"
#include "actions/point_at.hpp"
#include "actions/posture.hpp"
#include "actions/turn.hpp"
#include "actions/wait.hpp"

namespace selfsim {

void register_builtin_actions(ActionRegistry& registry) {
  using namespace actions;
  registry.add<Navigate>("navigate");
  registry.add<Turn>("turn");
  registry.add<Grab>("grab");
  registry.add<Place>("place");
  registry.add<Posture>("posture");
  registry.add<LookAt>("look_at");
  registry.add<PointAt>("point_at");
  registry.add<Wait>("wait");
}

}  // namespace selfsim
