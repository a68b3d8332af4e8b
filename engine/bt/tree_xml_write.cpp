// Writing BehaviorTree.CPP 4.x XML: compact node elements, names checked against BehaviorTree.CPP's
// rules before anything is written, and a TreeNodesModel with typed ports for Groot2.
#include <tinyxml2.h>

#include <algorithm>
#include <iterator>
#include <map>
#include <set>
#include <utility>

#include "dsl/diagnostics.hpp"
#include "dsl/names.hpp"
#include "engine/bt/btcpp_rules.hpp"
#include "engine/bt/tree_blackboard.hpp"
#include "engine/bt/tree_flow.hpp"
#include "engine/bt/tree_json.hpp"
#include "engine/bt/tree_xml.hpp"

namespace selfsim::bt {

namespace {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

// The element of a control or decorator node (actions and conditions are named by their type).
const char* element_name(NodeKind kind) {
  switch (kind) {
    case NodeKind::kRetry:
      return "RetryUntilSuccessful";
    default:
      return kind_name(kind);
  }
}

// The C++ type BehaviorTree.CPP would declare for a port of this type, as its demangler
// writes it (Groot2 shows it; selfsim values are text otherwise).
const char* btcpp_port_type(PortType type) {
  switch (type) {
    case PortType::kSeconds:
    case PortType::kAngle:
    case PortType::kNumber:
      return "double";
    case PortType::kSeed:
      return "unsigned long";
    default:
      return "std::string";
  }
}

// An attribute value as XML text. Besides the five entities, tab, newline and carriage return
// become character references: written raw, a reader normalises them (tinyxml2 turns CR and
// CR LF into LF, a conforming XML parser turns all three into spaces) and the tree read back
// differs. tinyxml2's own printer escapes only the entities.
std::string attribute_text(const char* value) {
  static const std::pair<char, const char*> kReferences[] = {
      {'&', "&amp;"},   {'<', "&lt;"},  {'>', "&gt;"},   {'"', "&quot;"},
      {'\'', "&apos;"}, {'\t', "&#9;"}, {'\n', "&#10;"}, {'\r', "&#13;"}};
  std::string out;
  for (const char* p = value; *p != '\0'; ++p) {
    const auto* found = std::find_if(std::begin(kReferences), std::end(kReferences),
                                     [&](const auto& entry) { return entry.first == *p; });
    if (found != std::end(kReferences)) {
      out += found->second;
    } else {
      out += *p;
    }
  }
  return out;
}

// tinyxml2's printer with attribute values written by attribute_text.
class Printer : public tinyxml2::XMLPrinter {
 public:
  bool VisitEnter(const XMLElement& element, const tinyxml2::XMLAttribute* attribute) override {
    const tinyxml2::XMLNode* parent = element.Parent();
    const XMLElement* parent_element = parent != nullptr ? parent->ToElement() : nullptr;
    OpenElement(element.Name(),
                parent_element != nullptr ? CompactMode(*parent_element) : CompactMode(element));
    for (; attribute != nullptr; attribute = attribute->Next()) {
      const std::string text =
          std::string(" ") + attribute->Name() + "=\"" + attribute_text(attribute->Value()) + "\"";
      Write(text.c_str(), text.size());
    }
    return true;
  }
};

// The pointer of a child in the JSON form, for messages.
std::string child_pointer(const Node& node, const std::string& pointer, std::size_t index) {
  const bool one_child = has_one_child(node.kind());
  return pointer + (one_child ? "/child" : "/children/" + std::to_string(index));
}

// Checks the tree against BehaviorTree.CPP's rules and gathers what the TreeNodesModel declares.
class ExportCheck {
 public:
  ExportCheck(const ActionRegistry* registry, std::string file)
      : registry_(registry), file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& pointer, const std::string& message) const {
    SourcePlace place;
    place.file = file_;
    place.json_pointer = pointer;
    throw InputError(Diagnostic{
        place, "cannot write the tree as BehaviorTree.CPP 4 XML, which would refuse it: " + message,
        ""});
  }

