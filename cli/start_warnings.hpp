// What a scene's start holds that is valid but surely not meant (a robot in collision, a human
// inside a wall, an object inside a body): `check` reports it, and `plan` and `simulate` warn.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "engine/model/scene.hpp"

namespace selfsim::cli {

/// One agent's or object's start: the line of `check`'s summary (`robot at its start: free of
/// collision`) and, when it is a problem, the warning (`at /agents/0: robot ...`; else empty).
struct StartFinding {
  std::string summary;
  std::string warning;
};

/// The findings for the scene's robots (present ones), humans and objects, in that order of
/// agents then objects; only robots have a line when nothing is wrong.
std::vector<StartFinding> start_findings(const Scene& scene);

/// Writes `FILE: warning: ...` to `out` for each finding that is a problem.
void print_start_warnings(const std::vector<StartFinding>& findings, const std::string& file,
                          std::ostream& out);

}  // namespace selfsim::cli
