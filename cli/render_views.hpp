// The views of `selfsim render` (docs/rendering.md), each an SVG document from a trace.
#pragma once

#include <string>

#include "cli/render_svg.hpp"

namespace selfsim::cli {

/// The frame a view shows by default: the first on which a goal was met while the run went on
/// (an `eventually` decided), else the last.
int default_frame_index(const TraceFile& file);

/// Fig. 1: the scene from above at frame `index`, with every moving thing's path over the run,
/// each other agent's field of view and the frame's deciding sight lines.
std::string render_top(const TraceFile& file, int index);
/// Fig. 3: what `agent` sees at frame `index` in its perspective, hidden things outlined, beside
/// the same frame from a reveal camera.
std::string render_eyes(const TraceFile& file, int index, const std::string& agent);
/// Each goal against time (pending, met, failed) with the actions as bars.
std::string render_timeline(const TraceFile& file);
/// Fig. 9b: the tree of the sequences the search tried, each coloured by how it ended.
std::string render_search(const TraceFile& file);

}  // namespace selfsim::cli