  // Is `name` a node type a BehaviorTree.CPP program running this tree registers?
  bool node_type(const std::string& name) const {
    const auto& builtin = btcpp_builtin_nodes();
    if (std::find(builtin.begin(), builtin.end(), name) != builtin.end()) return true;
    if (name == kClauseConditionId || actions_.count(name) != 0) return true;
    return registry_ != nullptr && registry_->find(name) != nullptr;
  }

  void visit(const Node& node, const std::string& pointer) {
    if (node.kind() == NodeKind::kCondition) conditions_ = true;
    if (node.kind() == NodeKind::kSubTree) subtree(static_cast<const SubTreeNode&>(node), pointer);
    if (node.kind() == NodeKind::kAction) action(static_cast<const ActionNode&>(node), pointer);
    for (std::size_t i = 0; i < node.children().size(); ++i) {
      visit(*node.children()[i], child_pointer(node, pointer, i));
    }
  }

  void tree_id(const std::string& id) const {
    if (const std::string problem = btcpp_model_name_problem(id); !problem.empty()) {
      fail("/id", "the tree id " + quoted(id) + " is not a valid BehaviorTree ID: " + problem);
    }
    if (node_type(id)) {
      fail("/id", "the tree id " + quoted(id) +
                      " is the name of a node type (a BehaviorTree ID may not be one)");
    }
  }

  // A SubTree's body is written once, as a BehaviorTree of its ID: every SubTree of that ID
  // must have the same body, and the ID must be one BehaviorTree.CPP takes.
  void subtree(const SubTreeNode& node, const std::string& pointer) {
    const std::string& id = node.id();
    if (const std::string problem = btcpp_model_name_problem(id); !problem.empty()) {
      fail(pointer + "/id",
           "the SubTree id " + quoted(id) + " is not a valid BehaviorTree ID: " + problem);
    }
    if (node_type(id)) {
      fail(pointer + "/id", "the SubTree id " + quoted(id) + " is the name of a node type");
    }
    for (const auto& [port, value] : node.remap()) {
      (void)value;
      if (const std::string problem = btcpp_port_name_problem(port); !problem.empty()) {
        fail(pointer + "/remap/" + port,
             "the SubTree port " + quoted(port) + " is not a valid port name: " + problem);
      }
    }
    const std::string body = tree_to_json(Tree(id, node.children()[0]->clone())).dump();
    const auto [found, added] = subtree_bodies_.emplace(id, body);
    if (!added && found->second != body) {
      fail(pointer, "two SubTrees with the id " + quoted(id) +
                        " have different bodies (XML writes one BehaviorTree per id)");
    }
  }
  void main_id(const std::string& id) const {
    if (subtree_bodies_.count(id) != 0) {
      fail("/id", "the tree id " + quoted(id) + " is also the id of a SubTree in it");
    }
  }

  const std::map<std::string, std::set<std::string>>& actions() const { return actions_; }
  bool conditions() const { return conditions_; }

 private:
  void action(const ActionNode& node, const std::string& pointer) {
    const std::string& type = node.action();
    if (const std::string problem = btcpp_model_name_problem(type); !problem.empty()) {
      fail(pointer + "/action",
           "the action type " + quoted(type) + " is not a valid node type name: " + problem);
    }
    const auto& builtin = btcpp_builtin_nodes();
    if (type == kClauseConditionId ||
        std::find(builtin.begin(), builtin.end(), type) != builtin.end()) {
      fail(pointer + "/action", "the action type " + quoted(type) +
                                    " is the name of a BehaviorTree.CPP node or of the `Clause` "
                                    "condition");
    }
    std::set<std::string>& keys = actions_[type];
    for (const auto& [key, value] : node.params().values()) {
      (void)value;
      if (const std::string problem = btcpp_port_name_problem(key); !problem.empty()) {
        fail(pointer + "/params/" + key,
             "the parameter " + quoted(key) + " is not a valid port name: " + problem);
      }
      keys.insert(key);
    }
  }

