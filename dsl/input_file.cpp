// One reader for every user-named file: checks what the path is before opening it.
#include "dsl/input_file.hpp"

#include <sys/stat.h>

#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "dsl/diagnostics.hpp"
#include "dsl/lexer.hpp"

namespace selfsim {

namespace {

[[noreturn]] void cannot_read(const std::string& path, const std::string& what,
                              const std::string& reason) {
  Diagnostic diagnostic;
  diagnostic.place.file = path;
  diagnostic.message = "cannot read " + what + ": " + reason;
  throw InputError(diagnostic);
}

std::string lower_first(std::string text) {
  if (!text.empty()) text[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(text[0])));
  return text;
}

// /dev/null is the one device read: as an empty file (an event script of questions only).
bool is_dev_null(const std::string& path) {
  // Compared as devices (std::filesystem::equivalent refuses character devices).
  struct stat file {};
  struct stat null {};
  return ::stat(path.c_str(), &file) == 0 && ::stat("/dev/null", &null) == 0 &&
         S_ISCHR(file.st_mode) && file.st_rdev == null.st_rdev;
}

}  // namespace

std::string input_file_problem(const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty()) return "no file name given";
  std::error_code error;
  const fs::file_status status = fs::status(path, error);  // follows symbolic links
  if (status.type() == fs::file_type::not_found) return "no such file";
  if (error) return lower_first(error.message());
  if (status.type() == fs::file_type::directory) return "it is a directory";
  if (is_dev_null(path)) return "";
  if (status.type() != fs::file_type::regular) return "it is not a regular file";
  const std::uintmax_t size = fs::file_size(path, error);
  if (error) return lower_first(error.message());
  if (size > kMaxInputFileBytes) return "it is larger than 64 MiB";
  return "";
}

std::string read_input_file(const std::string& path, const std::string& what) {
  const std::string problem = input_file_problem(path);
  if (!problem.empty()) cannot_read(path, what, problem);
  if (is_dev_null(path)) return "";
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in)
    cannot_read(path, what, errno != 0 ? lower_first(std::strerror(errno)) : "it cannot be opened");
  std::string text;
  char buffer[1 << 16];
  // Read to the end rather than trust the size: the file may change while it is read; the cap
  // still holds.
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxInputFileBytes) cannot_read(path, what, "it is larger than 64 MiB");
  }
  if (in.bad()) cannot_read(path, what, "a read error occurred");
  return text;
}

namespace {

std::string byte_text(const char* prefix, unsigned char byte) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "%s%02X", prefix, byte);
  return buffer;
}

}  // namespace

void require_utf8(const std::string& text, const std::string& file) {
  const std::size_t invalid = find_invalid_utf8(text);
  if (invalid == std::string::npos) return;
  throw InputError({place_at_byte(file, text, invalid),
                    "the text is not UTF-8 (byte " +
                        byte_text("0x", static_cast<unsigned char>(text[invalid])) + ")",
                    ""});
}

std::size_t bom_length(const std::string& text) {
  return text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
}

TextProblem find_text_problem(const std::string& text) {
  const std::size_t invalid = find_invalid_utf8(text);
  // Control characters are single bytes, so one scan up to the first bad UTF-8 byte suffices.
  const std::size_t end = invalid == std::string::npos ? text.size() : invalid;
  for (std::size_t i = 0; i < end; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 || c == '\t' || c == '\n' || c == '\f' || c == '\v') continue;
    if (c == '\r') {
      if (i + 1 < text.size() && text[i + 1] == '\n') continue;
      return {i, "a carriage return (U+000D) without a line feed: lines end with \\n or \\r\\n"};
    }
    return {i, "unexpected character " + byte_text("U+00", c)};
  }
  if (invalid == std::string::npos) return {};
  return {invalid, "the text is not UTF-8 (byte " +
                       byte_text("0x", static_cast<unsigned char>(text[invalid])) + ")"};
}

void require_clean_text(const std::string& text, const std::string& file) {
  const TextProblem problem = find_text_problem(text);
  if (!problem.found()) return;
  SourcePlace place = place_at_byte(file, text, problem.byte);
  std::string line = line_at_byte(text, problem.byte);
  if (place.line == 1 && bom_length(text) > 0) {
    place.column -= 3;
    line.erase(0, 3);
  }
  throw InputError({place, problem.message, line});
}

}  // namespace selfsim
