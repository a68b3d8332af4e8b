// The event-script parser: one event or question a line, with goal-language diagnostics.
#include "dsl/events.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "dsl/input_file.hpp"
#include "dsl/lexer.hpp"
#include "dsl/names.hpp"
#include "dsl/numbers.hpp"
#include "dsl/parser.hpp"

namespace selfsim {
namespace {

/// A piece of one line: a word (names, keywords, numbers), `:` or `?`.
struct Piece {
  enum class Kind { kWord, kColon, kQuestion, kSymbol, kEnd };
  Kind kind = Kind::kEnd;
  std::string text;
  int column = 1;  ///< 1-based byte column in the file's line
};

const std::vector<std::string>& event_verbs() {
  static const std::vector<std::string> verbs = {"enters", "exits", "is",    "moves", "picks",
                                                 "puts",   "goes",  "opens", "closes"};
  return verbs;
}

bool is_keyword(const std::string& word) {
  static const std::vector<std::string> keywords = {
      "enters", "exits", "is",   "in",    "moves",  "to",   "picks", "up",    "puts",
      "at",     "where", "does", "think", "thinks", "goes", "opens", "closes"};
  for (const std::string& keyword : keywords) {
    if (word == keyword) return true;
  }
  return false;
}

bool word_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-' || c == '.';
}

/// Reads one line of a script: tokens and where they are, and the place for messages.
class LineReader {
 public:
  LineReader(std::string file, int line, std::string text, int first_column)
      : LineReader(
            std::make_shared<const ScriptLine>(ScriptLine{std::move(file), line, std::move(text)}),
            first_column) {}
  LineReader(std::shared_ptr<const ScriptLine> line, int first_column) : line_(std::move(line)) {
    cut(first_column);
  }

  const Piece& peek() const { return pieces_[next_]; }
  Piece take() { return next_ + 1 < pieces_.size() ? pieces_[next_++] : pieces_[next_]; }
  bool at_end() const { return peek().kind == Piece::Kind::kEnd; }
  bool peek_word(const char* word) const {
    return peek().kind == Piece::Kind::kWord && peek().text == word;
  }
  const std::string& text() const { return line_->text; }

  [[noreturn]] void fail(int column, const std::string& message) const {
    throw InputError({place(column), message, line_->text});
  }

  static std::string describe(const Piece& piece) {
    switch (piece.kind) {
      case Piece::Kind::kEnd:
        return "the end of the line";
      case Piece::Kind::kColon:
        return "`:`";
      case Piece::Kind::kQuestion:
        return "`?`";
      case Piece::Kind::kWord:
      case Piece::Kind::kSymbol:
        break;
    }
    return quoted(piece.text);
  }

  /// A name (not a keyword) or an error saying what was expected after `after`.
  NameRef name(const std::string& what, const std::string& after) {
    const Piece& piece = peek();
    if (piece.kind != Piece::Kind::kWord || is_keyword(piece.text) ||
        !(std::isalpha(static_cast<unsigned char>(piece.text[0])) || piece.text[0] == '_')) {
      const std::string where =
          after.empty() ? " at the start of the event" : " after " + quoted(after);
      fail(piece.column, "expected " + what + where + ", found " + describe(piece));
    }
    Piece taken = take();
    return NameRef{taken.text, taken.column, line_};
  }

  /// The keyword `word`, or an error saying it was expected after `after`.
  void keyword(const char* word, const std::string& after) {
    if (!peek_word(word)) {
      fail(peek().column,
           "expected " + quoted(word) + " after " + quoted(after) + ", found " + describe(peek()));
    }
    take();
  }

  /// Nothing more on the line, or an error naming what follows `what`.
  void finish(const std::string& what) const {
    if (!at_end()) fail(peek().column, "unexpected " + describe(peek()) + " after " + what);
  }

  /// The text from `column` to the end of the line's meaningful part, trimmed.
  std::string rest_from(int column) const {
    std::string rest =
        line_->text.substr(static_cast<std::size_t>(column - 1), end_column_ - column);
    while (!rest.empty() && (rest.back() == ' ' || rest.back() == '\t')) rest.pop_back();
    return rest;
  }

  SourcePlace place(int column) const { return SourcePlace{line_->file, line_->line, column, ""}; }

  /// A reader of the rest of the line, from the next piece on.
  LineReader from_here() const { return LineReader(line_, peek().column); }

