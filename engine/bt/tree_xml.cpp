// BehaviorTree.CPP v4 XML through tinyxml2: node kinds to element names, params to ports.
#include "engine/bt/tree_xml.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <iterator>
#include <map>
#include <set>
#include <utility>

#include "dsl/diagnostics.hpp"
#include "dsl/input_file.hpp"
#include "dsl/names.hpp"
#include "engine/bt/btcpp_rules.hpp"
#include "engine/bt/tree_blackboard.hpp"
#include "engine/bt/tree_flow.hpp"
#include "engine/bt/tree_xml_include.hpp"

namespace selfsim::bt {

namespace {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

// Reads elements into nodes, throwing InputError at FILE:LINE:COL of the element or attribute.
class XmlReader {
 public:
  XmlReader(const XmlSources& sources, const TreeReadOptions& options,
            const std::map<std::string, const XMLElement*>& trees)
      : sources_(sources), options_(options), trees_(trees) {}

  /// Reads the defaults a `<TreeNodesModel>` declares (`<input_port name="..." default="..."/>`),
  /// applied to the nodes of that type that leave the port out; anything else in it is refused.
  void read_models(const XMLElement* models) {
    only_elements(models);
    only_attributes(models, {}, false);
    for (const XMLElement* model = models->FirstChildElement(); model;
         model = model->NextSiblingElement()) {
      const std::string category = model->Name();
      static const std::vector<std::string> kCategories = {"Action", "Condition", "Control",
                                                           "Decorator", "SubTree"};
      if (std::find(kCategories.begin(), kCategories.end(), category) == kCategories.end()) {
        fail(model, "unknown <" + category +
                        "> in <TreeNodesModel> (it holds Action, Condition, "
                        "Control, Decorator and SubTree models)" +
                        did_you_mean(category, kCategories));
      }
      only_attributes(model, {"ID"}, false);
      const std::string id = id_of(model);
      if (id.empty()) fail(model, "a node model needs an ID");
      for (const XMLElement* port = model->FirstChildElement(); port;
           port = port->NextSiblingElement()) {
        const std::string kind = port->Name();
        if (kind == "MetadataFields") continue;  // Groot2's notes, for people only
        if (kind != "input_port" && kind != "output_port" && kind != "inout_port") {
          fail(port, "unknown <" + kind +
                         "> in a node model (ports are input_port, "
                         "output_port and inout_port)");
        }
        only_attributes(port, {"name", "type", "default", "description"}, false);
        const char* name = port->Attribute("name");
        if (name == nullptr) fail(port, "a port model needs a name");
        if (const char* value = port->Attribute("default")) defaults_[id].set(name, value);
      }
    }
  }

  [[noreturn]] void fail(const XMLElement* element, const std::string& message,
                         const char* attribute = nullptr) const {
    sources_.fail(element, message, attribute);
  }

  std::unique_ptr<Node> tree_body(const XMLElement* tree) {
    only_elements(tree);
    const XMLElement* first = tree->FirstChildElement();
    if (first == nullptr) fail(tree, "BehaviorTree " + quoted(id_of(tree)) + " has no root node");
    if (first->NextSiblingElement() != nullptr) {
      fail(first->NextSiblingElement(), "a BehaviorTree has exactly one root node");
    }
    return node(first);
  }

  /// Fails at text or CDATA inside `element`: a tree is elements and attributes only, and
  /// text there would be silently dropped (white space between elements is fine).
  void only_elements(const XMLElement* element) const {
    for (const tinyxml2::XMLNode* child = element->FirstChild(); child;
         child = child->NextSibling()) {
      const tinyxml2::XMLText* text = child->ToText();
      if (text == nullptr) continue;
      const std::string value = text->Value() != nullptr ? text->Value() : "";
      if (!text->CData() && value.find_first_not_of(" \t\r\n") == std::string::npos) continue;
      sources_.fail(text, std::string(text->CData() ? "CDATA" : "text") + " inside <" +
                              element->Name() +
                              ">: a tree holds only elements and attributes (parameters are "
                              "attributes)");
    }
  }

  static std::string id_of(const XMLElement* element) {
    const char* id = element->Attribute("ID");
    return id == nullptr ? "" : id;
  }

