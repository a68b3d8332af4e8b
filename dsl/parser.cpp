// The recursive-descent parser of goal files and clauses, with its diagnostics.
#include "dsl/parser.hpp"

#include <algorithm>
#include <cstdio>
#include <deque>
#include <map>

#include "dsl/input_file.hpp"
#include "dsl/lexer.hpp"
#include "dsl/names.hpp"
#include "dsl/printer.hpp"

namespace selfsim {

namespace {

const std::vector<std::string> kModalities = {"finally", "eventually", "always", "never"};
const std::vector<std::string> kVerbs = {"knows", "believes", "sees", "not-sees"};
const std::vector<std::string> kRelations = {"in", "carries", "near"};
const std::vector<std::string> kKinds = {"human", "robot", "agent"};
const std::vector<std::string> kOperators = {"not", "and", "or"};
const std::vector<std::string> kSpecifierWords = {"me", "self", "every", "some"};

bool among(const std::string& word, const std::vector<std::string>& words) {
  return std::find(words.begin(), words.end(), word) != words.end();
}

bool reserved(const std::string& word) {
  return word == "goals" || among(word, kModalities) || among(word, kVerbs) ||
         among(word, kRelations) || among(word, kOperators) || among(word, kSpecifierWords);
}

}  // namespace

bool is_reserved_word(const std::string& word) { return reserved(word); }

namespace {

bool is_word(const Token& token, const std::string& word) {
  return token.kind == TokenKind::kWord && token.text == word;
}

bool is_word_among(const Token& token, const std::vector<std::string>& words) {
  return token.kind == TokenKind::kWord && among(token.text, words);
}

// A word that may stand as a fact argument or the object of `sees`: a name, `me` or `self`.
bool is_term(const Token& token) {
  return token.kind == TokenKind::kWord &&
         (token.text == "me" || token.text == "self" || !reserved(token.text));
}

std::string quoted_list(const std::vector<std::string>& words) {
  std::string text;
  for (const std::string& word : words) text += (text.empty() ? "`" : ", `") + word + "`";
  return text;
}

const std::string& verbs_and_relations() {
  static const std::string text =
      "a verb (" + quoted_list(kVerbs) + ") or a relation (" + quoted_list(kRelations) + ")";
  return text;
}

class Parser {
 public:
  Parser(const std::string& text, std::string file, SourcePlace start, std::string start_line,
         std::string end_name)
      : text_(text),
        lexer_(text),
        file_(std::move(file)),
        start_(std::move(start)),
        start_line_(std::move(start_line)),
        end_name_(std::move(end_name)) {
    // The one check every line-based format shares (UTF-8, control characters, lone carriage
    // returns), placed in this text's own coordinates.
    const TextProblem problem = find_text_problem(text);
    if (problem.found()) {
      const SourcePlace place = place_at_byte(file_, text, problem.byte);
      int column = place.column;
      // Columns count from after a byte order mark, as the lexer counts them.
      if (place.line == 1) column -= static_cast<int>(bom_length(text));
      fail_at(place.line, column, problem.message);
    }
  }

  GoalFile goal_file() {
    GoalFile result;
    result.file = file_;
    std::map<std::string, SourcePlace> defined;
    for (;;) {
      skip_separators();
      const Token& token = peek();
      if (token.kind == TokenKind::kEnd) break;
      if (is_word(token, "goals")) {
        GoalSet set = goal_set();
        const auto [it, fresh] = defined.emplace(set.name, set.place);
        if (!fresh) {
          fail_place(set.place, "goal set `" + set.name + "` is defined twice (first at line " +
                                    std::to_string(it->second.line) + ")");
        }
        result.sets.push_back(std::move(set));
      } else if (token.kind == TokenKind::kRightBrace) {
        fail(token, "unexpected `}`: no goal set is open");
      } else if (token.kind == TokenKind::kWord && !did_you_mean(token.text, {"goals"}).empty()) {
        fail(token, "unknown word " + quoted(token.text) + did_you_mean(token.text, {"goals"}));
      } else {
        fail(token, "expected a goal set (`goals NAME { ... }`), found " + describe_token(token));
      }
    }
    if (result.sets.empty()) fail_at(1, 1, "the file holds no goal sets");
    return result;
  }