  const ActionRegistry* registry_;
  std::string file_;
  std::map<std::string, std::set<std::string>> actions_;  // action type: parameter keys used
  std::map<std::string, std::string> subtree_bodies_;     // SubTree id: its body's JSON
  bool conditions_ = false;
};

// The BehaviorTrees of the SubTrees met while writing, in the order they are first met.
using SubtreeElements = std::vector<std::pair<std::string, XMLElement*>>;

// The pre/post-condition scripts of `node` as attributes of `element`.
void write_scripts(XMLElement* element, const Node& node) {
  if (!node.scripts()) return;
  for (const std::string& attribute : node_script_attributes()) {
    if (const Script* script = node.scripts()->find(attribute)) {
      element->SetAttribute(attribute.c_str(), script->text().c_str());
    }
  }
}

XMLElement* node_to_xml(XMLDocument& document, const Node& node, SubtreeElements& subtrees) {
  // IfThenElse and WhileDoElse always have 2 or 3 children.
  const bool control = has_children_list(node.kind());
  const bool fails_empty =
      node.kind() == NodeKind::kFallback || node.kind() == NodeKind::kReactiveFallback;
  XMLElement* element = nullptr;
  if (node.kind() == NodeKind::kAction) {
    element = document.NewElement(static_cast<const ActionNode&>(node).action().c_str());
  } else if (node.kind() == NodeKind::kCondition) {
    element = document.NewElement(kClauseConditionId);
  } else if (control && node.children().empty()) {
    // BehaviorTree.CPP refuses a control node without children: the node that answers the same.
    element = document.NewElement(fails_empty ? "AlwaysFailure" : "AlwaysSuccess");
    if (!node.name().empty()) element->SetAttribute("name", node.name().c_str());
    write_scripts(element, node);
    return element;
  } else {
    element = document.NewElement(element_name(node.kind()));
  }
  if (!node.name().empty()) element->SetAttribute("name", node.name().c_str());
  switch (node.kind()) {
    case NodeKind::kAction:
      for (const auto& [key, value] : static_cast<const ActionNode&>(node).params().values()) {
        element->SetAttribute(key.c_str(), value.c_str());
      }
      break;
    case NodeKind::kCondition:
      element->SetAttribute("clause", static_cast<const ConditionNode&>(node).clause().c_str());
      break;
    case NodeKind::kParallel: {
      const auto& parallel = static_cast<const Parallel&>(node);
      element->SetAttribute("success_count", parallel.success_threshold());
      element->SetAttribute("failure_count", parallel.failure_threshold());
      break;
    }
    case NodeKind::kRetry: {
      const auto& retry = static_cast<const Retry&>(node);
      if (retry.count_key().empty()) {
        element->SetAttribute("num_attempts", retry.attempts());
      } else {
        element->SetAttribute("num_attempts", ("{" + retry.count_key() + "}").c_str());
      }
      break;
    }
    case NodeKind::kRepeat: {
      const auto& repeat = static_cast<const Repeat&>(node);
      if (repeat.count_key().empty()) {
        element->SetAttribute("num_cycles", repeat.cycles());
      } else {
        element->SetAttribute("num_cycles", ("{" + repeat.count_key() + "}").c_str());
      }
      break;
    }
    case NodeKind::kScript:
    case NodeKind::kScriptCondition:
    case NodeKind::kSetBlackboard:
    case NodeKind::kPrecondition:
    case NodeKind::kDelay:
    case NodeKind::kTimeout:
      for (const auto& [port, text] : static_cast<const PortNode&>(node).ports()) {
        element->SetAttribute(port.c_str(), text.c_str());
      }
      break;
    case NodeKind::kSubTree: {
      const auto& subtree = static_cast<const SubTreeNode&>(node);
      element->SetAttribute("ID", subtree.id().c_str());
      for (const auto& [port, text] : subtree.remap()) {
        element->SetAttribute(port.c_str(), text.c_str());
      }
      if (subtree.autoremap()) element->SetAttribute("_autoremap", "true");
      break;
    }
    default:
      break;
  }
  write_scripts(element, node);
  if (node.kind() == NodeKind::kSubTree) {
    const std::string& id = static_cast<const SubTreeNode&>(node).id();
    const bool known = std::any_of(subtrees.begin(), subtrees.end(),
                                   [&](const auto& entry) { return entry.first == id; });
    if (!known) {
      subtrees.emplace_back(id, nullptr);
      const std::size_t index = subtrees.size() - 1;
      XMLElement* body = document.NewElement("BehaviorTree");
      body->SetAttribute("ID", id.c_str());
      body->InsertEndChild(node_to_xml(document, *node.children()[0], subtrees));
      subtrees[index].second = body;
    }
    return element;
  }
  for (const std::unique_ptr<Node>& child : node.children()) {
    element->InsertEndChild(node_to_xml(document, *child, subtrees));
  }
  return element;
}

XMLElement* port_model(XMLDocument& document, const std::string& name, const char* type,
                       const std::string& default_value, const std::string& description) {
  XMLElement* port = document.NewElement("input_port");
  port->SetAttribute("name", name.c_str());
  port->SetAttribute("type", type);
  if (!default_value.empty()) port->SetAttribute("default", default_value.c_str());
  port->SetText(description.c_str());
  return port;
}

XMLElement* nodes_model(XMLDocument& document, const ExportCheck& check,
                        const ActionRegistry* registry) {
  XMLElement* models = document.NewElement("TreeNodesModel");
  for (const auto& [name, keys] : check.actions()) {
    XMLElement* model = document.NewElement("Action");
    model->SetAttribute("ID", name.c_str());
    const ActionType* type = registry != nullptr ? registry->find(name) : nullptr;
    if (type != nullptr) {
      for (const PortSpec& spec : type->ports) {
        const std::string text = std::string(port_type_name(spec.type)) +
                                 (spec.required ? "" : ", optional") + ": " + spec.description;
        model->InsertEndChild(
            port_model(document, spec.key, btcpp_port_type(spec.type), spec.default_value, text));
      }
    } else {
      // Without the registry only the parameters the tree uses are known, all as text.
      for (const std::string& key : keys) {
        model->InsertEndChild(port_model(document, key, "std::string", "", "text"));
      }
    }
    models->InsertEndChild(model);
  }
  if (check.conditions()) {
    XMLElement* model = document.NewElement("Condition");
    model->SetAttribute("ID", kClauseConditionId);
    model->InsertEndChild(
        port_model(document, "clause", "std::string", "", "a clause of the selfsim goal language"));
    models->InsertEndChild(model);
  }
  return models;
}

}  // namespace

