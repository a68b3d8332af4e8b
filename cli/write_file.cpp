// Output files are written whole or not at all.
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "cli/commands.hpp"
#include "dsl/diagnostics.hpp"

namespace selfsim::cli {

namespace {

// "cannot write the file: no such file or directory": the system's reason, lower-cased.
[[noreturn]] void cannot_write(const std::string& path, int error) {
  std::string reason = error != 0 ? std::strerror(error) : "the write failed";
  if (!reason.empty())
    reason[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(reason[0])));
  throw InputError({{path, 0, 0, ""}, "cannot write the file: " + reason, ""});
}

}  // namespace

void write_file_atomically(const std::string& path, const std::string& text) {
  const std::string temporary = path + ".tmp-selfsim";
  {
    errno = 0;
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) cannot_write(path, errno);
    out << text;
    if (!out.flush()) {
      const int error = errno;
      std::remove(temporary.c_str());
      cannot_write(path, error);
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const int error = errno;
    std::remove(temporary.c_str());
    cannot_write(path, error);
  }
}

}  // namespace selfsim::cli
