// Diagnostics print safely whatever place a reader gives them.
#include <catch2/catch.hpp>
#include <string>

#include "dsl/diagnostics.hpp"

namespace {

// The caret line of a formatted diagnostic (its last line).
std::string caret_line(const std::string& text) { return text.substr(text.rfind('\n') + 1); }

}  // namespace

TEST_CASE("a column past the end of a long line shows the line's end, with the caret just past it",
          "[diagnostics]") {
  // Found by fuzz_urdf: TinyXML placed an error at a column far past a long line's end, and
  // cutting the window threw std::out_of_range inside the error's constructor.
  selfsim::Diagnostic diagnostic;
  diagnostic.place = {"robot.urdf", 5, 100000, ""};
  diagnostic.message = "bad";
  diagnostic.source_line = std::string(300, 'x') + "END";
  std::string text;
  REQUIRE_NOTHROW(text = selfsim::format_diagnostic(diagnostic));
  const std::string shown = text.substr(0, text.rfind('\n'));
  CHECK(shown.substr(shown.size() - 3) == "END");
  CHECK(caret_line(text).size() <= shown.size() - shown.rfind('\n'));
}

TEST_CASE("a column past the end of a short line puts the caret just past it", "[diagnostics]") {
  selfsim::Diagnostic diagnostic;
  diagnostic.place = {"robot.urdf", 1, 5000, ""};
  diagnostic.message = "bad";
  diagnostic.source_line = "<robot>";
  const std::string text = selfsim::format_diagnostic(diagnostic);
  CHECK(caret_line(text) == std::string(7, ' ') + "^");
}
