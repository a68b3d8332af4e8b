// The recursive-descent parser of goal files and clauses, with its diagnostics.
#include "dsl/parser.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <limits>
#include <map>
#include <memory>

#include "dsl/clause_builder.hpp"
#include "dsl/goal_words.hpp"
#include "dsl/input_file.hpp"
#include "dsl/lexer.hpp"
#include "dsl/names.hpp"

namespace selfsim {

using namespace goal_words;

bool is_reserved_word(const std::string& word) { return reserved(word); }

namespace {

class Parser {
 public:
  Parser(std::shared_ptr<ClauseTree> tree, SourcePlace start, std::string start_line,
         std::string end_name)
      : tree_(std::move(tree)),
        text_(tree_->text),
        lexer_(text_),
        file_(tree_->file),
        start_(std::move(start)),
        start_line_(std::move(start_line)),
        end_name_(std::move(end_name)) {
    // The one check every line-based format shares (UTF-8, control characters, lone carriage
    // returns), placed in this text's own coordinates.
    const TextProblem problem = find_text_problem(text_);
    if (problem.found()) {
      const SourcePlace place = place_at_byte(file_, text_, problem.byte);
      int column = place.column;
      // Columns count from after a byte order mark, as the lexer counts them.
      if (place.line == 1) column -= static_cast<int>(bom_length(text_));
      fail_at(place.line, column, problem.message);
    }
    // Nodes keep byte offsets, lines and columns in 32 bits.
    if (text_.size() >= std::numeric_limits<std::uint32_t>::max()) {
      fail_at(1, 1, "the text is larger than 4 GiB");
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
    result.tree = tree_;
    return result;
  }

  ClausePtr single_clause() {
    while (peek().kind == TokenKind::kNewline) take();
    if (is_word_among(peek(), kModalities)) {
      fail(peek(), "a modality may only begin a goal statement, not a clause");
    }
    const std::size_t clause = disjunction(0);
    while (peek().kind == TokenKind::kNewline) take();
    if (peek().kind != TokenKind::kEnd) expect_clause_end(peek(), end_name_);
    return pointer_to(clause);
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

  // A new node of `kind` where `token` stands (in file coordinates); returns its index.
  std::size_t add_node(Clause::Kind kind, const Token& token) {
    const int line = start_.line > 0 ? start_.line + token.line - 1 : token.line;
    const int column =
        token.line == 1 && start_.column > 0 ? start_.column + token.column - 1 : token.column;
    tree_->nodes.push_back(ClauseBuilder::node(*tree_, kind, token.offset, line, column));
    return tree_->nodes.size() - 1;
  }

  Clause& node(std::size_t index) { return tree_->nodes[index]; }

  // The shared pointer to node `index`, which keeps the whole tree alive.
  ClausePtr pointer_to(std::size_t index) const { return ClausePtr(tree_, &tree_->nodes[index]); }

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
    // Gathered in a deque, then moved into a vector of the exact size chunk by chunk: a vector
    // grown by doubling would hold up to three times the goals at its last growth.
    std::deque<Goal> goals;
    for (;;) {
      skip_separators();
      const Token& token = peek();
      if (token.kind == TokenKind::kRightBrace) break;
      if (token.kind == TokenKind::kEnd) fail(brace, unterminated);
      if (is_word(token, "goals")) {
        fail(brace, unterminated + " before the next `goals` (line " +
                        std::to_string(place_of(token).line) + ")");
      }
      goals.push_back(statement());
    }
    take();  // `}`
    set.goals.reserve(goals.size());
    for (; !goals.empty(); goals.pop_front()) set.goals.push_back(std::move(goals.front()));
    return set;
  }

  Goal statement() {
    const Token first = peek();
    statement_start_ = position_;
    Goal goal;
    const SourcePlace place = place_of(first);
    goal.line = place.line;
    goal.column = place.column;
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
    const std::size_t clause = disjunction(0);
    const Token& end = peek();
    if (end.kind != TokenKind::kNewline && end.kind != TokenKind::kSemicolon &&
        end.kind != TokenKind::kRightBrace && end.kind != TokenKind::kEnd) {
      expect_clause_end(end, "a new line, `;` or `}`");
    }
    Clause& root = node(clause);
    if (!goal.explicit_modality) goal.modality = default_modality(root);
    // `never S not-sees C` reads "S never sees C" (see docs/dsl.md, "never and not-sees").
    if (goal.modality == Modality::kNever && root.kind() == Clause::Kind::kAttitude &&
        root.attitude() == AttitudeKind::kNotSees) {
      ClauseBuilder::set_detail(root, static_cast<int>(AttitudeKind::kSees));
      // "every human never sees" is "never does some human see", and the other way round.
      Specifier::Kind kind = ClauseBuilder::specifier(root);
      if (kind == Specifier::Kind::kEvery) {
        kind = Specifier::Kind::kSome;
      } else if (kind == Specifier::Kind::kSome) {
        kind = Specifier::Kind::kEvery;
      }
      ClauseBuilder::set_agent(root, kind, root.agent().agent_kind);
    }
    goal.clause = pointer_to(clause);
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

  // Clauses are built as node indices into the tree (`std::size_t` below).
  std::size_t disjunction(int depth) { return chain(depth, "or", Clause::Kind::kOr); }

  // `first OP second OP ...`: a conjunction of unaries, or a disjunction of conjunctions.
  std::size_t chain(int depth, const std::string& op, Clause::Kind kind) {
    const auto operand = [&] {
      return kind == Clause::Kind::kOr ? chain(depth, "and", Clause::Kind::kAnd) : unary(depth);
    };
    const std::size_t first = operand();
    if (!is_word(peek(), op)) return first;
    // Nested chains add their own operands meanwhile: this chain's are stored together at
    // the end.
    std::vector<std::size_t> operands{first};
    while (is_word(peek(), op)) {
      take();
      operands.push_back(operand());
    }
    Clause chained = ClauseBuilder::node_at(node(first), kind);
    ClauseBuilder::set_links(chained, tree_->operands.size(), operands.size());
    for (const std::size_t index : operands) {
      tree_->operands.push_back(static_cast<std::uint32_t>(index));
    }
    tree_->nodes.push_back(chained);
    return tree_->nodes.size() - 1;
  }

  std::size_t unary(int depth) {
    if (depth > kMaxClauseDepth) {
      fail(peek(), "the clause is nested too deeply (more than " + std::to_string(kMaxClauseDepth) +
                       " levels)");
    }
    if (!is_word(peek(), "not")) return primary(depth);
    const Token word = take();
    const std::size_t negation = add_node(Clause::Kind::kNot, word);
    const std::size_t inner = unary(depth + 1);
    ClauseBuilder::set_links(node(negation), inner, 0);
    return negation;
  }

  std::size_t primary(int depth) {
    const Token token = peek();
    if (token.kind == TokenKind::kLeftParen) {
      take();
      ++paren_depth_;
      const std::size_t inner = disjunction(depth + 1);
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
      const bool me = word == "me" || word == "self";
      return attitude(token, me ? Specifier::Kind::kMe : Specifier::Kind::kName, AgentKind::kAgent,
                      depth);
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

  std::size_t quantified(int depth) {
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
    const auto agent_kind =
        static_cast<AgentKind>(std::find(kKinds.begin(), kKinds.end(), kind.text) - kKinds.begin());
    const Token& verb = peek();
    if (!is_word_among(verb, kVerbs)) {
      const std::string suggestion =
          verb.kind == TokenKind::kWord ? did_you_mean(verb.text, kVerbs) : "";
      if (!suggestion.empty() && !reserved(verb.text)) {
        fail(verb, "unknown word " + quoted(verb.text) + suggestion);
      }
      fail(verb, "expected a verb (" + quoted_list(kVerbs) + ") after `" + quantifier.text + " " +
                     to_string(agent_kind) + "`, found " + describe_token(verb));
    }
    const bool every = quantifier.text == "every";
    return attitude(quantifier, every ? Specifier::Kind::kEvery : Specifier::Kind::kSome,
                    agent_kind, depth);
  }

  // An attitude whose agent is written at `agent` (its name, `me`, or `every` / `some`).
  std::size_t attitude(const Token& agent, Specifier::Kind kind, AgentKind agent_kind, int depth) {
    const Token verb = take();
    const std::size_t index = add_node(Clause::Kind::kAttitude, agent);
    const auto verb_kind = static_cast<AttitudeKind>(
        std::find(kVerbs.begin(), kVerbs.end(), verb.text) - kVerbs.begin());
    ClauseBuilder::set_detail(node(index), static_cast<int>(verb_kind));
    ClauseBuilder::set_agent(node(index), kind, agent_kind);
    const Token operand = peek();
    if (is_term(operand) && ends_clause(peek(1))) {
      if (verb_kind == AttitudeKind::kKnows || verb_kind == AttitudeKind::kBelieves) {
        fail(operand, "`" + verb.text + "` takes a clause, not a bare name: say what of `" +
                          operand.text + "` (such as `" + operand.text +
                          " in REGION`); only `sees` and `not-sees` take an object");
      }
      ClauseBuilder::set_links(node(index), take().offset, 1);  // the object
      return index;
    }
    const std::size_t inner = unary(depth + 1);
    ClauseBuilder::set_links(node(index), inner, 0);
    return index;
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

  std::size_t fact() {
    const std::size_t index = add_node(Clause::Kind::kFact, take());
    const Token relation = take();
    ClauseBuilder::set_detail(
        node(index),
        static_cast<int>(std::find(kRelations.begin(), kRelations.end(), relation.text) -
                         kRelations.begin()));
    const Token right = peek();
    if (!is_term(right)) {
      fail(right, "missing operand: expected a name after `" + relation.text + "`, found " +
                      describe_token(right));
    }
    ClauseBuilder::set_links(node(index), take().offset, 0);  // the second name
    return index;
  }

  std::shared_ptr<ClauseTree> tree_;  // where the nodes go; it holds the text
  const std::string& text_;           // the tree's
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
  auto tree = std::make_shared<ClauseTree>();
  tree->file = filename;
  tree->text = std::move(text);
  return Parser(std::move(tree), SourcePlace{}, "", "the end of the file").goal_file();
}

ClausePtr parse_clause(const std::string& text, const SourcePlace& start,
                       const std::string& start_line) {
  SourcePlace origin = start;
  if (origin.line <= 0) origin.line = 1;
  if (origin.column <= 0) origin.column = 1;
  auto tree = std::make_shared<ClauseTree>();
  tree->file = start.file;
  tree->text = text;
  return Parser(std::move(tree), origin, start_line, "the end of the clause").single_clause();
}

}  // namespace selfsim