  ClausePtr single_clause() {
    while (peek().kind == TokenKind::kNewline) take();
    if (is_word_among(peek(), kModalities)) {
      fail(peek(), "a modality may only begin a goal statement, not a clause");
    }
    ClausePtr clause = disjunction(0);
    while (peek().kind == TokenKind::kNewline) take();
    if (peek().kind != TokenKind::kEnd) expect_clause_end(peek(), end_name_);
    return clause;
  }

 private:
  // Tokens are lexed as the parser looks at them: memory does not grow with the input.
  const Token& peek(std::size_t ahead = 0) {
    for (std::size_t i = 0;; ++i) {
      while (i >= ahead_.size()) {
        // Inside parentheses a line end means nothing: never kept, however many there are.
        Token token = lexer_.next();
        const bool dropped = token.kind == TokenKind::kNewline && paren_depth_ > 0;
        dropped ? void(++position_) : ahead_.push_back(std::move(token));
      }
      const Token& token = ahead_[i];
      if (token.kind == TokenKind::kError) fail(token, token.text);
      if (token.kind == TokenKind::kNewline && paren_depth_ > 0) continue;
      if (token.kind == TokenKind::kEnd || ahead == 0) return token;
      --ahead;
    }
  }

  Token take() {
    const Token& token = peek();
    last_ = token;
    std::size_t count = 0;  // the line ends skipped inside parentheses go with it
    while (&ahead_[count] != &token) ++count;
    if (last_.kind != TokenKind::kEnd) ++count;  // the end of the text is never taken
    ahead_.erase(ahead_.begin(), ahead_.begin() + static_cast<std::ptrdiff_t>(count));
    position_ += count;
    return last_;
  }

  void skip_separators() {
    while (peek().kind == TokenKind::kNewline || peek().kind == TokenKind::kSemicolon) take();
  }

  SourcePlace place_of(int line, int column) const {
    SourcePlace place;
    place.file = file_;
    place.line = start_.line > 0 ? start_.line + line - 1 : line;
    place.column = line == 1 && start_.column > 0 ? start_.column + column - 1 : column;
    return place;
  }

  SourcePlace place_of(const Token& token) const { return place_of(token.line, token.column); }

  [[noreturn]] void fail_at(int line, int column, const std::string& message) const {
    std::string source = line_of_text(text_, line);
    if (line == 1 && start_.column > 1) {
      source = start_line_.empty() ? std::string(start_.column - 1, ' ') + source : start_line_;
    }
    throw InputError({place_of(line, column), message, source});
  }

  [[noreturn]] void fail(const Token& token, const std::string& message) const {
    fail_at(token.line, token.column, message);
  }

  // Fails at a place already translated to the file (such as a goal set's).
  [[noreturn]] void fail_place(const SourcePlace& place, const std::string& message) const {
    const int line = start_.line > 0 ? place.line - start_.line + 1 : place.line;
    const int column =
        line == 1 && start_.column > 0 ? place.column - start_.column + 1 : place.column;
    fail_at(line, column, message);
  }

  std::string describe_token(const Token& token) const {
    return token.kind == TokenKind::kEnd ? end_name_ : describe(token);
  }

