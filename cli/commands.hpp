// The subcommands of `selfsim`, one file each; main.cpp adds them all.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace selfsim::cli {

/// A subcommand's body, run after parsing; returns the exit status.
using CommandBody = std::function<int()>;

/// Each adds its subcommand to `app` and stores what to run in `body` when it is chosen.
void add_parse_command(CLI::App& app, CommandBody& body);
void add_check_command(CLI::App& app, CommandBody& body);
void add_see_command(CLI::App& app, CommandBody& body);
void add_replay_command(CLI::App& app, CommandBody& body);
void add_simulate_command(CLI::App& app, CommandBody& body);
void add_plan_command(CLI::App& app, CommandBody& body);

/// Refuses an empty option value: `--agent ""` must not quietly mean "every agent".
inline CLI::Validator non_empty() {
  return CLI::Validator(
      [](std::string& value) { return value.empty() ? std::string("must not be empty") : ""; }, "",
      "NONEMPTY");
}

/// Writes `text` to `path` all at once (temporary file, then rename): never a half-written file.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace selfsim::cli
