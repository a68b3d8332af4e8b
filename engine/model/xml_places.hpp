// Where each element, attribute and text of an XML file starts: the columns tinyxml2 does not give.
#pragma once

#include <cstddef>
#include <string>
#include <unordered_map>
#include <vector>

#include "dsl/diagnostics.hpp"

namespace tinyxml2 {
class XMLDocument;
class XMLElement;
class XMLNode;
}  // namespace tinyxml2

namespace selfsim {

/// The places of an XML text that tinyxml2 parsed: each element's `<name`, each attribute's
/// `name=`, each text's first character, found by a scan of the source and matched to the
/// parsed nodes in document order (so several elements on one line, attributes on continuation
/// lines and one attribute name in two elements of a line each get their own column). When the
/// scan and the parse disagree (it never should), a place falls back to tinyxml2's line alone.
class XmlPlaces {
 public:
  /// `text` must be the text `document` was parsed from, and outlive this object.
  XmlPlaces(const std::string& file, const std::string& text,
            const tinyxml2::XMLDocument& document);

  /// The place of `element` (its `<`), or of its attribute `attribute` when it has one by that
  /// name: FILE:LINE:COL, with the line's text for the caret.
  Diagnostic diagnostic(const tinyxml2::XMLNode* node, const std::string& message,
                        const char* attribute = nullptr) const;

  /// The file this text came from.
  const std::string& file() const { return file_; }

 private:
  struct Tag {
    std::size_t byte = 0;                                         // of '<'
    std::vector<std::pair<std::string, std::size_t>> attributes;  // name and its first byte
  };
  std::string file_;
  const std::string& text_;
  std::unordered_map<const tinyxml2::XMLNode*, Tag> places_;
};

}  // namespace selfsim
