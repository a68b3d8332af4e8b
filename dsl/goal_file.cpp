// Reading a goal file from disk: missing, unreadable and empty files are input errors too.

#include <string>

#include "dsl/input_file.hpp"
#include "dsl/parser.hpp"

namespace selfsim {

GoalFile parse_goal_file(const std::string& text, const std::string& filename) {
  return parse_goal_file(std::string(text), filename);
}

GoalFile load_goal_file(const std::string& path) {
  return parse_goal_file(read_input_file(path, "the goal file"), path);
}

}  // namespace selfsim
