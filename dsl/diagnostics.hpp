// Errors in what a user wrote: the place (file, line, column or JSON pointer) and the message.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace selfsim {

/// Where in a user's file something is: line and column (1-based) or a JSON pointer.
struct SourcePlace {
  std::string file;
  int line = 0;              ///< 0 when unknown
  int column = 0;            ///< 0 when unknown
  std::string json_pointer;  ///< e.g. "/agents/1/fov_deg"; empty when not JSON
};

/// One problem found in user input, ready to print as `FILE:LINE:COL: error: MESSAGE`.
struct Diagnostic {
  SourcePlace place;
  std::string message;
  std::string source_line;  ///< the offending line, printed with a caret under the column
};

/// The place of byte `offset` of `text` read from `file`: its line and column (1-based bytes).
SourcePlace place_at_byte(const std::string& file, const std::string& text, std::size_t offset);

/// The line of `text` holding byte `offset`, without its line end (`\n` or `\r\n`).
std::string line_at_byte(const std::string& text, std::size_t offset);

/// Renders a diagnostic: the first line, then the source line and a caret when known.
std::string format_diagnostic(const Diagnostic& diagnostic);

/// Thrown for bad user input of any kind; the CLI prints what() and exits with status 2.
class InputError : public std::runtime_error {
 public:
  explicit InputError(Diagnostic diagnostic);
  const Diagnostic& diagnostic() const { return diagnostic_; }

 private:
  Diagnostic diagnostic_;
};

}  // namespace selfsim
