// Resolving the resource URIs of robot files: `package://NAME/PATH` through the package path,
// `file://PATH`, and plain paths relative to the file that names them.
#pragma once

#include <string>
#include <vector>

namespace selfsim {

/// Where robot files find their packages: the directories given (`--package-path`, in order),
/// then those of the environment's `ROS_PACKAGE_PATH` (colon-separated) when `use_environment`.
struct PackagePath {
  std::vector<std::string> directories;
  bool use_environment = true;
  /// Every directory searched, in order: `directories`, then ROS_PACKAGE_PATH's.
  std::vector<std::string> searched() const;
};

/// The directory of package `name`: in each searched directory D in turn, D itself when it is
/// named `name`, else D/`name` when it is a directory, else a directory named `name` holding a
/// package.xml up to three levels below D (a workspace's src/...; entries in name order).
/// Returns "" when none is found.
std::string find_package(const PackagePath& path, const std::string& name);

/// The file a URI in `referrer` (a URDF, an SRDF) names: `package://NAME/REST` through
/// find_package, `file:///ABS` or `file://REL`, an absolute path, or a path relative to the
/// referrer's directory. Throws std::runtime_error naming the package (and where it was looked
/// for) when it is not found, or for a URI of another scheme.
std::string resolve_resource(const std::string& uri, const std::string& referrer,
                             const PackagePath& path);

}  // namespace selfsim
