// Formatting of user-input diagnostics: places, source lines and carets.
#include "dsl/diagnostics.hpp"

#include <algorithm>
#include <cctype>

#include "dsl/lexer.hpp"

namespace selfsim {

namespace {

// The widest source line shown whole; a longer one is shown as a window around the caret.
constexpr int kMaxShownLine = 160;

// The source line as it is safe to print: bytes that are not UTF-8 and control characters
// (a NUL would end the message, an escape would reach the terminal) become '?'; tabs stay, so
// that the caret line can repeat them. `column` (1-based bytes) is moved with the window.
std::string shown_line(const std::string& line, int& column) {
  std::string out = line;
  for (std::size_t bad = find_invalid_utf8(out); bad != std::string::npos;
       bad = find_invalid_utf8(out, bad + 1)) {
    out[bad] = '?';
  }
  for (char& c : out) {
    const unsigned char byte = static_cast<unsigned char>(c);
    if ((byte < 0x20 && c != '\t') || byte == 0x7F) c = '?';
  }
  if (static_cast<int>(out.size()) <= kMaxShownLine) return out;
  const auto continuation = [&](std::size_t i) {
    return i < out.size() && (static_cast<unsigned char>(out[i]) & 0xC0) == 0x80;
  };
  std::size_t start = static_cast<std::size_t>(std::max(0, column - 1 - kMaxShownLine / 2));
  // A column past the line's end (a reader's place can be) still shows the line's last part.
  start = std::min(start, out.size() - static_cast<std::size_t>(kMaxShownLine));
  while (continuation(start)) ++start;
  std::size_t end = std::min(out.size(), start + kMaxShownLine);
  while (continuation(end)) --end;
  std::string window =
      (start > 0 ? "..." : "") + out.substr(start, end - start) + (end < out.size() ? "..." : "");
  column = column - static_cast<int>(start) + (start > 0 ? 3 : 0);
  return window;
}

}  // namespace

SourcePlace place_at_byte(const std::string& file, const std::string& text, std::size_t offset) {
  offset = std::min(offset, text.size());
  const std::size_t line_start = offset == 0 ? 0 : text.rfind('\n', offset - 1) + 1;  // npos+1 = 0
  SourcePlace place;
  place.file = file;
  place.line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + offset, '\n'));
  place.column = static_cast<int>(offset - line_start) + 1;
  return place;
}

std::string line_at_byte(const std::string& text, std::size_t offset) {
  offset = std::min(offset, text.size());
  const std::size_t start = offset == 0 ? 0 : text.rfind('\n', offset - 1) + 1;
  std::size_t end = text.find('\n', start);
  if (end == std::string::npos) end = text.size();
  if (end > start && text[end - 1] == '\r') --end;
  return text.substr(start, end - start);
}

std::string format_diagnostic(const Diagnostic& diagnostic) {
  const SourcePlace& place = diagnostic.place;
  std::string text = place.file.empty() ? std::string("<input>") : place.file;
  if (!place.json_pointer.empty()) {
    if (place.line > 0) text += ":" + std::to_string(place.line);
    text += ": error: at " + place.json_pointer + ": " + diagnostic.message;
  } else {
    if (place.line > 0) {
      text += ":" + std::to_string(place.line);
      if (place.column > 0) text += ":" + std::to_string(place.column);
    }
    text += ": error: " + diagnostic.message;
  }
  // A control character in the message (a name quoted from the input) would cut or garble it:
  // shown as '?', as in the source line.
  for (char& c : text) {
    const unsigned char byte = static_cast<unsigned char>(c);
    if ((byte < 0x20 && c != '\t' && c != '\n') || byte == 0x7F) c = '?';
  }
  if (!diagnostic.source_line.empty()) {
    int caret = std::max(place.column, 1);
    const std::string line = shown_line(diagnostic.source_line, caret);
    caret = std::min(caret, static_cast<int>(line.size()) + 1);  // at most just past the line
    text += "\n" + line + "\n";
    for (int i = 1; i < caret; ++i) {
      // Keep tabs so the caret lines up under the same character.
      const bool tab = i - 1 < static_cast<int>(line.size()) && line[i - 1] == '\t';
      text += tab ? '\t' : ' ';
    }
    text += "^";
  }
  return text;
}

InputError::InputError(Diagnostic diagnostic)
    : std::runtime_error(format_diagnostic(diagnostic)), diagnostic_(std::move(diagnostic)) {}

}  // namespace selfsim
