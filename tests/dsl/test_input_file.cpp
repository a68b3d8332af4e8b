// Reading user-named files: every reason a file cannot be read is an InputError naming the file,
// and nothing that is not a regular file is ever read (so a device or a pipe cannot hang us).
#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "dsl/diagnostics.hpp"
#include "dsl/input_file.hpp"

using namespace selfsim;

namespace {

namespace fs = std::filesystem;

/// A fresh, empty directory for one test case, removed at the end.
struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() /
           ("selfsim_input_file_" + std::to_string(static_cast<long>(::getpid())));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
  std::string file(const std::string& name, const std::string& content) const {
    const fs::path file = path / name;
    std::ofstream(file, std::ios::binary) << content;
    return file.string();
  }
};

std::string error_of(const std::string& path) {
  try {
    read_input_file(path, "the scene file");
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a regular file is read whole, bytes as they are") {
  TempDir dir;
  const std::string content("line one\r\nzero \0 byte\n\xff tail", 25);
  REQUIRE(read_input_file(dir.file("a.json", content), "x") == content);
  REQUIRE(read_input_file(dir.file("empty.json", ""), "x").empty());
}

TEST_CASE("a file reached through a symbolic link is read") {
  TempDir dir;
  const std::string target = dir.file("target.json", "{}");
  const fs::path link = dir.path / "link.json";
  fs::create_symlink(target, link);
  REQUIRE(read_input_file(link.string(), "x") == "{}");
}

TEST_CASE("a missing file, a directory and a dangling link say so") {
  TempDir dir;
  const std::string missing = (dir.path / "missing.json").string();
  CHECK(error_of(missing) == missing + ": error: cannot read the scene file: no such file");
  CHECK(error_of(dir.path.string()) ==
        dir.path.string() + ": error: cannot read the scene file: it is a directory");
  const fs::path dangling = dir.path / "dangling.json";
  fs::create_symlink(dir.path / "nowhere.json", dangling);
  CHECK(error_of(dangling.string()) ==
        dangling.string() + ": error: cannot read the scene file: no such file");
  CHECK(error_of("") == "<input>: error: cannot read the scene file: no file name given");
}

TEST_CASE("devices and pipes are refused without being read") {
  // /dev/zero never ends and a pipe with no writer blocks forever: reading either would hang.
  CHECK(error_of("/dev/zero") ==
        "/dev/zero: error: cannot read the scene file: it is not a regular file");
  TempDir dir;
  const fs::path fifo = dir.path / "pipe.json";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  CHECK(error_of(fifo.string()) ==
        fifo.string() + ": error: cannot read the scene file: it is not a regular file");
}

TEST_CASE("/dev/null reads as an empty file") {
  REQUIRE(read_input_file("/dev/null", "x").empty());
}

TEST_CASE("a file larger than the cap is refused before it is read") {
  TempDir dir;
  const std::string at_cap = dir.file("at_cap.json", "");
  fs::resize_file(at_cap, kMaxInputFileBytes);  // sparse: costs no disk
  CHECK(read_input_file(at_cap, "x").size() == kMaxInputFileBytes);
  const std::string over = dir.file("over.json", "");
  fs::resize_file(over, kMaxInputFileBytes + 1);
  CHECK(error_of(over) == over + ": error: cannot read the scene file: it is larger than 64 MiB");
}
