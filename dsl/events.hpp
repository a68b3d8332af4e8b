// Event scripts for the observer mode: scripted happenings and the questions asked about them.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dsl/ast.hpp"
#include "dsl/diagnostics.hpp"

namespace selfsim {

/// A line of a script: its file, number and text, held once for every name read from it.
struct ScriptLine {
  std::string file;
  int line = 0;
  std::string text;
};

/// A name as written in a script, with its place (names are resolved against a scene later).
struct NameRef {
  std::string name;
  int column = 0;                          ///< in its line (0: unplaced)
  std::shared_ptr<const ScriptLine> line;  ///< the line it is on (null: unplaced)

  NameRef() = default;
  NameRef(std::string name, int column, std::shared_ptr<const ScriptLine> line)
      : name(std::move(name)), column(column), line(std::move(line)) {}
  /// A name at `place` (its file, line and column) on the line `source_line`.
  NameRef(std::string name, const SourcePlace& place, std::string source_line);

  /// Where the name is (file, line and column; zeros and empty when unplaced).
  SourcePlace place() const;
  /// The whole line, for carets in later diagnostics ("" when unplaced).
  const std::string& source_line() const;
};

/// One scripted happening.
struct Event {
  enum class Kind {
    kEnters,   ///< `A enters REGION`: A walks into the region
    kExits,    ///< `A exits REGION [to PLACE]`: A walks out through a door, to the space outside
    kGoesTo,   ///< `A goes to PLACE`: A walks to its place in any region
    kOpens,    ///< `A opens DOOR`: A walks to the door and opens it
    kCloses,   ///< `A closes DOOR`: A walks to the door and closes it
    kIsIn,     ///< `X is in REGION`: object or agent X is placed there at once
    kMoves,    ///< `A moves O to REGION`: A walks to O, picks it up, carries it there, puts it
    kPicksUp,  ///< `A picks up O`: A walks to O and takes it in a free hand
    kPutsIn,   ///< `A puts O in REGION`: A carries O (held) to the region and puts it there
  };
  Kind kind = Kind::kEnters;
  NameRef actor;                     ///< the agent (kIsIn: the object or agent placed)
  NameRef object;                    ///< kMoves, kPicksUp, kPutsIn
  NameRef region;                    ///< every kind but kPicksUp, kOpens and kCloses
  NameRef to;                        ///< kExits with `to PLACE`: where A goes (else: empty)
  NameRef door;                      ///< kOpens, kCloses
  std::optional<double> at_seconds;  ///< `at 4.5:`: when it starts (else: after the one before)
  SourcePlace place;                 ///< where the event's first word is
  std::string text;                  ///< the event as written, without time or comment
};

/// A question about the minds.
struct Question {
  enum class Kind {
    kWhere,   ///< `where is O`, `where does A think [B thinks ...] O is`
    kClause,  ///< any clause of the goal language, answered yes / no
  };
  Kind kind = Kind::kWhere;
  /// kWhere: the moment asked about (`where was O at the beginning`, `... when EVENT`,
  /// `... at line N`, `... at SECONDS`), or now.
  enum class When { kNow, kBeginning, kEvent, kLine, kTime };
  std::vector<NameRef> path;  ///< kWhere: the agents whose thoughts, outermost first
  NameRef object;             ///< kWhere
  When when = When::kNow;
  std::string when_event;   ///< kEvent: the event's words, as a script's Event::text has them
  int when_line = 0;        ///< kLine: a line of the script holding an event
  double when_seconds = 0;  ///< kTime: seconds on the replay's clock
  SourcePlace when_place;   ///< where the moment is written, for messages
  ClausePtr clause;         ///< kClause
  std::string text;         ///< the question as written, without `?`, trimmed
  SourcePlace place;        ///< where the question's text begins
  std::string source_line;
};

/// One line of a script that does something: an event or a question, in script order.
struct ScriptItem {
  bool is_question = false;
  int index = 0;  ///< into EventScript::events or EventScript::questions
};

/// A parsed event script.
struct EventScript {
  std::string file;
  std::vector<Event> events;
  std::vector<Question> questions;
  std::vector<ScriptItem> items;
};

/// The most events and questions an event script may hold: the line past it is an error.
inline constexpr int kMaxScriptItems = 100000;

/// Parses the text of an event script; throws InputError (`FILE:LINE:COL: error: ...`, the
/// line and a caret, "did you mean" for misspelt words) on any malformed line.
EventScript parse_event_script(const std::string& text, const std::string& filename);

/// Reads and parses an event script file (a missing file or bytes that are not UTF-8 are
/// InputErrors too).
EventScript load_event_script(const std::string& path);

/// Parses one question (without `?`), e.g. from the command line's `--ask`; `start` places it.
Question parse_question(const std::string& text, const SourcePlace& start,
                        const std::string& source_line = "");

}  // namespace selfsim
