// BehaviorTree.CPP's <include path="..."/>: files relative to the includer, their trees given to
// SubTree, and cycles, missing files, duplicate ids and the caps reported at the <include>.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "dsl/diagnostics.hpp"
#include "engine/bt/tree_io.hpp"
#include "engine/bt/tree_xml.hpp"
#include "engine/bt/tree_xml_include.hpp"
#include "tests/engine/bt/test_bt_fixtures.hpp"

using namespace selfsim;
using namespace selfsim::bt;
namespace fs = std::filesystem;

namespace {

const std::string kInclude = std::string(SELFSIM_SOURCE_DIR) + "/tests/data/trees/include/";

TreeReadOptions options() {
  TreeReadOptions read = selfsim::testing::toy_read_options();
  read.packages.use_environment = false;  // the test's packages only, whatever the machine has
  return read;
}

// The first line of the error reading `path` (FILE:LINE:COL: error: ...), or "(no error)".
std::string error_of(const std::string& path, const TreeReadOptions& read = options()) {
  return selfsim::testing::error_line([&] { load_tree(path, read); });
}

// A SubTree is a node over its BehaviorTree's body (with its own blackboard): look through it.
const Node& through_subtrees(const Node& node) {
  if (node.kind() == NodeKind::kSubTree) return through_subtrees(*node.children().at(0));
  return node;
}

std::string label_of(const Node& node) {
  return static_cast<const ActionNode&>(through_subtrees(node)).params().values().at("label");
}

// A fresh folder for files a test writes, removed when it ends.
struct ScratchFolder {
  fs::path path;
  explicit ScratchFolder(const std::string& name)
      : path(fs::temp_directory_path() / ("selfsim_include_" + name)) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~ScratchFolder() { fs::remove_all(path); }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name) << text;
  }
};

}  // namespace

TEST_CASE(
    "included files are found relative to the file that includes them, and their trees "
    "are SubTrees",
    "[bt][xml][include]") {
  // main.xml includes parts/carry.xml, which includes ../common/rest.xml (relative to parts/:
  // from main.xml's folder that path does not exist).
  const Tree tree = load_tree(kInclude + "main.xml", options());
  REQUIRE(tree.id() == "main");
  const Node& root = tree.root();
  REQUIRE(root.children().size() == 2);
  REQUIRE(root.children()[0]->kind() == NodeKind::kSubTree);
  const Node& carry = through_subtrees(*root.children()[0]);
  REQUIRE(carry.children().size() == 2);
  REQUIRE(label_of(*carry.children()[0]) == "carry");
  REQUIRE(label_of(*carry.children()[1]) == "rest");
  REQUIRE(label_of(*root.children()[1]) == "rest");
}

TEST_CASE("an include cycle is refused at the <include> that closes it", "[bt][xml][include]") {
  const std::string a = fs::weakly_canonical(kInclude + "cycle/a.xml").string();
  const std::string b = fs::weakly_canonical(kInclude + "cycle/b.xml").string();
  REQUIRE(error_of(kInclude + "cycle/a.xml") ==
          kInclude + "cycle/b.xml:2:12: error: <include> makes a cycle: " + quoted(a) +
              " includes " + quoted(b) + " includes " + quoted(a));
}

TEST_CASE("a missing included file is refused at its <include>, with the path looked for",
          "[bt][xml][include]") {
  // Two includes on one line: the column is the second one's path.
  REQUIRE(error_of(kInclude + "missing.xml") ==
          kInclude + "missing.xml:2:46: error: cannot read the included file " +
              quoted(kInclude + "nowhere/none.xml") + ": no such file");
}

TEST_CASE("a tree id defined in two files is refused, naming both places", "[bt][xml][include]") {
  // The files are taken in the order they are read: the file read, then what it includes.
  REQUIRE(error_of(kInclude + "duplicate.xml") ==
          kInclude +
              "common/rest.xml:2:17: error: two BehaviorTrees with ID `rest` (the other at " +
              kInclude + "duplicate.xml:6:3)");
}

