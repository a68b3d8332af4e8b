// The lexer of the goal language: words, braces, parentheses, separators, comments, UTF-8.
#include "dsl/lexer.hpp"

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

std::vector<Token> tokenize(const std::string& text) {
  std::vector<Token> tokens;
  int line = 1;
  int column = 1;
  std::size_t i = 0;
  // A byte-order mark at the very start is not part of the text.
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) i = 3;
  const auto push = [&](TokenKind kind, std::string word) {
    tokens.push_back({kind, std::move(word), line, column});
  };
  while (i < text.size()) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') {
      ++i;  // `\r\n`: the line ends where the `\r` stands
      push(TokenKind::kNewline, "\n");
      ++i;
      ++line;
      column = 1;
    } else if (c == ' ' || c == '\t' || c == '\f' || c == '\v') {  // a lone \r is an error
      ++i;
      ++column;
    } else if (c == '\n') {
      push(TokenKind::kNewline, "\n");
      ++i;
      ++line;
      column = 1;
    } else if (c == '#') {
      while (i < text.size() && text[i] != '\n') {
        ++i;
        ++column;
      }
    } else if (word_start(c)) {
      std::size_t end = i;
      while (end < text.size() && word_part(static_cast<unsigned char>(text[end]))) ++end;
      push(TokenKind::kWord, text.substr(i, end - i));
      column += static_cast<int>(end - i);
      i = end;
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
        push(kind, unexpected_character(text, i));
        return tokens;
      }
      push(kind, std::string(1, static_cast<char>(c)));
      ++i;
      ++column;
    }
  }
  push(TokenKind::kEnd, "");
  return tokens;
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
