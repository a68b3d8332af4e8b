// `selfsim plan --events FILE`: the story replayed first, so that the plan starts where it ends.
#pragma once

#include <string>

#include "engine/mind/mind.hpp"
#include "engine/sim/problem.hpp"

namespace selfsim::cli {

/// Replays the event script `events_file` in the problem's scene from its initial state, as
/// `selfsim replay` does (same diagnostics: InputError with FILE:LINE:COL), and returns the
/// acting robot's mind as the story left it: what the robot saw, and its models of the others.
/// Questions in the script are checked and answered as `replay` would, but not printed; the
/// mind is the one after the script's last event. Throws InputError at `scene_file`'s
/// `/settings/root_agent` unless the scene's root agent is the problem's acting robot: only
/// then is the observer's root mind the robot's own.
Mind story_mind(const Problem& problem, const std::string& scene_file,
                const std::string& events_file);

}  // namespace selfsim::cli