 private:
  // `scripts`: a node's element, which may carry pre/post-condition scripts (`_skipIf`, ...).
  void only_attributes(const XMLElement* element, const std::vector<std::string>& allowed,
                       bool scripts = true) const {
    for (const tinyxml2::XMLAttribute* a = element->FirstAttribute(); a; a = a->Next()) {
      const std::string key = a->Name();
      if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
      if (scripts && is_node_script_attribute(key)) continue;
      fail(element,
           "unknown attribute " + quoted(key) + " on <" + element->Name() + ">" +
               did_you_mean(key, allowed),
           a->Name());
    }
  }

  int int_attribute(const XMLElement* element, const char* key, int fallback) const {
    const char* text = element->Attribute(key);
    if (text == nullptr || !blackboard_reference(text).empty()) return fallback;
    // Strictly: the whole text an integer within int (tinyxml2's query reads "1.5" as 1 and
    // wraps large values).
    errno = 0;
    char* end = nullptr;
    const long long value = std::strtoll(text, &end, 10);
    if (end == text || *end != '\0' || errno == ERANGE || value < INT_MIN || value > INT_MAX) {
      fail(element, "attribute " + quoted(key) + " must be an integer, got " + quoted(text), key);
    }
    return static_cast<int>(value);
  }

  std::vector<std::unique_ptr<Node>> children(const XMLElement* element) {
    std::vector<std::unique_ptr<Node>> out;
    for (const XMLElement* child = element->FirstChildElement(); child;
         child = child->NextSiblingElement()) {
      out.push_back(node(child));
    }
    return out;
  }

  std::unique_ptr<Node> only_child(const XMLElement* element) {
    std::vector<std::unique_ptr<Node>> list = children(element);
    if (list.size() != 1) {
      fail(element, std::string("<") + element->Name() + "> needs exactly one child, has " +
                        std::to_string(list.size()));
    }
    return std::move(list[0]);
  }

  std::unique_ptr<Node> node(const XMLElement* element) {
    // SubTrees can multiply a small file into a huge tree: refuse beyond a bound.
    if (++nodes_ > kMaxTreeNodes) {
      fail(element, "the tree has more than " + std::to_string(kMaxTreeNodes) +
                        " nodes once its SubTrees are inlined");
    }
    only_elements(element);
    // Depth counts inlined SubTrees too: a chain of them nests as deep as one tree would.
    if (depth_ >= kMaxTreeDepth) {
      fail(element, "the tree is nested deeper than " + std::to_string(kMaxTreeDepth) +
                        " nodes once its SubTrees are inlined");
    }
    for (const tinyxml2::XMLAttribute* a = element->FirstAttribute(); a; a = a->Next()) {
      const std::string problem = check_tree_text(a->Value());
      if (!problem.empty()) {
        fail(element, "attribute " + quoted(a->Name()) + ": " + problem, a->Name());
      }
    }
    ++depth_;  // an error ends the whole read: no need to unwind the count
    std::unique_ptr<Node> made = make(element);
    --depth_;
    const char* name = element->Attribute("name");
    if (name != nullptr && made->name().empty()) made->set_name(name);
    try {
      made->set_scripts(read_node_scripts(attributes(element)));
    } catch (const NodeSpecError& error) {
      fail(element, error.what());
    }
    made->set_place(SourcePlace{sources_.file_of(element), element->GetLineNum(), 0, ""});
    return made;
  }

  static std::map<std::string, std::string> attributes(const XMLElement* element) {
    std::map<std::string, std::string> out;
    for (const tinyxml2::XMLAttribute* a = element->FirstAttribute(); a; a = a->Next()) {
      out[a->Name()] = a->Value();
    }
    return out;
  }

  std::unique_ptr<Node> action_node(const XMLElement* element, const std::string& action) {
    ActionParams params;
    for (const tinyxml2::XMLAttribute* a = element->FirstAttribute(); a; a = a->Next()) {
      const std::string key = a->Name();
      if (key == "ID" || key == "name" || is_node_script_attribute(key)) continue;
      params.set(key, a->Value());
    }
    if (const auto model = defaults_.find(action); model != defaults_.end()) {
      for (const auto& [key, value] : model->second.values()) {
        if (!params.has(key)) params.set(key, value);
      }
    }
    const std::string problem = check_action_node(options_, action, params, nullptr);
    if (!problem.empty()) fail(element, problem);
    if (element->FirstChildElement() != nullptr) {
      fail(element, "an action node has no children");
    }
    return std::make_unique<ActionNode>(*options_.registry, action, params);
  }

