// Output files (traces, trees) written whole or not at all, through a temporary file beside the
// target that only this process created, and never through a link or onto a device or a pipe.
#pragma once

#include <memory>
#include <ostream>
#include <streambuf>
#include <string>

namespace selfsim::cli {

/// Throws InputError `PATH: error: cannot write the file: REASON` unless `path` is absent or a
/// regular file (a symbolic link, a directory, a device such as /dev/null, a pipe or a socket is
/// refused: replacing it would destroy it, and a link is never followed).
void check_output_target(const std::string& path);

/// One output file being written. The text goes to `PATH.tmp-selfsim` (or `.1`, `.2`, ... when
/// that name is taken by anything, a link included), created with O_CREAT|O_EXCL; commit()
/// renames it over PATH. Destroyed uncommitted (an error), or on SIGINT, SIGTERM, SIGHUP or
/// SIGPIPE, the temporary file is removed: PATH keeps its old contents.
class OutputFile {
 public:
  /// Checks the target (check_output_target) and creates the temporary file.
  explicit OutputFile(std::string path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  /// Where the text goes; buffered, written to the temporary file as the buffer fills.
  std::ostream& stream() { return stream_; }
  /// Flushes, checks the target again and renames the temporary file over it. Throws InputError
  /// with the system's reason (a full disk, say) and removes the temporary file on failure.
  void commit();
  const std::string& path() const { return path_; }

 private:
  class Buffer;
  void discard() noexcept;

  std::string path_;
  std::string temporary_;
  int fd_ = -1;
  int slot_ = -1;  // in the table the signal handler cleans up
  std::unique_ptr<Buffer> buffer_;
  std::ostream stream_;
};

/// Writes `text` to `path` all at once through an OutputFile.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace selfsim::cli
