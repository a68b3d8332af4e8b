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
// Edits (insert, delete, substitute, swap two neighbours) turning `a` into `b`: `adn` is one
// swap from `and`.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  const std::size_t width = b.size() + 1;
  std::vector<std::size_t> d((a.size() + 1) * width);
  const auto at = [&](std::size_t i, std::size_t j) -> std::size_t& { return d[i * width + j]; };
  for (std::size_t i = 0; i <= a.size(); ++i) at(i, 0) = i;
  for (std::size_t j = 0; j <= b.size(); ++j) at(0, j) = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      at(i, j) = std::min({at(i - 1, j) + 1, at(i, j - 1) + 1, at(i - 1, j - 1) + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        at(i, j) = std::min(at(i, j), at(i - 2, j - 2) + 1);
      }
    }
  }
  return at(a.size(), b.size());
}
}  // namespace

std::string closest_match(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(1, word.size() / 3) + 1;
  for (const std::string& candidate : candidates) {
    // The distance is at least the difference in length: skip what cannot be close (and keep
    // huge words from costing quadratic time).
    const std::size_t longer = std::max(word.size(), candidate.size());
    if (longer - std::min(word.size(), candidate.size()) >= best_distance) continue;
    const std::size_t distance = edit_distance(word, candidate);
    if (distance < best_distance) {
      best_distance = distance;
      best = candidate;
    }
  }
  return best;
}

}  // namespace selfsim