  GoalSet goal_set() {
    take();  // `goals`
    const Token name = peek();
    if (name.kind != TokenKind::kWord) {
      fail(name, "expected the goal set's name after `goals`, found " + describe_token(name));
    }
    if (reserved(name.text)) {
      fail(name, "`" + name.text + "` is a reserved word and cannot name a goal set");
    }
    take();
    GoalSet set;
    set.name = name.text;
    set.place = place_of(name);
    while (peek().kind == TokenKind::kNewline) take();
    const Token brace = peek();
    if (brace.kind != TokenKind::kLeftBrace) {
      fail(brace, "expected `{` after `goals " + name.text + "`, found " + describe_token(brace));
    }
    take();
    const std::string unterminated =
        "unterminated goal set `" + name.text + "`: this `{` has no matching `}`";
    for (;;) {
      skip_separators();
      const Token& token = peek();
      if (token.kind == TokenKind::kRightBrace) break;
      if (token.kind == TokenKind::kEnd) fail(brace, unterminated);
      if (is_word(token, "goals")) {
        fail(brace, unterminated + " before the next `goals` (line " +
                        std::to_string(place_of(token).line) + ")");
      }
      set.goals.push_back(statement());
    }
    take();  // `}`
    return set;
  }

  Goal statement() {
    const Token first = peek();
    statement_start_ = position_;
    Goal goal;
    goal.place = place_of(first);
    if (is_word_among(first, kModalities)) {
      take();
      goal.modality = static_cast<Modality>(
          std::find(kModalities.begin(), kModalities.end(), first.text) - kModalities.begin());
      goal.explicit_modality = true;
      const Token& second = peek();
      if (is_word_among(second, kModalities)) {
        fail(second, "modality given twice: `" + second.text + "` after `" + first.text + "`");
      }
    }
    ClausePtr clause = disjunction(0);
    const Token& end = peek();
    if (end.kind != TokenKind::kNewline && end.kind != TokenKind::kSemicolon &&
        end.kind != TokenKind::kRightBrace && end.kind != TokenKind::kEnd) {
      expect_clause_end(end, "a new line, `;` or `}`");
    }
    if (!goal.explicit_modality) goal.modality = default_modality(*clause);
    // `never S not-sees C` reads "S never sees C" (see docs/dsl.md, "never and not-sees").
    if (goal.modality == Modality::kNever && clause->kind == Clause::Kind::kAttitude &&
        clause->attitude == AttitudeKind::kNotSees) {
      auto seeing = std::make_shared<Clause>(*clause);
      seeing->attitude = AttitudeKind::kSees;
      // "every human never sees" is "never does some human see", and the other way round.
      const auto flip = [](Specifier& specifier) {
        if (specifier.kind == Specifier::Kind::kEvery) {
          specifier.kind = Specifier::Kind::kSome;
        } else if (specifier.kind == Specifier::Kind::kSome) {
          specifier.kind = Specifier::Kind::kEvery;
        }
      };
      flip(seeing->agent);
      clause = seeing;
    }
    goal.clause = clause;
    goal.text = to_string(goal.modality) + " " + canonical(*clause);
    return goal;
  }

  [[noreturn]] void expect_clause_end(const Token& token, const std::string& expected) {
    if (token.kind == TokenKind::kRightParen) fail(token, "unexpected `)`: no `(` is open");
    if (token.kind == TokenKind::kWord && !reserved(token.text)) {
      const std::string suggestion = did_you_mean(token.text, {"and", "or"});
      if (!suggestion.empty() && token.text.size() > 1) {
        fail(token, "unknown word " + quoted(token.text) + suggestion);
      }
    }
    fail(token, "expected `and`, `or` or " + expected + " after the clause, found " +
                    describe_token(token));
  }

  ClausePtr disjunction(int depth) { return chain(depth, "or", Clause::Kind::kOr); }

  // `first OP second OP ...`: a conjunction of unaries, or a disjunction of conjunctions.
  ClausePtr chain(int depth, const std::string& op, Clause::Kind kind) {
    const auto operand = [&] {
      return kind == Clause::Kind::kOr ? chain(depth, "and", Clause::Kind::kAnd) : unary(depth);
    };
    ClausePtr first = operand();
    if (!is_word(peek(), op)) return first;
    auto node = std::make_shared<Clause>();
    node->kind = kind;
    node->place = first->place;
    node->operands.push_back(first);
    while (is_word(peek(), op)) {
      take();
      node->operands.push_back(operand());
    }
    return node;
  }