 private:
  void cut(int first_column) {
    const std::string& text = line_->text;
    std::size_t i = static_cast<std::size_t>(first_column - 1);
    while (i < text.size()) {
      const char c = text[i];
      if (c == '#') break;
      if (c == ' ' || c == '\t' || c == '\r') {
        ++i;
        continue;
      }
      const int column = static_cast<int>(i) + 1;
      if (c == ':' || c == '?') {
        pieces_.push_back(
            {c == ':' ? Piece::Kind::kColon : Piece::Kind::kQuestion, std::string(1, c), column});
        ++i;
        continue;
      }
      if (!word_char(c)) {
        // Any other character (a whole UTF-8 sequence): the event grammar rejects it where it
        // stands, while a clause question hands it on to the goal language's parser.
        std::size_t end = i + 1;
        while (end < text.size() && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) ++end;
        pieces_.push_back({Piece::Kind::kSymbol, text.substr(i, end - i), column});
        i = end;
        continue;
      }
      std::size_t end = i;
      while (end < text.size() && word_char(text[end])) ++end;
      pieces_.push_back({Piece::Kind::kWord, text.substr(i, end - i), column});
      i = end;
    }
    end_column_ = static_cast<int>(i) + 1;
    pieces_.push_back({Piece::Kind::kEnd, "", end_column_});
  }

