// Parsing and running scripts: a tokenizer, a recursive-descent parser into a flat node list,
// and an evaluator over a blackboard scope.
#include "engine/bt/script.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "dsl/names.hpp"

namespace selfsim::bt {

namespace {

struct Token {
  enum class Kind { kNumber, kText, kName, kSymbol, kEnd } kind = Kind::kEnd;
  std::string text;
  double number = 0;
  int column = 0;
};

const char* const kSubset =
    " (selfsim's script subset: numbers, 'text', true, false, blackboard keys, ( ), "
    "! - * / + - .. < <= > >= == != && || ?: and := = += -= *= /=, statements separated by ;)";

std::vector<Token> tokenize(const std::string& text) {
  std::vector<Token> tokens;
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    const int column = static_cast<int>(i) + 1;
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
      continue;
    }
    Token token;
    token.column = column;
    if (std::isdigit(static_cast<unsigned char>(c)) ||
        (c == '.' && i + 1 < text.size() &&
         std::isdigit(static_cast<unsigned char>(text[i + 1])))) {
      std::size_t end = i;
      while (end < text.size() &&
             (std::isalnum(static_cast<unsigned char>(text[end])) || text[end] == '.' ||
              ((text[end] == '+' || text[end] == '-') &&
               (text[end - 1] == 'e' || text[end - 1] == 'E')))) {
        if (text[end] == '.' && end + 1 < text.size() && text[end + 1] == '.') break;  // `..`
        ++end;
      }
      token.kind = Token::Kind::kNumber;
      token.text = text.substr(i, end - i);
      if (!text_as_number(token.text, &token.number)) {
        throw ScriptError(column, "the number " + quoted(token.text) +
                                      " is not a decimal number (hexadecimal is outside the "
                                      "subset)");
      }
      tokens.push_back(token);
      i = end;
      continue;
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      std::size_t end = i;
      while (end < text.size() &&
             (std::isalnum(static_cast<unsigned char>(text[end])) || text[end] == '_')) {
        ++end;
      }
      token.kind = Token::Kind::kName;
      token.text = text.substr(i, end - i);
      tokens.push_back(token);
      i = end;
      continue;
    }
    if (c == '\'') {
      const std::size_t end = text.find('\'', i + 1);
      if (end == std::string::npos) throw ScriptError(column, "a text in quotes is not closed");
      token.kind = Token::Kind::kText;
      token.text = text.substr(i + 1, end - i - 1);
      tokens.push_back(token);
      i = end + 1;
      continue;
    }
    static const char* const kSymbols[] = {
        ":=", "+=", "-=", "*=", "/=", "==", "!=", "<=", ">=", "&&", "||", "..", "=",
        "<",  ">",  "!",  "+",  "-",  "*",  "/",  "(",  ")",  "?",  ":",  ";"};
    bool matched = false;
    for (const char* symbol : kSymbols) {
      const std::string s = symbol;
      if (text.compare(i, s.size(), s) == 0) {
        token.kind = Token::Kind::kSymbol;
        token.text = s;
        tokens.push_back(token);
        i += s.size();
        matched = true;
        break;
      }
    }
    if (matched) continue;
    std::string note;
    if (c == '"') note = " (texts are in single quotes)";
    if (c == '@') note = " (the root blackboard prefix)";
    if (c == '&' || c == '|' || c == '^' || c == '~') note = " (a bitwise operator)";
    throw ScriptError(
        column, "`" + std::string(1, c) + "`" + note + " is outside the script subset" + kSubset);
  }
  Token end;
  end.column = static_cast<int>(text.size()) + 1;
  tokens.push_back(end);
  return tokens;
}

}  // namespace

// Recursive descent, from the loosest binding (assignment) to the tightest (a primary).
class ScriptParser {
 public:
  ScriptParser(Script& script, std::vector<Token> tokens)
      : script_(script), tokens_(std::move(tokens)) {}

