// Formatting of user-input diagnostics and "did you mean" suggestions.
#include "dsl/diagnostics.hpp"

#include <algorithm>

namespace selfsim {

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
  if (!diagnostic.source_line.empty()) {
    text += "\n" + diagnostic.source_line + "\n";
    int caret = std::max(place.column, 1);
    for (int i = 1; i < caret; ++i) {
      // Keep tabs so the caret lines up under the same character.
      const bool tab = i - 1 < static_cast<int>(diagnostic.source_line.size()) &&
                       diagnostic.source_line[i - 1] == '\t';
      text += tab ? '\t' : ' ';
    }
    text += "^";
  }
  return text;
}

InputError::InputError(Diagnostic diagnostic)
    : std::runtime_error(format_diagnostic(diagnostic)), diagnostic_(std::move(diagnostic)) {}

namespace {
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const std::size_t substitute = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      row[j] = std::min({above + 1, row[j - 1] + 1, substitute});
      diagonal = above;
    }
  }
  return row[b.size()];
}
}  // namespace

std::string closest_match(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(1, word.size() / 3) + 1;
  for (const std::string& candidate : candidates) {
    const std::size_t distance = edit_distance(word, candidate);
    if (distance < best_distance) {
      best_distance = distance;
      best = candidate;
    }
  }
  return best;
}

}  // namespace selfsim
