// Checks of a URDF's XML document before urdfdom reads it: counts of links and joints, numbers.
#include "engine/model/urdf_document.hpp"

#include <tinyxml.h>  // urdfdom parses with TinyXML; its elements and attributes know their place

#include <algorithm>
#include <cctype>
#include <cstring>
#include <map>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "dsl/diagnostics.hpp"
#include "dsl/names.hpp"
#include "dsl/numbers.hpp"
#include "engine/model/robot_model.hpp"

namespace selfsim {

namespace {

[[noreturn]] void fail_at(const std::string& path, const std::string& text, int line, int column,
                          const std::string& message) {
  Diagnostic diagnostic;
  diagnostic.place.file = path;
  diagnostic.place.line = line;
  diagnostic.place.column = column;
  diagnostic.message = message;
  std::size_t start = 0;
  for (int at = 1; at < line && start != std::string::npos; ++at) {
    start = text.find('\n', start);
    if (start != std::string::npos) ++start;
  }
  if (line > 0 && start != std::string::npos && start < text.size()) {
    diagnostic.source_line = line_at_byte(text, start);
  }
  throw InputError(diagnostic);
}

// Refuses a robot of more than kMaxRobotLinks links or joints, at the first one past the cap.
void check_counts(const std::string& path, const std::string& text, const TiXmlElement& robot) {
  for (const char* kind : {"link", "joint"}) {
    int count = 0;
    for (const TiXmlElement* element = robot.FirstChildElement(kind); element;
         element = element->NextSiblingElement(kind)) {
      if (++count <= kMaxRobotLinks) continue;
      fail_at(path, text, element->Row(), element->Column(),
              std::string("invalid URDF: the robot has more than ") +
                  std::to_string(kMaxRobotLinks) + " " + kind + "s");
    }
  }
}

// The attributes urdfdom reads as numbers, by element: a list of them where several are written
// in one attribute (`xyz="0 0 1"`).
struct NumericAttributes {
  const char* element;
  std::vector<const char*> attributes;
};

const std::vector<NumericAttributes>& numeric_attributes() {
  static const std::vector<NumericAttributes> table = {
      {"origin", {"xyz", "rpy"}},
      {"axis", {"xyz"}},
      {"limit", {"lower", "upper", "effort", "velocity"}},
      {"safety_controller", {"soft_lower_limit", "soft_upper_limit", "k_position", "k_velocity"}},
      {"dynamics", {"damping", "friction"}},
      {"calibration", {"rising", "falling"}},
      {"mimic", {"multiplier", "offset"}},
      {"mass", {"value"}},
      {"inertia", {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"}},
      {"box", {"size"}},
      {"cylinder", {"radius", "length"}},
      {"sphere", {"radius"}},
      {"mesh", {"scale"}},
      {"color", {"rgba"}},
  };
  return table;
}

const NumericAttributes* numeric_attributes_of(const char* element) {
  for (const NumericAttributes& entry : numeric_attributes()) {
    if (std::strcmp(entry.element, element) == 0) return &entry;
  }
  return nullptr;
}

// Each number of an attribute's value (separated by white space) must be a decimal.
void check_value(const std::string& path, const std::string& text, const TiXmlAttribute& attribute,
                 const std::string& where) {
  const std::string value = attribute.ValueStr();
  const std::string what = "invalid URDF: " + where + " attribute " + quoted(attribute.Name());
  std::size_t i = 0;
  bool any = false;
  while (i < value.size()) {
    while (i < value.size() && std::isspace(static_cast<unsigned char>(value[i]))) ++i;
    const std::size_t start = i;
    while (i < value.size() && !std::isspace(static_cast<unsigned char>(value[i]))) ++i;
    if (start == i) break;
    any = true;
    const std::string number = value.substr(start, i - start);
    const std::string problem = decimal_problem(number);
    if (problem.empty()) continue;
    fail_at(path, text, attribute.Row(), attribute.Column(),
            what + ": " + problem + ", got " + quoted(number));
  }
  if (!any) {
    fail_at(path, text, attribute.Row(), attribute.Column(),
            what + ": empty, where a decimal number is meant");
  }
}

// Checks the numbers of `top` (a link, joint or material of the robot) and of every element
// inside it; the depth is bounded by the pre-pass that refuses deeply nested files.
void check_numbers_in(const std::string& path, const std::string& text, const TiXmlElement& top) {
  const char* name = top.Attribute("name");
  const std::string owner = std::string(top.Value()) + " " + quoted(name == nullptr ? "" : name);
  std::vector<const TiXmlElement*> stack = {&top};
  while (!stack.empty()) {
    const TiXmlElement* element = stack.back();
    stack.pop_back();
    if (const NumericAttributes* numeric = numeric_attributes_of(element->Value())) {
      for (const TiXmlAttribute* attribute = element->FirstAttribute(); attribute;
           attribute = attribute->Next()) {
        for (const char* wanted : numeric->attributes) {
          if (std::strcmp(attribute->Name(), wanted) != 0) continue;
          check_value(path, text, *attribute, owner + ": <" + element->ValueStr() + ">");
        }
      }
    }
    for (const TiXmlElement* child = element->FirstChildElement(); child;
         child = child->NextSiblingElement()) {
      stack.push_back(child);
    }
  }
}

// A xacro file given as a URDF: urdfdom would drop its macros, properties and includes in
// silence and read what is left (a robot without the links the macros make). Refused at the
// first xacro element, or at the first `${...}` or `$(...)` in a link, joint or material.
void check_not_xacro(const std::string& path, const std::string& text, const TiXmlElement& robot) {
  const std::string expand =
      ": this is xacro, not URDF: expand it first (`xacro FILE.urdf.xacro > FILE.urdf`, with "
      "its arguments) and give the expanded file";
  std::vector<std::pair<const TiXmlElement*, bool>> stack = {{&robot, false}};
  while (!stack.empty()) {
    const auto [element, in_model] = stack.back();
    stack.pop_back();
    const std::string name = element->ValueStr();
    if (name.rfind("xacro:", 0) == 0) {
      fail_at(path, text, element->Row(), element->Column(),
              "invalid URDF: <" + name + ">" + expand);
    }
    const bool model = in_model || (element != &robot && element->Parent() == &robot &&
                                    (name == "link" || name == "joint" || name == "material"));
    for (const TiXmlAttribute* attribute = element->FirstAttribute(); model && attribute;
         attribute = attribute->Next()) {
      const std::string value = attribute->ValueStr();
      if (value.find("${") == std::string::npos && value.find("$(") == std::string::npos) continue;
      fail_at(path, text, attribute->Row(), attribute->Column(),
              "invalid URDF: <" + name + "> attribute " + quoted(attribute->Name()) + " holds " +
                  quoted(value) + expand);
    }
    const std::size_t first = stack.size();  // children in document order off the stack
    for (const TiXmlElement* child = element->FirstChildElement(); child;
         child = child->NextSiblingElement()) {
      stack.push_back({child, model});
    }
    std::reverse(stack.begin() + static_cast<std::ptrdiff_t>(first), stack.end());
  }
}

// Each <mimic joint="J"> of a joint names a moving joint J of the robot that mimics none itself
// (its value gives the mimic's: selfsim moves the leader, the mimic follows).
void check_mimics(const std::string& path, const std::string& text, const TiXmlElement& robot) {
  std::vector<std::pair<std::string, const TiXmlElement*>> joints;  // in document order
  bool any_mimic = false;
  for (const TiXmlElement* joint = robot.FirstChildElement("joint"); joint;
       joint = joint->NextSiblingElement("joint")) {
    const char* name = joint->Attribute("name");
    joints.emplace_back(name == nullptr ? "" : name, joint);
    any_mimic = any_mimic || joint->FirstChildElement("mimic") != nullptr;
  }
  if (!any_mimic) return;
  // Each leader found by name at once (a search of the joints for each mimic was quadratic).
  std::unordered_map<std::string, const TiXmlElement*> by_name;  // the first joint of each name
  for (const auto& [name, joint] : joints) by_name.emplace(name, joint);
  for (const auto& [name, joint] : joints) {
    const TiXmlElement* mimic = joint->FirstChildElement("mimic");
    if (mimic == nullptr) continue;
    const char* leader = mimic->Attribute("joint");
    const std::string named = leader == nullptr ? "" : leader;
    const std::string problem = "invalid URDF: joint " + quoted(name) + " mimics " + quoted(named);
    const auto found = by_name.find(named);
    const TiXmlAttribute* place = mimic->FirstAttribute();
    while (place != nullptr && std::strcmp(place->Name(), "joint") != 0) place = place->Next();
    const int line = place ? place->Row() : mimic->Row();
    const int column = place ? place->Column() : mimic->Column();
    if (found == by_name.end()) {
      std::vector<std::string> names;
      for (const auto& entry : joints) names.push_back(entry.first);
      fail_at(path, text, line, column,
              problem + ", which the URDF lacks" + did_you_mean(named, names));
    }
    const char* type = found->second->Attribute("type");
    if (type != nullptr && std::strcmp(type, "fixed") == 0)
      fail_at(path, text, line, column, problem + ", a fixed joint: it cannot follow it");
    if (found->second->FirstChildElement("mimic") != nullptr)
      fail_at(path, text, line, column,
              problem + ", which mimics another joint itself: name that joint's leader");
  }
}

// The joints must make the links a tree: a joint whose parent is its child, a link that is the
// child of two joints, or joints leading round in a loop are refused at the <child> that closes
// it, before urdfdom reads them (it would tie the loop's links to each other and never free them).
void check_joint_tree(const std::string& path, const std::string& text, const TiXmlElement& robot) {
  struct Up {
    std::string parent, joint;
    const TiXmlElement* child;
  };
  std::map<std::string, Up> up;  // child link -> its parent link
  for (const TiXmlElement* joint = robot.FirstChildElement("joint"); joint;
       joint = joint->NextSiblingElement("joint")) {
    const TiXmlElement* parent = joint->FirstChildElement("parent");
    const TiXmlElement* child = joint->FirstChildElement("child");
    const char* from = parent ? parent->Attribute("link") : nullptr;
    const char* to = child ? child->Attribute("link") : nullptr;
    if (from == nullptr || to == nullptr) continue;  // urdfdom's error
    const char* name = joint->Attribute("name");
    const std::string joint_name = name == nullptr ? "" : name;
    const std::string problem = "invalid URDF: joint " + quoted(joint_name) + ": ";
    if (std::strcmp(from, to) == 0)
      fail_at(path, text, child->Row(), child->Column(),
              problem + "its parent and child are the same link " + quoted(to) +
                  ": a robot's links form a tree");
    const auto [entry, added] = up.emplace(to, Up{from, joint_name, child});
    if (!added)
      fail_at(path, text, child->Row(), child->Column(),
              problem + "link " + quoted(to) + " is already the child of joint " +
                  quoted(entry->second.joint) + ": a link has one parent joint");
  }
  std::map<std::string, bool> done;  // false: on the walk being made; true: leads to a root
  for (const auto& start : up) {
    std::vector<std::string> walk;
    for (std::string at = start.first;;) {
      const auto seen = done.find(at);
      if (seen != done.end()) {
        if (!seen->second) {
          const Up& closing = up.at(at);
          const std::string loop = ": the joints lead round in a loop through link ";
          fail_at(path, text, closing.child->Row(), closing.child->Column(),
                  "invalid URDF: joint " + quoted(closing.joint) + loop + quoted(at) +
                      ": a robot's links form a tree");
        }
        break;
      }
      done[at] = false;
      walk.push_back(at);
      const auto next = up.find(at);
      if (next == up.end()) break;
      at = next->second.parent;
    }
    for (const std::string& link : walk) done[link] = true;
  }
}

}  // namespace

void check_urdf_document(const std::string& path, const std::string& text,
                         const TiXmlDocument& document) {
  const TiXmlElement* robot = document.RootElement();
  if (robot == nullptr) return;
  check_not_xacro(path, text, *robot);
  check_counts(path, text, *robot);
  check_mimics(path, text, *robot);
  check_joint_tree(path, text, *robot);
  // Only what urdfdom reads: the robot's links, joints and materials (not <gazebo> or
  // <transmission>, whose contents are other tools' business).
  for (const TiXmlElement* top = robot->FirstChildElement(); top; top = top->NextSiblingElement()) {
    const std::string kind = top->ValueStr();
    if (kind == "link" || kind == "joint" || kind == "material") check_numbers_in(path, text, *top);
  }
}

}  // namespace selfsim