std::string save_tree_xml(const Tree& tree, const ActionRegistry* registry,
                          const std::string& file) {
  ExportCheck check(registry, file);
  if (tree.empty()) {
    check.fail("/root", "the tree is empty (a BehaviorTree has exactly one root node)");
  }
  check.visit(tree.root(), "/root");
  check.tree_id(tree.id());
  check.main_id(tree.id());

  XMLDocument document;
  document.InsertEndChild(document.NewDeclaration());
  XMLElement* root = document.NewElement("root");
  root->SetAttribute("BTCPP_format", "4");
  root->SetAttribute("main_tree_to_execute", tree.id().c_str());
  document.InsertEndChild(root);
  XMLElement* behaviour = document.NewElement("BehaviorTree");
  behaviour->SetAttribute("ID", tree.id().c_str());
  root->InsertEndChild(behaviour);
  SubtreeElements subtrees;
  behaviour->InsertEndChild(node_to_xml(document, tree.root(), subtrees));
  for (const auto& entry : subtrees) root->InsertEndChild(entry.second);
  if (!check.actions().empty() || check.conditions()) {
    root->InsertEndChild(nodes_model(document, check, registry));
  }
  Printer printer;
  document.Print(&printer);
  return printer.CStr();
}

}  // namespace selfsim::bt
