// The files of one BehaviorTree.CPP XML tree: the file read and those its `<include>`s reach.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "engine/model/packages.hpp"

namespace tinyxml2 {
class XMLElement;
class XMLNode;
}  // namespace tinyxml2

namespace selfsim::bt {

/// The most files one tree may include, directly or through others (each counted once).
inline constexpr int kMaxIncludedFiles = 256;

/// The files of one XML tree read, each parsed once: the first is the file read, then every
/// file its `<include path="..."/>` elements reach, depth first (BehaviorTree.CPP 4's order). A
/// path is relative to the folder of the file that includes it (or, with `ros_pkg="NAME"`, to
/// package NAME's folder, found through `packages` as the robots' `package://` URIs are); a
/// file reached a second time by another way is read once; a cycle, a missing or unreadable
/// file, more than kMaxIncludedFiles files or more than 64 MiB in all are refused at the
/// `<include>`. Every file's root must be BehaviorTree.CPP 4's `<root>`.
class XmlSources {
 public:
  /// Parses `text` (of `file`) and every file it includes; throws InputError with the place.
  XmlSources(const std::string& text, const std::string& file, PackagePath packages);
  ~XmlSources();
  XmlSources(const XmlSources&) = delete;
  XmlSources& operator=(const XmlSources&) = delete;

  /// The `<root>` of every file, the file read first.
  const std::vector<const tinyxml2::XMLElement*>& roots() const { return roots_; }

  /// Throws InputError at `node` (or at its attribute `attribute`) in the file it is in:
  /// FILE:LINE:COL and the line with a caret.
  [[noreturn]] void fail(const tinyxml2::XMLNode* node, const std::string& message,
                         const char* attribute = nullptr) const;
  /// The file `node` is in (empty when it is in none of them).
  const std::string& file_of(const tinyxml2::XMLNode* node) const;
  /// `FILE:LINE:COL` of `node`, for a message that points at a second place.
  std::string where(const tinyxml2::XMLNode* node) const;

 private:
  struct Source;
  void add(const std::string& text, const std::string& file);
  void read_includes(std::size_t index);
  std::string resolve(const tinyxml2::XMLElement* include, const std::string& from) const;

  std::vector<std::unique_ptr<Source>> sources_;
  std::vector<const tinyxml2::XMLElement*> roots_;
  PackagePath packages_;
  std::vector<std::string> reading_;  // the files being read, outermost first (for cycles)
  std::size_t bytes_ = 0;
};

}  // namespace selfsim::bt
