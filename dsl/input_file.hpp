// Reading a file a user named (a goal file, an event script, a scene, a URDF, a tree), with one
// set of clear errors for every way that can go wrong.
#pragma once

#include <cstddef>
#include <string>

namespace selfsim {

/// The largest input file read (64 MiB): anything larger is refused, not read into memory.
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{64} << 20;

/// Why `path` cannot be read as an input file, or "" if it looks readable: "no such file", "it
/// is a directory", "it is not a regular file" (a device or a pipe: never read, so never a
/// hang; /dev/null alone is read, as an empty file), "it is larger than 64 MiB", or the system's
/// reason. Opening may still fail (permissions), which read_input_file reports.
std::string input_file_problem(const std::string& path);

/// Reads the whole of a regular file. `what` names it in errors ("the scene file"); throws
/// InputError `PATH: error: cannot read WHAT: REASON` with a reason of input_file_problem, or
/// "permission denied" (or the system's reason) when the file cannot be opened.
std::string read_input_file(const std::string& path, const std::string& what);

/// Throws InputError `FILE:LINE:COL: error: the text is not UTF-8 (byte 0xE9)` at the first byte
/// of `text` that is not UTF-8. Every name a user writes reaches JSON output, which must be UTF-8.
void require_utf8(const std::string& text, const std::string& file);

/// The first problem of a line-based text (goal files, event scripts), found in one pass.
struct TextProblem {
  std::size_t byte = std::string::npos;  ///< where it is; npos: none
  std::string message;
  bool found() const { return byte != std::string::npos; }
};

/// The one check of every line-based text format: UTF-8 ("the text is not UTF-8 (byte 0xE9)"),
/// no NUL or other control character but tab, form feed, vertical tab and line ends
/// ("unexpected character U+0000"), no carriage return without its line feed. A byte-order
/// mark at the very start is allowed (bom_length).
TextProblem find_text_problem(const std::string& text);

/// 3 when `text` starts with a UTF-8 byte-order mark, else 0.
std::size_t bom_length(const std::string& text);

/// Throws InputError at find_text_problem's problem: `FILE:LINE:COL` (columns on the first line
/// count from after a byte-order mark, as the readers count them) with the line for a caret.
void require_clean_text(const std::string& text, const std::string& file);

}  // namespace selfsim