  void statements() {
    while (true) {
      while (is(";")) ++at_;
      if (peek().kind == Token::Kind::kEnd) break;
      script_.statements_.push_back(assignment());
      if (peek().kind == Token::Kind::kEnd) break;
      if (!is(";")) unexpected("`;` between statements");
    }
    if (script_.statements_.empty()) throw ScriptError(1, "the script is empty");
  }

 private:
  const Token& peek() const { return tokens_[at_]; }
  bool is(const char* symbol) const {
    return peek().kind == Token::Kind::kSymbol && peek().text == symbol;
  }
  [[noreturn]] void unexpected(const std::string& wanted) const {
    const Token& token = peek();
    const std::string got =
        token.kind == Token::Kind::kEnd ? "the end of the script" : quoted(token.text);
    throw ScriptError(token.column, "expected " + wanted + ", got " + got);
  }
  // Parsing and running recurse: a script nested deeper than this (parentheses, `!!!`, a long
  // chain of `+`) is refused rather than a risk to the stack.
  static constexpr int kMaxDepth = 200;
  struct Nesting {
    Nesting(int& depth, int column) : depth_(depth) {
      if (++depth_ > kMaxDepth) {
        throw ScriptError(column, "the script is nested deeper than " + std::to_string(kMaxDepth));
      }
    }
    ~Nesting() { --depth_; }
    int& depth_;
  };

  int add(Script::Expr expr) {
    for (int child : {expr.a, expr.b, expr.c}) {
      if (child >= 0) expr.depth = std::max(expr.depth, script_.nodes_[child].depth + 1);
    }
    if (expr.depth > kMaxDepth) {
      throw ScriptError(expr.column,
                        "the script is nested deeper than " + std::to_string(kMaxDepth));
    }
    script_.nodes_.push_back(std::move(expr));
    return static_cast<int>(script_.nodes_.size()) - 1;
  }
  int make(Script::Expr::Op op, const std::string& symbol, int column, int a, int b = -1,
           int c = -1) {
    Script::Expr expr;
    expr.op = op;
    expr.symbol = symbol;
    expr.column = column;
    expr.a = a;
    expr.b = b;
    expr.c = c;
    return add(expr);
  }

  int assignment() {
    const Nesting nesting(depth_, peek().column);
    const int left = ternary();
    for (const char* op : {":=", "=", "+=", "-=", "*=", "/="}) {
      if (!is(op)) continue;
      const Token token = peek();
      if (script_.nodes_[left].op != Script::Expr::Op::kKey) {
        throw ScriptError(token.column,
                          "the left of " + quoted(token.text) + " must be a blackboard key");
      }
      ++at_;
      return make(Script::Expr::Op::kAssign, token.text, token.column, left, assignment());
    }
    return left;
  }

  int ternary() {
    const int condition = logical_or();
    if (!is("?")) return condition;
    const int column = peek().column;
    ++at_;
    const int then = ternary();
    if (!is(":")) unexpected("`:` of the ternary");
    ++at_;
    return make(Script::Expr::Op::kTernary, "?", column, condition, then, ternary());
  }

  int logical_or() {
    int left = logical_and();
    while (is("||")) {
      const int column = peek().column;
      ++at_;
      left = make(Script::Expr::Op::kOr, "||", column, left, logical_and());
    }
    return left;
  }

  int logical_and() {
    int left = comparison();
    while (is("&&")) {
      const int column = peek().column;
      ++at_;
      left = make(Script::Expr::Op::kAnd, "&&", column, left, comparison());
    }
    return left;
  }

  int binary_level(int (ScriptParser::*next)(), std::initializer_list<const char*> ops) {
    int left = (this->*next)();
    while (true) {
      const char* found = nullptr;
      for (const char* op : ops) {
        if (is(op)) found = op;
      }
      if (found == nullptr) return left;
      const int column = peek().column;
      ++at_;
      left = make(Script::Expr::Op::kBinary, found, column, left, (this->*next)());
    }
  }
  int comparison() {
    return binary_level(&ScriptParser::additive, {"==", "!=", "<", "<=", ">", ">="});
  }
  int additive() { return binary_level(&ScriptParser::multiplicative, {"+", "-", ".."}); }
  int multiplicative() { return binary_level(&ScriptParser::unary, {"*", "/"}); }