  std::shared_ptr<const ScriptLine> line_;  // shared with the names read from it
  std::vector<Piece> pieces_;
  std::size_t next_ = 0;
  int end_column_ = 1;
};

std::string join_words(const LineReader& reader, int from_column) {
  std::istringstream words(reader.rest_from(from_column));
  std::string word, joined;
  while (words >> word) joined += (joined.empty() ? "" : " ") + word;
  return joined;
}

Event parse_event(LineReader& reader) {
  Event event;
  const int start = reader.peek().column;
  event.place = reader.place(start);
  event.actor = reader.name("an agent or object name", "");
  const Piece verb = reader.peek();
  if (verb.kind != Piece::Kind::kWord) {
    reader.fail(verb.column, "expected an event after " + quoted(event.actor.name) +
                                 " (enters, exits, goes to, is in, moves, picks up, puts, opens, "
                                 "closes), found " +
                                 LineReader::describe(verb));
  }
  reader.take();
  if (verb.text == "enters" || verb.text == "exits") {
    event.kind = verb.text == "enters" ? Event::Kind::kEnters : Event::Kind::kExits;
    event.region = reader.name("a region name", verb.text);
    if (event.kind == Event::Kind::kExits && reader.peek_word("to")) {
      reader.take();
      event.to = reader.name("a region name", "to");
    }
  } else if (verb.text == "goes") {
    event.kind = Event::Kind::kGoesTo;
    reader.keyword("to", "goes");
    event.region = reader.name("a region name", "to");
  } else if (verb.text == "opens" || verb.text == "closes") {
    event.kind = verb.text == "opens" ? Event::Kind::kOpens : Event::Kind::kCloses;
    event.door = reader.name("a door name", verb.text);
  } else if (verb.text == "is") {
    event.kind = Event::Kind::kIsIn;
    reader.keyword("in", "is");
    event.region = reader.name("a region name", "in");
  } else if (verb.text == "moves") {
    event.kind = Event::Kind::kMoves;
    event.object = reader.name("an object name", "moves");
    reader.keyword("to", "moves " + event.object.name);
    event.region = reader.name("a region name", "to");
  } else if (verb.text == "picks") {
    event.kind = Event::Kind::kPicksUp;
    reader.keyword("up", "picks");
    event.object = reader.name("an object name", "up");
  } else if (verb.text == "puts") {
    event.kind = Event::Kind::kPutsIn;
    event.object = reader.name("an object name", "puts");
    reader.keyword("in", "puts " + event.object.name);
    event.region = reader.name("a region name", "in");
  } else {
    reader.fail(verb.column, "unknown event " + quoted(verb.text) +
                                 " (expected enters, exits, goes to, is in, moves, picks up, "
                                 "puts, opens or closes)" +
                                 did_you_mean(verb.text, event_verbs()));
  }
  reader.finish("the event");
  event.text = join_words(reader, start);
  return event;
}

// The moment of a question about the past: `at the beginning`, `when EVENT`, `at line N`,
// `at SECONDS`; `after` names what it follows, for messages.
void parse_moment(LineReader& reader, Question& question, const std::string& after) {
  question.when_place = reader.place(reader.peek().column);
  if (reader.peek_word("when")) {
    reader.take();
    if (reader.at_end()) reader.fail(reader.peek().column, "expected an event after `when`");
    LineReader event_reader = reader.from_here();
    const Event event = parse_event(event_reader);
    question.when = Question::When::kEvent;
    question.when_event = event.text;
    return;
  }
  if (!reader.peek_word("at")) {
    reader.fail(reader.peek().column, "expected `at` or `when` after " + quoted(after) +
                                          " (a question about the past says when), found " +
                                          LineReader::describe(reader.peek()));
  }
  reader.take();
  if (reader.peek_word("the")) {
    reader.take();
    if (!reader.peek_word("beginning") && !reader.peek_word("start")) {
      reader.fail(reader.peek().column, "expected `beginning` after `at the`, found " +
                                            LineReader::describe(reader.peek()));
    }
    reader.take();
    question.when = Question::When::kBeginning;
  } else if (reader.peek_word("line")) {
    reader.take();
    const Piece number = reader.peek();
    const std::optional<double> read =
        number.kind == Piece::Kind::kWord ? parse_decimal(number.text) : std::nullopt;
    if (!read || *read < 1 || *read > 1e7 || std::floor(*read) != *read) {
      reader.fail(number.column,
                  "expected a line number after `at line`, found " + LineReader::describe(number));
    }
    reader.take();
    question.when = Question::When::kLine;
    question.when_line = static_cast<int>(*read);
  } else {
    const Piece time = reader.peek();
    const std::optional<double> read =
        time.kind == Piece::Kind::kWord ? parse_decimal(time.text) : std::nullopt;
    if (!read || *read < 0 || *read > 1e6) {
      reader.fail(time.column,
                  "expected `the beginning`, `line N` or a time in seconds (0 to 1000000) after "
                  "`at`, found " +
                      LineReader::describe(time));
    }
    reader.take();
    if (reader.peek_word("s")) reader.take();
    question.when = Question::When::kTime;
    question.when_seconds = *read;
  }
  reader.finish("the question");
}

Question parse_where(LineReader& reader, Question question) {
  reader.keyword("where", "?");
  if (reader.peek_word("is")) {
    reader.take();
    question.object = reader.name("an object or agent name", "is");
    reader.finish("the question");
    return question;
  }
  if (reader.peek_word("was")) {
    reader.take();
    question.object = reader.name("an object or agent name", "was");
    parse_moment(reader, question, question.object.name);
    return question;
  }
  const bool past = reader.peek_word("did");
  if (!reader.peek_word("does") && !past) {
    reader.fail(reader.peek().column,
                "expected `is`, `was`, `does` or `did` after `where`, found " +
                    LineReader::describe(reader.peek()));
  }
  reader.take();
  const std::string helper = past ? "did" : "does";
  question.path.push_back(reader.name("an agent name", helper));
  reader.keyword("think", helper + " " + question.path.back().name);
  const char* verb = past ? "was" : "is";
  const char* thinking = past ? "thought" : "thinks";
  for (;;) {
    NameRef name =
        reader.name("an agent or object name",
                    question.path.size() == 1 ? std::string("think") : std::string(thinking));
    if (reader.peek_word(verb)) {
      reader.take();
      question.object = std::move(name);
      if (past) {
        parse_moment(reader, question, question.object.name);
      } else {
        reader.finish("the question");
      }
      return question;
    }
    if (!reader.peek_word(thinking)) {
      reader.fail(reader.peek().column, "expected " + quoted(thinking) + " or " + quoted(verb) +
                                            " after " + quoted(name.name) + ", found " +
                                            LineReader::describe(reader.peek()));
    }
    reader.take();
    question.path.push_back(std::move(name));
    if (static_cast<int>(question.path.size()) > kMaxClauseDepth) {
      reader.fail(reader.peek().column,
                  "the question goes more than " + std::to_string(kMaxClauseDepth) + " minds deep");
    }
  }
}

Question parse_question_at(LineReader& reader) {
  Question question;
  if (reader.at_end()) reader.fail(reader.peek().column, "expected a question after `?`");
  const int column = reader.peek().column;
  question.place = reader.place(column);
  question.source_line = reader.text();
  question.text = join_words(reader, column);
  if (reader.peek_word("where")) {
    question.kind = Question::Kind::kWhere;
    return parse_where(reader, std::move(question));
  }
  question.kind = Question::Kind::kClause;
  const std::string clause_text = reader.rest_from(column);
  question.clause = parse_clause(clause_text, question.place, reader.text());
  return question;
}

}  // namespace