  ClausePtr unary(int depth) {
    if (depth > kMaxClauseDepth) {
      fail(peek(), "the clause is nested too deeply (more than " + std::to_string(kMaxClauseDepth) +
                       " levels)");
    }
    if (!is_word(peek(), "not")) return primary(depth);
    const Token word = take();
    auto node = std::make_shared<Clause>();
    node->kind = Clause::Kind::kNot;
    node->place = place_of(word);
    node->inner = unary(depth + 1);
    return node;
  }

  ClausePtr primary(int depth) {
    const Token token = peek();
    if (token.kind == TokenKind::kLeftParen) {
      take();
      ++paren_depth_;
      ClausePtr inner = disjunction(depth + 1);
      const Token& close = peek();
      if (close.kind != TokenKind::kRightParen) {
        const SourcePlace at = place_of(close);
        fail(token, "unclosed `(`: expected `)` before " + describe_token(close) + " at line " +
                        std::to_string(at.line) + ", column " + std::to_string(at.column));
      }
      take();
      --paren_depth_;
      return inner;
    }
    if (token.kind != TokenKind::kWord) {
      const std::string after =
          last_.kind == TokenKind::kEnd ? "" : " after " + describe_token(last_);
      fail(token,
           "missing operand: expected a clause" + after + ", found " + describe_token(token));
    }
    const std::string& word = token.text;
    if (among(word, kModalities)) {
      fail(token, "a modality may only begin a goal statement, not stand inside a clause");
    }
    if (word == "and" || word == "or") fail(token, "missing operand before `" + word + "`");
    if (among(word, kVerbs)) fail(token, "missing the agent before `" + word + "`");
    if (among(word, kRelations)) fail(token, "missing operand before `" + word + "`");
    if (word == "goals") fail(token, "`goals` may only begin a goal set");
    if (word == "every" || word == "some") return quantified(depth);
    const Token& next = peek(1);
    if (is_word_among(next, kVerbs)) {
      take();
      Specifier agent;
      agent.kind = word == "me" || word == "self" ? Specifier::Kind::kMe : Specifier::Kind::kName;
      if (agent.kind == Specifier::Kind::kName) agent.name = word;
      agent.place = place_of(token);
      return attitude(agent, depth);
    }
    if (is_word_among(next, kRelations)) return fact();
    if (next.kind == TokenKind::kWord && position_ == statement_start_) {
      const std::string modality = did_you_mean(word, kModalities);
      if (!modality.empty()) {
        fail(token, "unknown word " + quoted(word) + modality);
      }
    }
    if (next.kind == TokenKind::kWord && !reserved(next.text)) {
      std::vector<std::string> words = kVerbs;
      words.insert(words.end(), kRelations.begin(), kRelations.end());
      const std::string suggestion = did_you_mean(next.text, words);
      if (!suggestion.empty()) {
        fail(next, "unknown word " + quoted(next.text) + suggestion);
      }
    }
    fail(next, "expected " + verbs_and_relations() + " after `" + word + "`, found " +
                   describe_token(next));
  }

  ClausePtr quantified(int depth) {
    const Token quantifier = take();
    const Token kind = peek();
    if (kind.kind != TokenKind::kWord || !among(kind.text, kKinds)) {
      const std::string suggestion =
          kind.kind == TokenKind::kWord ? did_you_mean(kind.text, kKinds) : "";
      if (!suggestion.empty()) {
        fail(kind, "unknown kind of agent " + quoted(kind.text) + suggestion);
      }
      fail(kind, "expected a kind of agent (" + quoted_list(kKinds) + ") after `" +
                     quantifier.text + "`, found " + describe_token(kind));
    }
    take();
    Specifier agent;
    agent.kind = quantifier.text == "every" ? Specifier::Kind::kEvery : Specifier::Kind::kSome;
    agent.agent_kind =
        static_cast<AgentKind>(std::find(kKinds.begin(), kKinds.end(), kind.text) - kKinds.begin());
    agent.place = place_of(quantifier);
    const Token& verb = peek();
    if (!is_word_among(verb, kVerbs)) {
      const std::string suggestion =
          verb.kind == TokenKind::kWord ? did_you_mean(verb.text, kVerbs) : "";
      if (!suggestion.empty() && !reserved(verb.text)) {
        fail(verb, "unknown word " + quoted(verb.text) + suggestion);
      }
      fail(verb, "expected a verb (" + quoted_list(kVerbs) + ") after `" + agent.text() +
                     "`, found " + describe_token(verb));
    }
    return attitude(agent, depth);
  }