  int unary() {
    if (is("!") || is("-")) {
      const Nesting nesting(depth_, peek().column);
      const Token token = peek();
      ++at_;
      return make(token.text == "!" ? Script::Expr::Op::kNot : Script::Expr::Op::kNegate,
                  token.text, token.column, unary());
    }
    return primary();
  }

  int primary() {
    const Token token = peek();
    Script::Expr expr;
    expr.column = token.column;
    switch (token.kind) {
      case Token::Kind::kNumber:
        ++at_;
        expr.value = BlackboardValue::number(token.number);
        return add(expr);
      case Token::Kind::kText:
        ++at_;
        expr.value = BlackboardValue::text(token.text);
        return add(expr);
      case Token::Kind::kName:
        ++at_;
        if (token.text == "true" || token.text == "false") {
          expr.value = BlackboardValue::boolean(token.text == "true");
          return add(expr);
        }
        expr.op = Script::Expr::Op::kKey;
        expr.symbol = token.text;
        return add(expr);
      case Token::Kind::kSymbol:
        if (token.text == "(") {
          ++at_;
          const int inner = assignment();
          if (!is(")")) unexpected("`)`");
          ++at_;
          return inner;
        }
        break;
      case Token::Kind::kEnd:
        break;
    }
    unexpected("a value (a number, 'text', true, false, a key or `(`)");
  }

  Script& script_;
  std::vector<Token> tokens_;
  std::size_t at_ = 0;
  int depth_ = 0;
};

Script Script::parse(const std::string& text) {
  Script script;
  script.text_ = text;
  ScriptParser(script, tokenize(text)).statements();
  return script;
}

bool value_holds(const BlackboardValue& value, int column) {
  switch (value.type()) {
    case BlackboardValue::Type::kBool:
      return value.as_bool();
    case BlackboardValue::Type::kNumber:
      return value.as_number() != 0;
    case BlackboardValue::Type::kText:
      if (value.as_text() == "true") return true;
      if (value.as_text() == "false") return false;
      break;
  }
  throw ScriptError(column, value.describe() + " is not a condition (true or false)");
}

namespace {

// A value as a number for arithmetic: numbers, and texts that spell one.
double number_of(const BlackboardValue& value, const std::string& op, int column) {
  if (value.type() == BlackboardValue::Type::kNumber) return value.as_number();
  double number = 0;
  if (value.type() == BlackboardValue::Type::kText && text_as_number(value.as_text(), &number)) {
    return number;
  }
  throw ScriptError(column, quoted(op) + " needs numbers, got " + value.describe());
}

BlackboardValue compare(const BlackboardValue& left, const BlackboardValue& right,
                        const std::string& op, int column) {
  using Type = BlackboardValue::Type;
  int order = 0;
  if (left.type() == Type::kText && right.type() == Type::kText) {
    order = left.as_text().compare(right.as_text());
  } else if (left.type() == Type::kBool || right.type() == Type::kBool) {
    if (left.type() != right.type() || (op != "==" && op != "!=")) {
      throw ScriptError(column,
                        "cannot compare " + left.describe() + " " + op + " " + right.describe());
    }
    order = left.as_bool() == right.as_bool() ? 0 : 1;
  } else {
    const double a = number_of(left, op, column);
    const double b = number_of(right, op, column);
    order = a < b ? -1 : (a > b ? 1 : 0);
  }
  bool result = false;
  if (op == "==") result = order == 0;
  if (op == "!=") result = order != 0;
  if (op == "<") result = order < 0;
  if (op == "<=") result = order <= 0;
  if (op == ">") result = order > 0;
  if (op == ">=") result = order >= 0;
  return BlackboardValue::boolean(result);
}

BlackboardValue arithmetic(const BlackboardValue& left, const BlackboardValue& right,
                           const std::string& op, int column) {
  if (op == "..") return BlackboardValue::text(left.to_text() + right.to_text());
  const double a = number_of(left, op, column);
  const double b = number_of(right, op, column);
  if (op == "+") return BlackboardValue::number(a + b);
  if (op == "-") return BlackboardValue::number(a - b);
  if (op == "*") return BlackboardValue::number(a * b);
  if (b == 0) throw ScriptError(column, "division by zero");
  return BlackboardValue::number(a / b);
}

// The value an assignment stores into an entry that holds `old`: an entry keeps its type
// (BehaviorTree.CPP's rule), converting a text that spells a number into a number entry.
BlackboardValue converted(const BlackboardValue* old, BlackboardValue value, const std::string& key,
                          int column) {
  if (old == nullptr || old->type() == value.type()) return value;
  double number = 0;
  if (old->type() == BlackboardValue::Type::kNumber &&
      value.type() == BlackboardValue::Type::kText && text_as_number(value.as_text(), &number)) {
    return BlackboardValue::number(number);
  }
  if (old->type() == BlackboardValue::Type::kText) {
    return BlackboardValue::text(value.to_text());
  }
  throw ScriptError(column, "the key " + quoted(key) + " holds a " + value_type_name(old->type()) +
                                "; cannot assign " + value.describe() + " to it");
}

}  // namespace

