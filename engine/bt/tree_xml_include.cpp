// Reading the files of an XML tree: each parsed and checked once, `<include>`s followed.
#include "engine/bt/tree_xml_include.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <filesystem>
#include <utility>

#include "dsl/diagnostics.hpp"
#include "dsl/input_file.hpp"
#include "dsl/names.hpp"
#include "engine/model/xml_places.hpp"

namespace selfsim::bt {

namespace fs = std::filesystem;

namespace {

// One name for each file however it is reached ("a/../b.xml", links), for cycles and repeats.
std::string canonical_of(const std::string& path) {
  std::error_code error;
  const fs::path canonical = fs::weakly_canonical(path, error);
  return error ? fs::absolute(path, error).lexically_normal().string() : canonical.string();
}

}  // namespace

struct XmlSources::Source {
  std::string file;
  std::string text;
  tinyxml2::XMLDocument document;
  std::unique_ptr<XmlPlaces> places;
};

XmlSources::XmlSources(const std::string& text, const std::string& file, PackagePath packages)
    : packages_(std::move(packages)) {
  add(text, file);
  reading_.push_back(canonical_of(file));
  read_includes(0);
}

XmlSources::~XmlSources() = default;

void XmlSources::fail(const tinyxml2::XMLNode* node, const std::string& message,
                      const char* attribute) const {
  for (const auto& source : sources_) {
    if (node != nullptr && node->GetDocument() == &source->document) {
      throw InputError(source->places->diagnostic(node, message, attribute));
    }
  }
  Diagnostic diagnostic;
  diagnostic.place.file = sources_.empty() ? "" : sources_.back()->file;
  diagnostic.message = message;
  throw InputError(diagnostic);
}

const std::string& XmlSources::file_of(const tinyxml2::XMLNode* node) const {
  static const std::string kNone;
  for (const auto& source : sources_) {
    if (node != nullptr && node->GetDocument() == &source->document) return source->file;
  }
  return kNone;
}

std::string XmlSources::where(const tinyxml2::XMLNode* node) const {
  try {
    fail(node, "");
  } catch (const InputError& error) {
    const SourcePlace& place = error.diagnostic().place;
    return place.file + ":" + std::to_string(place.line) +
           (place.column > 0 ? ":" + std::to_string(place.column) : "");
  }
}

void XmlSources::add(const std::string& text, const std::string& file) {
  require_utf8(text, file);
  sources_.push_back(std::make_unique<Source>());
  Source& source = *sources_.back();
  source.file = file;
  source.text = text;
  bytes_ += text.size();
  if (source.document.Parse(source.text.c_str(), source.text.size()) != tinyxml2::XML_SUCCESS) {
    Diagnostic diagnostic;
    diagnostic.place.file = file;
    diagnostic.place.line = source.document.ErrorLineNum();
    const char* detail = source.document.ErrorStr();
    diagnostic.message = std::string("malformed XML: ") + (detail ? detail : "?");
    throw InputError(diagnostic);
  }
  source.places = std::make_unique<XmlPlaces>(source.file, source.text, source.document);
  const tinyxml2::XMLElement* root = source.document.RootElement();
  if (root == nullptr) {
    Diagnostic diagnostic;
    diagnostic.place.file = file;
    diagnostic.place.line = 1;
    diagnostic.message = "expected a BehaviorTree.CPP <root> element";
    throw InputError(diagnostic);
  }
  if (std::string(root->Name()) != "root") fail(root, "expected a BehaviorTree.CPP <root> element");
  // BehaviorTree.CPP 4 reads a file without BTCPP_format (with a warning): so does selfsim.
  const char* format = root->Attribute("BTCPP_format");
  if (format != nullptr && std::string(format) != "4") {
    fail(root,
         "only BehaviorTree.CPP v4 XML is read: <root BTCPP_format=\"4\">, got "
         "BTCPP_format=\"" +
             std::string(format) + "\"",
         "BTCPP_format");
  }
  for (const tinyxml2::XMLAttribute* a = root->FirstAttribute(); a; a = a->Next()) {
    const std::string key = a->Name();
    if (key != "BTCPP_format" && key != "main_tree_to_execute") {
      fail(root,
           "unknown attribute " + quoted(key) +
               " on <root> (it takes BTCPP_format and main_tree_to_execute)",
           a->Name());
    }
  }
  roots_.push_back(root);
}

std::string XmlSources::resolve(const tinyxml2::XMLElement* include,
                                const std::string& from) const {
  for (const tinyxml2::XMLAttribute* a = include->FirstAttribute(); a; a = a->Next()) {
    const std::string key = a->Name();
    if (key != "path" && key != "ros_pkg") {
      fail(include,
           "unknown attribute " + quoted(key) + " on <include> (it takes path and ros_pkg)",
           a->Name());
    }
  }
  if (include->FirstChild() != nullptr) fail(include->FirstChild(), "an <include> has no content");
  const char* path_text = include->Attribute("path");
  if (path_text == nullptr || *path_text == '\0') {
    fail(include, "an <include> needs a path (<include path=\"FILE.xml\"/>)");
  }
  const fs::path path(path_text);
  if (const char* package = include->Attribute("ros_pkg")) {
    if (path.is_absolute()) {
      // BehaviorTree.CPP ignores ros_pkg then, with a warning; refused rather than ignored.
      fail(include,
           "an <include> with ros_pkg takes a path relative to the package, got the absolute " +
               quoted(path_text),
           "path");
    }
    const std::string folder = find_package(packages_, package);
    if (folder.empty()) {
      std::string searched;
      for (const std::string& directory : packages_.searched()) {
        searched += (searched.empty() ? "" : ", ") + quoted(directory);
      }
      fail(include,
           "package " + quoted(package) + " not found (looked in " +
               (searched.empty() ? std::string("no directory: give --package-path or set "
                                               "ROS_PACKAGE_PATH")
                                 : searched) +
               ")",
           "ros_pkg");
    }
    return (fs::path(folder) / path).string();
  }
  if (path.is_absolute()) return path.string();
  // Relative to the including file's folder (a text read from no file: the working folder).
  return (fs::path(from).parent_path() / path).string();
}

void XmlSources::read_includes(std::size_t index) {
  // The included files are read depth first, each before the next <include> of its includer.
  for (const tinyxml2::XMLElement* include = roots_[index]->FirstChildElement("include"); include;
       include = include->NextSiblingElement("include")) {
    const std::string path = resolve(include, sources_[index]->file);
    if (const std::string problem = input_file_problem(path); !problem.empty()) {
      fail(include, "cannot read the included file " + quoted(path) + ": " + problem, "path");
    }
    const std::string canonical = canonical_of(path);
    if (std::find(reading_.begin(), reading_.end(), canonical) != reading_.end()) {
      std::string cycle;
      for (auto it = std::find(reading_.begin(), reading_.end(), canonical); it != reading_.end();
           ++it) {
        cycle += selfsim::quoted(*it) + " includes ";
      }
      fail(include, "<include> makes a cycle: " + cycle + quoted(canonical), "path");
    }
    bool seen = false;
    for (const auto& source : sources_) {
      seen = seen || canonical_of(source->file) == canonical;
    }
    if (seen) continue;  // reached again by another way: its trees are already there
    if (static_cast<int>(sources_.size()) > kMaxIncludedFiles) {
      fail(include, "more than " + std::to_string(kMaxIncludedFiles) + " included files");
    }
    std::string text;
    try {
      text = read_input_file(path, "the included behaviour tree file");
    } catch (const InputError& unreadable) {
      fail(include, unreadable.diagnostic().message, "path");
    }
    if (bytes_ + text.size() > kMaxInputFileBytes) {
      fail(include, "the tree's files are larger than 64 MiB together with " + quoted(path));
    }
    add(text, path);
    reading_.push_back(canonical);
    read_includes(sources_.size() - 1);
    reading_.pop_back();
  }
}

}  // namespace selfsim::bt
