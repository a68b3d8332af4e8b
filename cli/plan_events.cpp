// The story of `selfsim plan --events`: replayed by the observer with the robot as its root.
#include "cli/plan_events.hpp"

#include "dsl/diagnostics.hpp"
#include "dsl/events.hpp"
#include "dsl/names.hpp"
#include "engine/replay/replay.hpp"
#include "planners/walks.hpp"

namespace selfsim::cli {

Mind story_mind(const Problem& problem, const std::string& scene_file,
                const std::string& events_file) {
  const SceneModel& scene = problem.model();
  if (scene.root_agent != problem.agent()) {
    SourcePlace place;
    place.file = scene_file;
    place.json_pointer = "/settings/root_agent";
    const std::string now = scene.root_agent < 0
                                ? "it has none: the observer would be all-seeing"
                                : "it is " + quoted(scene.agents[scene.root_agent].name);
    throw InputError({place,
                      "--events replays the story as the robot saw it, so the scene's "
                      "root_agent must be the acting robot " +
                          quoted(scene.agents[problem.agent()].name) + " (" + now + ")",
                      ""});
  }
  const EventScript script = load_event_script(events_file);
  PlannedWalks walks;
  Observer observer(problem.scene().model, problem.scene().initial, &walks);
  observer.replay(script);
  return observer.root();
}

}  // namespace selfsim::cli
