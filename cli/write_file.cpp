// Output files are written whole or not at all.
#include <cstdio>
#include <fstream>

#include "cli/commands.hpp"
#include "dsl/diagnostics.hpp"

namespace selfsim::cli {

void write_file_atomically(const std::string& path, const std::string& text) {
  const std::string temporary = path + ".tmp-selfsim";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError({{path, 0, 0, ""}, "cannot write the file", ""});
    out << text;
    if (!out.flush()) {
      std::remove(temporary.c_str());
      throw InputError({{path, 0, 0, ""}, "cannot write the file", ""});
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    throw InputError({{path, 0, 0, ""}, "cannot write the file", ""});
  }
}

}  // namespace selfsim::cli
