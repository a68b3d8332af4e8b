// The lexer of the goal language: words, braces, parentheses, separators, comments, UTF-8.
#include "dsl/lexer.hpp"

#include <algorithm>
#include <cstdio>

namespace selfsim {

namespace {

bool word_start(unsigned char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

bool word_part(unsigned char c) { return word_start(c) || c == '-'; }

// The length of the well-formed UTF-8 sequence starting at `i`, or 0 if it is malformed.
std::size_t utf8_length(const std::string& text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  if (lead < 0x80) return 1;
  std::size_t length = 0;
  unsigned char low = 0x80, high = 0xBF;  // the allowed range of the second byte
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    if (lead == 0xE0) low = 0xA0;   // no overlong forms
    if (lead == 0xED) high = 0x9F;  // no surrogates
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    if (lead == 0xF0) low = 0x90;
    if (lead == 0xF4) high = 0x8F;  // nothing above U+10FFFF
  } else {
    return 0;
  }
  if (i + length > text.size()) return 0;
  if (byte(i + 1) < low || byte(i + 1) > high) return 0;
  for (std::size_t k = 2; k < length; ++k) {
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  }
  return length;
}

// Decodes the (well-formed) UTF-8 sequence at `i` of `length` bytes.
unsigned code_point(const std::string& text, std::size_t i, std::size_t length) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  if (length == 1) return byte(i);
  unsigned value = byte(i) & (0xFF >> (length + 1));
  for (std::size_t k = 1; k < length; ++k) value = (value << 6) | (byte(i + k) & 0x3F);
  return value;
}

std::string unexpected_character(const std::string& text, std::size_t i) {
  const std::size_t length = utf8_length(text, i);
  if (length == 0) {
    char byte[8];
    std::snprintf(byte, sizeof byte, "0x%02X", static_cast<unsigned char>(text[i]));
    return std::string("byte ") + byte + " is not UTF-8";
  }
  const unsigned value = code_point(text, i, length);
  char code[16];
  std::snprintf(code, sizeof code, "U+%04X", value);
  const bool printable = value > 0x20 && value != 0x7F && !(value >= 0x80 && value < 0xA0);
  if (value == '\r') {
    return "a carriage return (U+000D) without a line feed: lines end with \\n or \\r\\n";
  }
  if (!printable) return std::string("unexpected character ") + code;
  return "unexpected character `" + text.substr(i, length) + "` (" + code + ")";
}

}  // namespace

std::size_t find_invalid_utf8(const std::string& text, std::size_t from) {
  for (std::size_t i = from; i < text.size();) {
    const std::size_t length = utf8_length(text, i);
    if (length == 0) return i;
    i += length;
  }
  return std::string::npos;
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::string line;
  for (char c : text) {
    if (c == '\n') {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      lines.push_back(line);
      line.clear();
    } else {
      line += c;
    }
  }
  if (!line.empty() && line.back() == '\r') line.pop_back();
  lines.push_back(line);
  return lines;
}

Lexer::Lexer(const std::string& text) : text_(text) {
  // A byte-order mark at the very start is not part of the text.
  if (text_.compare(0, 3, "\xEF\xBB\xBF") == 0) i_ = 3;
}

Token Lexer::next() {
  const std::string& text = text_;
  std::size_t& i = i_;
  int& line = line_;
  int& column = column_;
  if (done_) return {TokenKind::kEnd, "", line, column, i};
  while (i < text.size()) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') {
      Token token{TokenKind::kNewline, "\n", line, column, i};  // `\r\n` ends where `\r` stands
      i += 2;
      ++line;
      column = 1;
      return token;
    } else if (c == ' ' || c == '\t' || c == '\f' || c == '\v') {  // a lone \r is an error
      ++i;
      ++column;
    } else if (c == '\n') {
      Token token{TokenKind::kNewline, "\n", line, column, i};
      ++i;
      ++line;
      column = 1;
      return token;
    } else if (c == '#') {
      while (i < text.size() && text[i] != '\n') {
        ++i;
        ++column;
      }
    } else if (word_start(c)) {
      std::size_t end = i;
      while (end < text.size() && word_part(static_cast<unsigned char>(text[end]))) ++end;
      Token token{TokenKind::kWord, text.substr(i, end - i), line, column, i};
      column += static_cast<int>(end - i);
      i = end;
      return token;
    } else {
      TokenKind kind = TokenKind::kError;
      switch (c) {
        case '{':
          kind = TokenKind::kLeftBrace;
          break;
        case '}':
          kind = TokenKind::kRightBrace;
          break;
        case '(':
          kind = TokenKind::kLeftParen;
          break;
        case ')':
          kind = TokenKind::kRightParen;
          break;
        case ';':
          kind = TokenKind::kSemicolon;
          break;
        default:
          break;
      }
      if (kind == TokenKind::kError) {
        done_ = true;
        return {kind, unexpected_character(text, i), line, column, i};
      }
      Token token{kind, std::string(1, static_cast<char>(c)), line, column, i};
      ++i;
      ++column;
      return token;
    }
  }
  done_ = true;
  return {TokenKind::kEnd, "", line, column, i};
}

std::size_t word_length(const std::string& text, std::size_t offset) {
  if (offset >= text.size() || !word_start(static_cast<unsigned char>(text[offset]))) return 0;
  std::size_t end = offset;
  while (end < text.size() && word_part(static_cast<unsigned char>(text[end]))) ++end;
  return end - offset;
}

std::vector<Token> tokenize(const std::string& text) {
  std::vector<Token> tokens;
  Lexer lexer(text);
  for (;;) {
    tokens.push_back(lexer.next());
    if (tokens.back().kind == TokenKind::kEnd || tokens.back().kind == TokenKind::kError) break;
  }
  return tokens;
}

std::string line_of_text(const std::string& text, int line) {
  if (line < 1) return "";
  std::size_t begin = 0;
  for (int at = 1; at < line; ++at) {
    begin = text.find('\n', begin);
    if (begin == std::string::npos) return "";
    ++begin;
  }
  std::size_t end = text.find('\n', begin);
  if (end == std::string::npos) end = text.size();
  if (end > begin && text[end - 1] == '\r') --end;
  if (begin == 0 && text.compare(0, 3, "\xEF\xBB\xBF") == 0) begin = std::min<std::size_t>(3, end);
  return text.substr(begin, end - begin);
}

std::string describe(const Token& token) {
  switch (token.kind) {
    case TokenKind::kNewline:
      return "the end of the line";
    case TokenKind::kEnd:
      return "the end of the file";
    case TokenKind::kError:
      return "an unexpected character";
    default:
      return "`" + token.text + "`";
  }
}

}  // namespace selfsim