BlackboardValue Script::eval(int index, BlackboardScope& scope) const {
  const Expr& expr = nodes_[index];
  switch (expr.op) {
    case Expr::Op::kLiteral:
      return expr.value;
    case Expr::Op::kKey: {
      const BlackboardValue* found = scope.find(expr.symbol);
      if (found == nullptr) {
        throw ScriptError(expr.column, "the blackboard key " + quoted(expr.symbol) + " is not set");
      }
      return *found;
    }
    case Expr::Op::kNot:
      return BlackboardValue::boolean(!value_holds(eval(expr.a, scope), expr.column));
    case Expr::Op::kNegate:
      return BlackboardValue::number(-number_of(eval(expr.a, scope), "-", expr.column));
    case Expr::Op::kAnd:
      if (!value_holds(eval(expr.a, scope), expr.column)) return BlackboardValue::boolean(false);
      return BlackboardValue::boolean(value_holds(eval(expr.b, scope), expr.column));
    case Expr::Op::kOr:
      if (value_holds(eval(expr.a, scope), expr.column)) return BlackboardValue::boolean(true);
      return BlackboardValue::boolean(value_holds(eval(expr.b, scope), expr.column));
    case Expr::Op::kTernary:
      return value_holds(eval(expr.a, scope), expr.column) ? eval(expr.b, scope)
                                                           : eval(expr.c, scope);
    case Expr::Op::kBinary: {
      const BlackboardValue left = eval(expr.a, scope);
      const BlackboardValue right = eval(expr.b, scope);
      const std::string& op = expr.symbol;
      if (op == "+" || op == "-" || op == "*" || op == "/" || op == "..") {
        return arithmetic(left, right, op, expr.column);
      }
      return compare(left, right, op, expr.column);
    }
    case Expr::Op::kAssign: {
      const std::string& key = nodes_[expr.a].symbol;
      const BlackboardValue* old = scope.find(key);
      if (old == nullptr && expr.symbol != ":=") {
        throw ScriptError(expr.column, "the blackboard key " + quoted(key) +
                                           " is not set yet; `:=` creates it, " +
                                           quoted(expr.symbol) + " only changes it");
      }
      BlackboardValue value = eval(expr.b, scope);
      if (expr.symbol != ":=" && expr.symbol != "=") {
        const std::string op = expr.symbol.substr(0, 1);
        value = arithmetic(*old, value, op, expr.column);
      }
      value = converted(scope.find(key), std::move(value), key, expr.column);
      scope.set(key, value);
      return value;
    }
  }
  return {};
}

BlackboardValue Script::run(BlackboardScope& scope) const {
  BlackboardValue last;
  for (int statement : statements_) last = eval(statement, scope);
  return last;
}

bool Script::holds(BlackboardScope& scope) const {
  return value_holds(run(scope), statements_.empty() ? 0 : nodes_[statements_.back()].column);
}

}  // namespace selfsim::bt
