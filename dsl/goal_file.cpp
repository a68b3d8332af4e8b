// Reading a goal file from disk: missing, unreadable and empty files are input errors too.
#include <filesystem>
#include <fstream>
#include <sstream>

#include "dsl/parser.hpp"

namespace selfsim {

GoalFile load_goal_file(const std::string& path) {
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (!std::filesystem::exists(status)) {
    throw InputError({{path, 0, 0, ""}, "cannot open the goal file: no such file", ""});
  }
  if (std::filesystem::is_directory(status)) {
    throw InputError({{path, 0, 0, ""}, "cannot read the goal file: it is a directory", ""});
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream content;
  if (!in || !(content << in.rdbuf())) {
    // An empty file makes `<<` fail too; tell the two apart.
    if (in && in.peek() == std::char_traits<char>::eof()) return parse_goal_file("", path);
    throw InputError({{path, 0, 0, ""}, "cannot read the goal file", ""});
  }
  return parse_goal_file(content.str(), path);
}

}  // namespace selfsim
