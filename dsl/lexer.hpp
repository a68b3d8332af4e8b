// The goal language's tokens and the lexer that cuts text into them (shared by other scripts).
#pragma once

#include <string>
#include <vector>

#include "dsl/diagnostics.hpp"

namespace selfsim {

/// A token's category. Words cover names and keywords alike (`not-sees` is one word).
enum class TokenKind {
  kWord,
  kLeftBrace,
  kRightBrace,
  kLeftParen,
  kRightParen,
  kSemicolon,
  kNewline,
  kEnd,
  kError,  ///< a character the language does not use; `text` holds the message
};

/// One token with its place in the text (line and column 1-based, columns in bytes).
struct Token {
  TokenKind kind = TokenKind::kEnd;
  std::string text;
  int line = 1;
  int column = 1;
  std::size_t offset = 0;  ///< the byte of the text where it begins
};

/// Cuts a text into tokens one at a time, as tokenize() does, without holding them all: a
/// parser keeps only the few it looks ahead at. `text` must outlive the lexer.
class Lexer {
 public:
  explicit Lexer(const std::string& text);
  /// The next token: kEnd at the end (and ever after), or kError at the first character that
  /// cannot start a token (then kEnd).
  Token next();

 private:
  const std::string& text_;
  std::size_t i_ = 0;
  int line_ = 1;
  int column_ = 1;
  bool done_ = false;
};

/// The length in bytes of the word that begins at byte `offset` of `text` (0 if none does): how
/// a syntax tree that keeps only where a name begins reads the name back.
std::size_t word_length(const std::string& text, std::size_t offset);

/// Cuts `text` into tokens; comments (`#` to the end of the line) and blanks are dropped. The
/// list always ends with kEnd, or with kError at the first character that cannot start a token.
std::vector<Token> tokenize(const std::string& text);

/// The byte offset of the first byte from `from` on that is not well-formed UTF-8, or npos.
std::size_t find_invalid_utf8(const std::string& text, std::size_t from = 0);

/// Splits `text` into its lines, without the line ends (`\n` or `\r\n`).
std::vector<std::string> split_lines(const std::string& text);

/// Line `line` (1-based) of `text` without its line end or a byte-order mark; "" past the end.
/// Found by scanning, for messages: no copy of the lines is kept.
std::string line_of_text(const std::string& text, int line);

/// A readable rendering of a token for messages: `word`, `{`, "end of line", "end of file".
std::string describe(const Token& token);

}  // namespace selfsim