  std::unique_ptr<Node> make(const XMLElement* element) {
    const std::string tag = element->Name();
    if (tag == "Sequence" || tag == "Fallback" || tag == "ReactiveSequence") {
      only_attributes(element, {"name"});
      auto list = children(element);
      if (tag == "Sequence") return std::make_unique<Sequence>(std::move(list));
      if (tag == "Fallback") return std::make_unique<Fallback>(std::move(list));
      return std::make_unique<ReactiveSequence>(std::move(list));
    }
    if (tag == "Parallel") {
      only_attributes(element, {"name", "success_count", "failure_count"});
      auto list = children(element);
      const int count = static_cast<int>(list.size());
      const int success = int_attribute(element, "success_count", -1);
      const int failure = int_attribute(element, "failure_count", 1);
      for (int threshold : {success, failure}) {
        const int resolved = threshold < 0 ? count + threshold + 1 : threshold;
        if (count > 0 && (resolved < 1 || resolved > count)) {
          fail(element, "threshold " + std::to_string(threshold) + " does not fit " +
                            std::to_string(count) + " children");
        }
      }
      return std::make_unique<Parallel>(std::move(list), success, failure);
    }
    if (tag == "Inverter") {
      only_attributes(element, {"name"});
      return std::make_unique<Inverter>(only_child(element));
    }
    if (tag == "SequenceWithMemory" || tag == "SequenceStar" || tag == "ReactiveFallback" ||
        tag == "IfThenElse" || tag == "WhileDoElse") {
      only_attributes(element, {"name"});
      auto list = children(element);
      // SequenceStar: BehaviorTree.CPP 3's name of SequenceWithMemory, kept for old files.
      if (tag == "SequenceWithMemory" || tag == "SequenceStar")
        return std::make_unique<SequenceWithMemory>(std::move(list));
      if (tag == "ReactiveFallback") return std::make_unique<ReactiveFallback>(std::move(list));
      if (list.size() != 2 && list.size() != 3) {
        fail(element, "<" + tag + "> needs 2 or 3 children (condition, then, else), has " +
                          std::to_string(list.size()));
      }
      return std::make_unique<IfThenElse>(std::move(list), tag == "WhileDoElse");
    }
    if (tag == "Repeat") {
      only_attributes(element, {"name", "num_cycles"});
      if (element->Attribute("num_cycles") == nullptr) fail(element, "<Repeat> needs num_cycles");
      const int cycles = int_attribute(element, "num_cycles", 1);
      if (cycles < -1 || cycles > kMaxRepeatCycles) {
        fail(element, "num_cycles must be -1 (for ever) or from 0 to " +
                          std::to_string(kMaxRepeatCycles) + ", got " + std::to_string(cycles));
      }
      auto made = std::make_unique<Repeat>(only_child(element), cycles);
      made->set_count_key(blackboard_reference(element->Attribute("num_cycles")));
      return made;
    }
    if (tag == "KeepRunningUntilFailure") {
      only_attributes(element, {"name"});
      return std::make_unique<KeepRunningUntilFailure>(only_child(element));
    }
    if (tag == "AlwaysSuccess" || tag == "AlwaysFailure") {
      only_attributes(element, {"name"});
      if (element->FirstChildElement() != nullptr) {
        fail(element->FirstChildElement(), "<" + tag + "> has no children");
      }
      return std::make_unique<Constant>(tag == "AlwaysSuccess");
    }
    if (tag == "ForceSuccess" || tag == "ForceFailure") {
      only_attributes(element, {"name"});
      return std::make_unique<Force>(only_child(element), tag == "ForceSuccess");
    }
    if (tag == "RetryUntilSuccessful") {
      only_attributes(element, {"name", "num_attempts"});
      if (element->Attribute("num_attempts") == nullptr) {
        fail(element, "<RetryUntilSuccessful> needs num_attempts");
      }
      const int attempts = int_attribute(element, "num_attempts", 1);
      if (attempts < 1 || attempts > kMaxRetryAttempts) {
        fail(element, "num_attempts must be from 1 to " + std::to_string(kMaxRetryAttempts) +
                          " (no endless retries), got " + std::to_string(attempts));
      }
      auto made = std::make_unique<Retry>(only_child(element), attempts);
      made->set_count_key(blackboard_reference(element->Attribute("num_attempts")));
      return made;
    }
    if (tag == "Sleep") return sleep_node(element);
    if (tag == "Condition" || tag == kClauseConditionId) {
      if (tag == "Condition" && id_of(element) != kClauseConditionId) {
        fail(element, "unknown condition " + quoted(id_of(element)) + "; selfsim conditions are <" +
                          "Condition ID=\"" + kClauseConditionId + "\" clause=\"...\"/>");
      }
      only_attributes(element, {"ID", "name", "clause"});
      const char* clause = element->Attribute("clause");
      if (clause == nullptr) fail(element, "a Condition needs the attribute `clause`");
      std::string problem;
      std::unique_ptr<ConditionNode> made = make_condition_node(options_, clause, &problem);
      if (!made) fail(element, problem);
      return made;
    }
    if (tag == "Action") {
      const std::string id = id_of(element);
      if (id.empty()) fail(element, "an <Action> needs an ID naming the action type");
      return action_node(element, id);
    }
    if (tag == "SubTree") {
      std::map<std::string, std::string> remap;
      bool autoremap = false;
      for (const tinyxml2::XMLAttribute* a = element->FirstAttribute(); a; a = a->Next()) {
        const std::string key = a->Name();
        if (key == "ID" || key == "name" || is_node_script_attribute(key)) continue;
        if (key == "_autoremap") {
          if (a->QueryBoolValue(&autoremap) != tinyxml2::XML_SUCCESS) {
            fail(element, "attribute `_autoremap` must be true or false, got " + quoted(a->Value()),
                 a->Name());
          }
          continue;
        }
        remap[key] = a->Value();
      }
      if (element->FirstChildElement() != nullptr) {
        fail(element->FirstChildElement(), "a <SubTree> has no children");
      }
      const std::string id = id_of(element);
      const auto found = trees_.find(id);
      if (found == trees_.end()) fail(element, "no BehaviorTree with ID " + quoted(id));
      if (std::find(stack_.begin(), stack_.end(), id) != stack_.end()) {
        fail(element, "SubTree " + quoted(id) + " includes itself");
      }
      stack_.push_back(id);
      std::unique_ptr<Node> body = tree_body(found->second);
      stack_.pop_back();
      try {
        return std::make_unique<SubTreeNode>(id, remap, autoremap, std::move(body));
      } catch (const NodeSpecError& error) {
        fail(element, error.what());
      }
    }
    const auto& blackboard_nodes = blackboard_node_names();
    if (std::find(blackboard_nodes.begin(), blackboard_nodes.end(), tag) !=
        blackboard_nodes.end()) {
      try {
        return make_port_node(tag, attributes(element), children(element));
      } catch (const NodeSpecError& error) {
        fail(element, error.what());
      }
    }
    if (options_.registry != nullptr && options_.registry->find(tag) != nullptr) {
      return action_node(element, tag);  // the compact form <grab object="..."/>
    }
    // The node names this reader takes, in the order its message gives them.
    static const char* const kRead[] = {"Sequence",
                                        "Fallback",
                                        "ReactiveSequence",
                                        "Parallel",
                                        "Inverter",
                                        "RetryUntilSuccessful",
                                        "AlwaysSuccess",
                                        "AlwaysFailure",
                                        "ForceSuccess",
                                        "ForceFailure",
                                        "SequenceWithMemory",
                                        "SequenceStar",
                                        "ReactiveFallback",
                                        "IfThenElse",
                                        "WhileDoElse",
                                        "Repeat",
                                        "KeepRunningUntilFailure",
                                        "Sleep"};
    std::vector<std::string> known(std::begin(kRead), std::end(kRead));
    known.insert(known.end(), blackboard_nodes.begin(), blackboard_nodes.end());
    known.insert(known.end(), {"Condition", "Action"});
    std::string reads;
    for (const std::string& name : known) reads += name + ", ";
    reads = "selfsim reads " + reads.substr(0, reads.size() - 2) + " and registered actions";
    const auto& builtins = btcpp_builtin_nodes();
    if (std::find(builtins.begin(), builtins.end(), tag) != builtins.end()) {
      fail(element, "<" + tag + "> is a BehaviorTree.CPP built-in that selfsim does not read (" +
                        reads + ")");
    }
    if (options_.registry != nullptr) {
      for (const std::string& name : options_.registry->names()) known.push_back(name);
    }
    fail(element, "unknown node <" + tag + "> (" + reads + ")" + did_you_mean(tag, known));
  }

