// The subcommands of `selfsim`, one file each; main.cpp adds them all.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "dsl/names.hpp"
#include "dsl/numbers.hpp"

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
void add_render_command(CLI::App& app, CommandBody& body);
void add_view_command(CLI::App& app, CommandBody& body);
void add_convert_command(CLI::App& app, CommandBody& body);

/// The input a command is working on, named in the error when memory runs out (main.cpp):
/// `FILE: error: out of memory while DOING`. Scopes nest; the innermost one that the exception
/// left is named.
class InputScope {
 public:
  InputScope(std::string file, std::string doing);
  ~InputScope();
  InputScope(const InputScope&) = delete;
  InputScope& operator=(const InputScope&) = delete;
  /// The message for the innermost scope open ("" when none is).
  static std::string out_of_memory_message();

 private:
  std::string file_;
  std::string doing_;
  const InputScope* outer_;
  int exceptions_;  // uncaught when opened: more when closed means an exception left it
};

/// Refuses an empty option value: `--agent ""` must not quietly mean "every agent".
inline CLI::Validator non_empty() {
  return CLI::Validator(
      [](std::string& value) { return value.empty() ? std::string("must not be empty") : ""; }, "",
      "NONEMPTY");
}

/// Refuses an option value that is not a decimal number ("0x10", "1e", " 5"): CLI11 alone would
/// read hex, octal and binary prefixes.
inline CLI::Validator decimal() {
  return CLI::Validator(
      [](std::string& value) {
        const std::string problem = decimal_problem(value);
        return problem.empty() ? std::string() : problem + ", got " + selfsim::quoted(value);
      },
      "", "DECIMAL");
}

/// `--trace FILE` (`what` says what it holds) and `--trace-shapes-every N`, on every command that
/// writes a trace (docs/trace.md).
inline void add_trace_options(CLI::App* command, std::string& trace, long long& shapes_every,
                              const std::string& what) {
  command->add_option("--trace", trace, what + " (docs/trace.md)")->check(non_empty());
  command
      ->add_option("--trace-shapes-every", shapes_every,
                   "Shapes in the trace only every N frames (default 1: every frame)")
      ->check(decimal())
      ->check(CLI::Range(1LL, 1000000000LL));
}

/// `--plugin LIB.so`, repeatable: actions from shared libraries (docs/actions.md, "Plugins").
inline void add_plugin_option(CLI::App* command, std::vector<std::string>& plugins) {
  command
      ->add_option("--plugin", plugins,
                   "Load actions from this shared library (repeatable; docs/actions.md)")
      ->check(non_empty())
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

}  // namespace selfsim::cli