TEST_CASE("ros_pkg finds the included file in a package on the package path",
          "[bt][xml][include]") {
  TreeReadOptions read = options();
  REQUIRE(error_of(kInclude + "from_package.xml", read) ==
          kInclude +
              "from_package.xml:2:12: error: package `my_trees` not found (looked in no "
              "directory: give --package-path or set ROS_PACKAGE_PATH)");
  read.packages.directories = {kInclude + "packages"};
  const Tree tree = load_tree(kInclude + "from_package.xml", read);
  REQUIRE(label_of(tree.root()) == "from the package");
}

TEST_CASE("a file reached twice is read once, and <include> takes only path and ros_pkg",
          "[bt][xml][include]") {
  const ScratchFolder folder("twice");
  folder.write("leaf.xml", "<root><BehaviorTree ID=\"leaf\"><scripted/></BehaviorTree></root>");
  folder.write("left.xml",
               "<root><include path=\"leaf.xml\"/><BehaviorTree ID=\"left\"><SubTree "
               "ID=\"leaf\"/></BehaviorTree></root>");
  folder.write("main.xml",
               "<root main_tree_to_execute=\"m\"><include path=\"left.xml\"/><include "
               "path=\"./leaf.xml\"/>\n<BehaviorTree ID=\"m\"><SubTree ID=\"left\"/>"
               "</BehaviorTree></root>");
  REQUIRE(error_of((folder.path / "main.xml").string()) == "(no error)");
  folder.write("bad.xml",
               "<root>\n  <include path=\"leaf.xml\" optional=\"true\"/>\n<BehaviorTree "
               "ID=\"m\"><scripted/></BehaviorTree></root>");
  REQUIRE(error_of((folder.path / "bad.xml").string()) ==
          (folder.path / "bad.xml").string() +
              ":2:28: error: unknown attribute `optional` on <include> (it takes path and "
              "ros_pkg)");
  folder.write("empty.xml",
               "<root>\n<include/>\n<BehaviorTree ID=\"m\"><scripted/></BehaviorTree></root>");
  REQUIRE(error_of((folder.path / "empty.xml").string()) ==
          (folder.path / "empty.xml").string() +
              ":2:1: error: an <include> needs a path (<include path=\"FILE.xml\"/>)");
}

TEST_CASE("the node cap holds across the included files together", "[bt][xml][include]") {
  // Ten trees a file in two files, each tree two SubTrees of the next: 2^20 nodes inlined.
  const ScratchFolder folder("cap");
  const auto trees = [](int from, int to) {
    std::string text;
    for (int i = from; i < to; ++i) {
      const std::string next = "t" + std::to_string(i + 1);
      text += "<BehaviorTree ID=\"t" + std::to_string(i) + "\"><Sequence><SubTree ID=\"" + next +
              "\"/><SubTree ID=\"" + next + "\"/></Sequence></BehaviorTree>\n";
    }
    return text;
  };
  folder.write("second.xml", "<root>\n" + trees(10, 20) +
                                 "<BehaviorTree ID=\"t20\"><scripted/></BehaviorTree>\n</root>");
  folder.write("first.xml", "<root main_tree_to_execute=\"t0\">\n<include path=\"second.xml\"/>\n" +
                                trees(0, 10) + "</root>");
  const std::string error = error_of((folder.path / "first.xml").string());
  REQUIRE_THAT(error, Catch::StartsWith((folder.path / "second.xml").string()) &&
                          Catch::EndsWith("error: the tree has more than 100000 nodes once its "
                                          "SubTrees are inlined"));
}

TEST_CASE("more included files than the cap are refused at the <include> past it",
          "[bt][xml][include]") {
  const ScratchFolder folder("many");
  // f0.xml includes f1.xml, which includes f2.xml, ...: f257.xml is the 257th included file.
  for (int i = 0; i <= kMaxIncludedFiles + 1; ++i) {
    const std::string next =
        i <= kMaxIncludedFiles ? "<include path=\"f" + std::to_string(i + 1) + ".xml\"/>" : "";
    folder.write("f" + std::to_string(i) + ".xml", "<root main_tree_to_execute=\"t0\">" + next +
                                                       "<BehaviorTree ID=\"t" + std::to_string(i) +
                                                       "\"><scripted/></BehaviorTree></root>");
  }
  REQUIRE(error_of((folder.path / "f0.xml").string()) ==
          (folder.path / ("f" + std::to_string(kMaxIncludedFiles) + ".xml")).string() +
              ":1:33: error: more than 256 included files");
}