  // BehaviorTree.CPP's <Sleep msec="..."/>: selfsim's `wait` for msec / 1000 seconds (written
  // back as <wait seconds="..."/>, which behaves the same).
  std::unique_ptr<Node> sleep_node(const XMLElement* element) {
    only_attributes(element, {"name", "msec"});
    const char* msec = element->Attribute("msec");
    if (msec == nullptr) fail(element, "<Sleep> needs msec (the milliseconds it sleeps)");
    std::string problem;
    const std::string seconds = sleep_seconds(msec, &problem);
    if (!problem.empty()) fail(element, problem, "msec");
    if (element->FirstChildElement() != nullptr) {
      fail(element->FirstChildElement(), "<Sleep> has no children");
    }
    if (options_.registry != nullptr && options_.registry->find("wait") == nullptr) {
      fail(element, "<Sleep> is read as selfsim's `wait` action, which the registry lacks");
    }
    const ActionParams params{{"seconds", seconds}};
    const std::string check = check_action_node(options_, "wait", params, nullptr);
    if (!check.empty())
      fail(element, "<Sleep msec=\"" + std::string(msec) + "\"> as `wait`: " + check, "msec");
    return std::make_unique<ActionNode>(*options_.registry, "wait", params);
  }

  const XmlSources& sources_;
  const TreeReadOptions& options_;
  const std::map<std::string, const XMLElement*>& trees_;
  std::map<std::string, ActionParams> defaults_;  // node type: port defaults of its model
  std::vector<std::string> stack_;
  long nodes_ = 0;
  int depth_ = 0;
};

}  // namespace

Tree load_tree_xml(const std::string& text, const std::string& file,
                   const TreeReadOptions& options) {
  const XmlSources sources(text, file, options.packages);
  // The trees of every file, included ones too, are known to SubTree (BehaviorTree.CPP's
  // registry of trees); main_tree_to_execute is the read file's (an included one's is ignored).
  std::map<std::string, const XMLElement*> trees;
  std::vector<std::string> order;
  std::vector<const XMLElement*> models;
  for (const XMLElement* root : sources.roots()) {
    const XMLElement* file_models = nullptr;
    for (const XMLElement* child = root->FirstChildElement(); child;
         child = child->NextSiblingElement()) {
      const std::string tag = child->Name();
      if (tag == "TreeNodesModel") {
        if (file_models != nullptr) sources.fail(child, "a second <TreeNodesModel>");
        file_models = child;
        models.push_back(child);
        continue;
      }
      if (tag == "include") continue;  // read by XmlSources
      if (tag != "BehaviorTree") sources.fail(child, "unexpected <" + tag + "> in <root>");
      for (const tinyxml2::XMLAttribute* a = child->FirstAttribute(); a; a = a->Next()) {
        if (std::string(a->Name()) != "ID") {
          sources.fail(
              child, "unknown attribute " + quoted(a->Name()) + " on <BehaviorTree> (it takes ID)",
              a->Name());
        }
      }
      const std::string id = XmlReader::id_of(child);
      if (id.empty()) sources.fail(child, "a BehaviorTree needs an ID");
      if (const auto [there, added] = trees.emplace(id, child); !added) {
        sources.fail(child,
                     "two BehaviorTrees with ID " + quoted(id) + " (the other at " +
                         sources.where(there->second) + ")",
                     "ID");
      }
      order.push_back(id);
    }
  }
  const XMLElement* root = sources.roots().front();
  if (trees.empty()) sources.fail(root, "no <BehaviorTree> in the file");
  std::string main;
  if (const char* named = root->Attribute("main_tree_to_execute")) {
    main = named;
    if (trees.count(main) == 0) {
      sources.fail(root,
                   "main_tree_to_execute names " + quoted(main) +
                       ", which is not a BehaviorTree here" + did_you_mean(main, order),
                   "main_tree_to_execute");
    }
  } else if (trees.size() == 1) {
    main = order[0];
  } else {
    sources.fail(root, "several BehaviorTrees and no main_tree_to_execute");
  }
  if (const std::string problem = check_tree_text(main); !problem.empty()) {
    sources.fail(trees.at(main), "the BehaviorTree ID: " + problem, "ID");
  }
  XmlReader reader(sources, options, trees);
  for (const XMLElement* file_root : sources.roots()) reader.only_elements(file_root);
  for (const XMLElement* file_models : models) reader.read_models(file_models);
  return Tree(main, reader.tree_body(trees.at(main)));
}

}  // namespace selfsim::bt
