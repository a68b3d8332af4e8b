// Finding ROS packages on the package path, and the files robot descriptions name.
#include "engine/model/packages.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "dsl/names.hpp"

namespace selfsim {

namespace fs = std::filesystem;

namespace {

// How far below a package-path directory packages are looked for, and how many directories
// one search may open at most (a package path naming "/" must not scan the disk).
constexpr int kPackageDepth = 3;
constexpr int kMaxDirectoriesVisited = 20000;

bool is_dir(const fs::path& path) {
  std::error_code error;
  return fs::is_directory(path, error);
}

bool is_regular(const fs::path& path) {
  std::error_code error;
  return fs::is_regular_file(path, error);
}

// A directory named `name` with a package.xml, up to `depth` levels below `directory`.
std::string search_below(const fs::path& directory, const std::string& name, int depth,
                         int& visited) {
  if (depth == 0 || ++visited > kMaxDirectoriesVisited) return "";
  std::vector<fs::path> children;
  std::error_code error;
  for (fs::directory_iterator it(directory, error), end; !error && it != end; it.increment(error)) {
    std::error_code kind_error;
    if (it->is_directory(kind_error)) children.push_back(it->path());
  }
  std::sort(children.begin(), children.end());
  for (const fs::path& child : children) {
    if (child.filename() == name && is_regular(child / "package.xml")) return child.string();
  }
  for (const fs::path& child : children) {
    const std::string name_of = child.filename().string();
    if (!name_of.empty() && name_of[0] == '.') continue;  // .git, .cache, ...
    const std::string found = search_below(child, name, depth - 1, visited);
    if (!found.empty()) return found;
  }
  return "";
}

std::string directory_of(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

}  // namespace

std::vector<std::string> PackagePath::searched() const {
  std::vector<std::string> out;
  for (const std::string& directory : directories) {
    if (!directory.empty()) out.push_back(directory);
  }
  if (!use_environment) return out;
  const char* environment = std::getenv("ROS_PACKAGE_PATH");
  if (environment == nullptr) return out;
  const std::string text = environment;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t colon = std::min(text.find(':', start), text.size());
    if (colon > start) out.push_back(text.substr(start, colon - start));
    start = colon + 1;
  }
  return out;
}

std::string find_package(const PackagePath& path, const std::string& name) {
  const std::vector<std::string> directories = path.searched();
  for (const std::string& directory : directories) {
    fs::path root(directory);
    if (!is_dir(root)) continue;
    const fs::path normal = root.lexically_normal();
    const fs::path last =
        normal.filename().empty() ? normal.parent_path().filename() : normal.filename();
    if (last == name) return normal.string();
    if (is_dir(root / name)) return (root / name).lexically_normal().string();
  }
  int visited = 0;
  for (const std::string& directory : directories) {
    if (!is_dir(directory)) continue;
    const std::string found = search_below(directory, name, kPackageDepth, visited);
    if (!found.empty()) return fs::path(found).lexically_normal().string();
  }
  return "";
}

std::string resolve_resource(const std::string& uri, const std::string& referrer,
                             const PackagePath& path) {
  const std::string package_scheme = "package://";
  const std::string file_scheme = "file://";
  if (uri.compare(0, package_scheme.size(), package_scheme) == 0) {
    const std::string rest = uri.substr(package_scheme.size());
    const std::size_t slash = rest.find('/');
    const std::string name = rest.substr(0, slash);
    if (name.empty())
      throw std::runtime_error("the URI " + selfsim::quoted(uri) + " names no package");
    const std::string directory = find_package(path, name);
    if (directory.empty()) {
      const std::vector<std::string> searched = path.searched();
      std::string where;
      for (const std::string& d : searched)
        where += (where.empty() ? "" : ", ") + selfsim::quoted(d);
      throw std::runtime_error(
          "package " + selfsim::quoted(name) + " not found" +
          (where.empty() ? std::string(" (no package path: give --package-path DIR or set "
                                       "ROS_PACKAGE_PATH)")
                         : " in the package path (" + where + ")"));
    }
    return slash == std::string::npos ? directory : directory + rest.substr(slash);
  }
  std::string file = uri;
  if (uri.compare(0, file_scheme.size(), file_scheme) == 0) {
    file = uri.substr(file_scheme.size());
  } else {
    const std::size_t scheme = uri.find("://");
    if (scheme != std::string::npos) {
      throw std::runtime_error("the URI " + selfsim::quoted(uri) +
                               " has a scheme selfsim does not read (package:// and file:// it "
                               "does)");
    }
  }
  if (file.empty()) throw std::runtime_error("the URI " + selfsim::quoted(uri) + " names no file");
  return file[0] == '/' ? file : directory_of(referrer) + file;
}

}  // namespace selfsim