  ClausePtr attitude(const Specifier& agent, int depth) {
    const Token verb = take();
    auto node = std::make_shared<Clause>();
    node->kind = Clause::Kind::kAttitude;
    node->place = agent.place;
    node->attitude = static_cast<AttitudeKind>(std::find(kVerbs.begin(), kVerbs.end(), verb.text) -
                                               kVerbs.begin());
    node->agent = agent;
    const Token operand = peek();
    if (is_term(operand) && ends_clause(peek(1))) {
      if (node->attitude == AttitudeKind::kKnows || node->attitude == AttitudeKind::kBelieves) {
        fail(operand, "`" + verb.text + "` takes a clause, not a bare name: say what of `" +
                          operand.text + "` (such as `" + operand.text +
                          " in REGION`); only `sees` and `not-sees` take an object");
      }
      node->object = term(take());
      return node;
    }
    node->inner = unary(depth + 1);
    return node;
  }

  bool ends_clause(const Token& token) const {
    switch (token.kind) {
      case TokenKind::kNewline:
      case TokenKind::kSemicolon:
      case TokenKind::kRightParen:
      case TokenKind::kRightBrace:
      case TokenKind::kEnd:
        return true;
      default:
        return token.text == "and" || token.text == "or";
    }
  }

  ClausePtr fact() {
    auto node = std::make_shared<Clause>();
    node->kind = Clause::Kind::kFact;
    node->args.push_back(term(take()));
    node->place = node->args.front().place;
    const Token relation = take();
    node->relation = static_cast<Relation>(
        std::find(kRelations.begin(), kRelations.end(), relation.text) - kRelations.begin());
    const Token right = peek();
    if (!is_term(right)) {
      fail(right, "missing operand: expected a name after `" + relation.text + "`, found " +
                      describe_token(right));
    }
    node->args.push_back(term(take()));
    return node;
  }

  Term term(const Token& token) const {
    Term result;
    result.kind = token.text == "me" || token.text == "self" ? Term::Kind::kMe : Term::Kind::kName;
    if (result.kind == Term::Kind::kName) result.name = token.text;
    result.place = place_of(token);
    return result;
  }

  const std::string& text_;  // the caller's: it outlives the parser
  Lexer lexer_;
  std::deque<Token> ahead_;  // the tokens lexed and not yet taken
  std::string file_;
  SourcePlace start_;         // where the text begins in its file
  std::string start_line_;    // the whole first source line, when the text is part of it
  std::string end_name_;      // how the end of the text is called in messages
  std::size_t position_ = 0;  // tokens taken (and line ends skipped) so far
  std::size_t statement_start_ = static_cast<std::size_t>(-1);
  int paren_depth_ = 0;
  Token last_;  // the token taken last, for "expected a clause after `and`"
};

}  // namespace

GoalFile parse_goal_file(std::string&& text, const std::string& filename) {
  if (text.empty()) throw InputError({{filename, 1, 1, ""}, "the file is empty", ""});
  GoalFile file = Parser(text, filename, SourcePlace{}, "", "the end of the file").goal_file();
  file.source = std::move(text);
  return file;
}

ClausePtr parse_clause(const std::string& text, const SourcePlace& start,
                       const std::string& start_line) {
  SourcePlace origin = start;
  if (origin.line <= 0) origin.line = 1;
  if (origin.column <= 0) origin.column = 1;
  return Parser(text, start.file, origin, start_line, "the end of the clause").single_clause();
}

}  // namespace selfsim
