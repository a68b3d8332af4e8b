// The `--package-path DIR` option of every command that reads a robot.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "engine/model/scene.hpp"

namespace selfsim::cli {

/// Adds `--package-path DIR` (repeatable; searched in order, before ROS_PACKAGE_PATH) to
/// `command`, filling `directories`.
inline void add_package_path_option(CLI::App* command, std::vector<std::string>& directories) {
  command
      ->add_option("--package-path", directories,
                   "A directory where the robots' package:// URIs are found (repeatable; "
                   "searched before ROS_PACKAGE_PATH)")
      ->type_name("DIR");
}

/// The scene load options that search `directories`, then ROS_PACKAGE_PATH.
inline SceneLoadOptions scene_load_options(const std::vector<std::string>& directories) {
  SceneLoadOptions options;
  options.packages.directories = directories;
  return options;
}

}  // namespace selfsim::cli