NameRef::NameRef(std::string name, const SourcePlace& place, std::string source_line)
    : NameRef(std::move(name), place.column,
              std::make_shared<const ScriptLine>(
                  ScriptLine{place.file, place.line, std::move(source_line)})) {}

SourcePlace NameRef::place() const {
  return line ? SourcePlace{line->file, line->line, column, ""} : SourcePlace{"", 0, column, ""};
}

const std::string& NameRef::source_line() const {
  static const std::string kNone;
  return line ? line->text : kNone;
}

Question parse_question(const std::string& text, const SourcePlace& start,
                        const std::string& source_line) {
  // Place the question inside its line so columns and carets come out right.
  const std::string line = source_line.empty() ? text : source_line;
  int first_column = start.column > 0 ? start.column : 1;
  if (source_line.empty()) first_column = 1;
  LineReader reader(start.file, start.line > 0 ? start.line : 1, line, first_column);
  return parse_question_at(reader);
}

EventScript parse_event_script(const std::string& text, const std::string& filename) {
  EventScript script;
  script.file = filename;
  // One check for every line-based format: UTF-8, no NUL or other control character, no lone
  // carriage return; a byte-order mark at the start is skipped (columns count after it).
  require_clean_text(text, filename);
  std::vector<std::string> lines = split_lines(text);
  if (bom_length(text) > 0) lines[0].erase(0, bom_length(text));
  // Events are large values: grown one by one, the vector's reallocations dominated long
  // scripts. Reserved once, bounded by the cap (a file of empty lines reserves little).
  script.events.reserve(std::min(lines.size(), static_cast<std::size_t>(kMaxScriptItems)));
  std::optional<double> last_time;
  for (std::size_t l = 0; l < lines.size(); ++l) {
    LineReader reader(filename, static_cast<int>(l) + 1, lines[l], 1);
    if (reader.at_end()) continue;
    if (script.items.size() >= static_cast<std::size_t>(kMaxScriptItems)) {
      reader.fail(reader.peek().column, "the script holds more than " +
                                            std::to_string(kMaxScriptItems) +
                                            " events and questions");
    }
    if (reader.peek().kind == Piece::Kind::kQuestion) {
      reader.take();
      script.questions.push_back(parse_question_at(reader));
      script.items.push_back({true, static_cast<int>(script.questions.size()) - 1});
      continue;
    }
    std::optional<double> at;
    if (reader.peek_word("at")) {
      reader.take();
      const Piece time = reader.peek();
      const std::optional<double> read =
          time.kind == Piece::Kind::kWord ? parse_decimal(time.text) : std::nullopt;
      const double seconds = read ? *read : NAN;
      if (!read || seconds < 0 || seconds > 1e6) {
        const std::string why =
            time.kind == Piece::Kind::kWord && !read ? " (" + decimal_problem(time.text) + ")" : "";
        reader.fail(time.column, "expected a time in seconds (0 to 1000000) after `at`, found " +
                                     LineReader::describe(time) + why);
      }
      if (last_time && seconds < *last_time) {
        std::ostringstream message;
        message << "time " << time.text << " is before the time of an earlier event (" << *last_time
                << " s)";
        reader.fail(time.column, message.str());
      }
      reader.take();
      if (reader.peek().kind != Piece::Kind::kColon) {
        reader.fail(reader.peek().column, "expected `:` after " + quoted("at " + time.text) +
                                              ", found " + LineReader::describe(reader.peek()));
      }
      reader.take();
      if (reader.peek().kind == Piece::Kind::kQuestion) {
        reader.fail(reader.peek().column,
                    "a question takes no time: it is asked when the events before it are done");
      }
      if (reader.at_end()) {
        reader.fail(reader.peek().column,
                    "expected an event after " + quoted("at " + time.text + ":"));
      }
      at = seconds;
      last_time = seconds;
    }
    Event event = parse_event(reader);
    event.at_seconds = at;
    script.events.push_back(std::move(event));
    script.items.push_back({false, static_cast<int>(script.events.size()) - 1});
  }
  return script;
}

EventScript load_event_script(const std::string& path) {
  return parse_event_script(read_input_file(path, "the event script"), path);
}

}  // namespace selfsim
