// The XML place finder: a scan of start tags, attributes and texts, matched to tinyxml2's nodes.
#include "engine/model/xml_places.hpp"

#include <tinyxml2.h>

#include <cstring>

#include "dsl/input_file.hpp"

namespace selfsim {

namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

struct ScannedTag {
  std::size_t byte = 0;
  std::string name;
  std::vector<std::pair<std::string, std::size_t>> attributes;
};

struct ScannedText {
  int line = 0;          // of its first character, as tinyxml2 counts a text's line
  std::size_t byte = 0;  // its first character that is not white space (or `<![CDATA[`)
};

// The start tags and the texts that are not white space, in document order, read the way
// tinyxml2 reads markup: comments to `-->`, CDATA to `]]>`, `<?` to `?>`, other `<!` to `>`.
class Scanner {
 public:
  explicit Scanner(const std::string& text) : text_(text) { scan(); }
  std::vector<ScannedTag> tags;
  std::vector<ScannedText> texts;

 private:
  void scan() {
    std::size_t i = bom_length(text_);
    while (i < text_.size()) {
      if (text_[i] != '<') {
        const std::size_t end = std::min(text_.find('<', i), text_.size());
        std::size_t first = i;
        while (first < end && is_blank(text_[first])) ++first;
        if (first < end) texts.push_back({line_at(first), first});
        i = end;
      } else if (starts(i, "<!--")) {
        i = past(i + 4, "-->");
      } else if (starts(i, "<![CDATA[")) {
        texts.push_back({line_at(i), i});
        i = past(i + 9, "]]>");
      } else if (starts(i, "<?")) {
        i = past(i + 2, "?>");
      } else if (starts(i, "<!") || starts(i, "</")) {
        i = past(i + 2, ">");
      } else {
        i = start_tag(i);
      }
    }
  }

  std::size_t start_tag(std::size_t i) {
    ScannedTag tag;
    tag.byte = i;
    std::size_t j = i + 1;
    while (j < text_.size() && !is_blank(text_[j]) && text_[j] != '/' && text_[j] != '>') ++j;
    tag.name = text_.substr(i + 1, j - i - 1);
    while (j < text_.size()) {
      while (j < text_.size() && is_blank(text_[j])) ++j;
      if (j >= text_.size() || text_[j] == '>' || text_[j] == '/') break;
      const std::size_t name_start = j;
      while (j < text_.size() && !is_blank(text_[j]) && text_[j] != '=' && text_[j] != '>' &&
             text_[j] != '/') {
        ++j;
      }
      tag.attributes.emplace_back(text_.substr(name_start, j - name_start), name_start);
      while (j < text_.size() && (is_blank(text_[j]) || text_[j] == '=')) ++j;
      if (j >= text_.size() || (text_[j] != '"' && text_[j] != '\'')) break;
      j = past(j + 1, std::string(1, text_[j]).c_str());
    }
    tags.push_back(std::move(tag));
    return past(j, ">");
  }

  bool starts(std::size_t i, const char* prefix) const {
    return text_.compare(i, std::strlen(prefix), prefix) == 0;
  }

  std::size_t past(std::size_t from, const char* end) const {
    const std::size_t found = text_.find(end, std::min(from, text_.size()));
    return found == std::string::npos ? text_.size() : found + std::strlen(end);
  }

  // Lines are counted forward only: every call asks for a byte at or after the last one.
  int line_at(std::size_t byte) {
    for (; counted_ < byte && counted_ < text_.size(); ++counted_) {
      if (text_[counted_] == '\n') ++line_;
    }
    return line_;
  }

  const std::string& text_;
  std::size_t counted_ = 0;
  int line_ = 1;
};

bool counts_as_text(const tinyxml2::XMLText* text) {
  if (text->CData()) return true;
  const char* value = text->Value();
  for (; value != nullptr && *value != '\0'; ++value) {
    if (!is_blank(*value)) return true;
  }
  return false;
}

}  // namespace

XmlPlaces::XmlPlaces(const std::string& file, const std::string& text,
                     const tinyxml2::XMLDocument& document)
    : file_(file), text_(text) {
  const Scanner scanned(text);
  std::size_t next_tag = 0;
  std::size_t next_text = 0;
  // Pre-order over the parsed nodes, matched one for one to the scan; the first disagreement
  // ends the matching (the nodes after it keep their line only).
  std::vector<const tinyxml2::XMLNode*> pending;
  for (const tinyxml2::XMLNode* child = document.LastChild(); child;
       child = child->PreviousSibling()) {
    pending.push_back(child);
  }
  while (!pending.empty()) {
    const tinyxml2::XMLNode* node = pending.back();
    pending.pop_back();
    if (const tinyxml2::XMLElement* element = node->ToElement()) {
      if (next_tag >= scanned.tags.size() || scanned.tags[next_tag].name != element->Name()) {
        return;
      }
      const ScannedTag& tag = scanned.tags[next_tag++];
      places_[node] = Tag{tag.byte, tag.attributes};
    } else if (const tinyxml2::XMLText* text_node = node->ToText()) {
      if (counts_as_text(text_node)) {
        if (next_text >= scanned.texts.size() ||
            scanned.texts[next_text].line != text_node->GetLineNum()) {
          return;
        }
        places_[node] = Tag{scanned.texts[next_text++].byte, {}};
      }
    }
    for (const tinyxml2::XMLNode* child = node->LastChild(); child;
         child = child->PreviousSibling()) {
      pending.push_back(child);
    }
  }
}

Diagnostic XmlPlaces::diagnostic(const tinyxml2::XMLNode* node, const std::string& message,
                                 const char* attribute) const {
  Diagnostic out;
  out.message = message;
  out.place.file = file_;
  if (node == nullptr) return out;
  const auto found = places_.find(node);
  if (found == places_.end()) {
    out.place.line = node->GetLineNum();
    return out;
  }
  std::size_t byte = found->second.byte;
  if (attribute != nullptr) {
    for (const auto& [name, start] : found->second.attributes) {
      if (name == attribute) byte = start;
    }
  }
  out.place = place_at_byte(file_, text_, byte);
  // Columns count from after a byte-order mark, as the other readers count them.
  if (out.place.line == 1) out.place.column -= static_cast<int>(bom_length(text_));
  out.source_line = line_at_byte(text_, byte);
  return out;
}

}  // namespace selfsim
