// The SRDF reader: each element checked against the URDF, every attribute used or refused.
#include "engine/model/robot_srdf.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>
#include <map>
#include <set>

#include "dsl/diagnostics.hpp"
#include "dsl/input_file.hpp"
#include "dsl/names.hpp"
#include "dsl/numbers.hpp"
#include "engine/model/xml_places.hpp"

namespace selfsim {

using tinyxml2::XMLElement;

int SrdfDescription::find_end_effector(const std::string& name) const {
  for (int i = 0; i < int(end_effectors.size()); ++i) {
    if (end_effectors[i].name == name) return i;
  }
  return -1;
}

int SrdfDescription::chain_group_ending_at(int link) const {
  for (int g = 0; g < int(groups.size()); ++g) {
    const std::vector<int>& tips = groups[g].chain_tips;
    if (std::find(tips.begin(), tips.end(), link) != tips.end()) return g;
  }
  return -1;
}

namespace {

// The most groups, states and elements an SRDF may hold (a robot's are a few dozen).
constexpr int kMaxSrdfElements = 100000;

struct Reader {
  const RobotModel& model;
  SrdfDescription& out;
  const std::string& path;
  // The groups' elements, read after every group is known (a group may name a later one).
  std::map<std::string, const XMLElement*> group_elements;

  // Where each element and attribute starts (FILE:LINE:COL); set once the text has parsed.
  const XmlPlaces* places = nullptr;

  [[noreturn]] void fail(const XMLElement* element, const std::string& message,
                         const char* attribute = nullptr) const {
    if (element != nullptr && places != nullptr) {
      throw InputError(places->diagnostic(element, "invalid SRDF: " + message, attribute));
    }
    Diagnostic diagnostic;
    diagnostic.place.file = path;
    diagnostic.place.line = element != nullptr ? element->GetLineNum() : 0;
    diagnostic.message = "invalid SRDF: " + message;
    throw InputError(diagnostic);
  }

  // Refuses an attribute outside `allowed`: nothing in the file is dropped without a word.
  void allow_only(const XMLElement* element, std::initializer_list<const char*> allowed) const {
    for (const tinyxml2::XMLAttribute* a = element->FirstAttribute(); a; a = a->Next()) {
      const bool known = std::any_of(allowed.begin(), allowed.end(), [&](const char* name) {
        return std::string(name) == a->Name();
      });
      if (!known) {
        fail(element,
             "<" + std::string(element->Name()) + "> has no attribute " +
                 selfsim::quoted(a->Name()) + " selfsim reads",
             a->Name());
      }
    }
  }

  std::string required(const XMLElement* element, const char* attribute) const {
    const char* value = element->Attribute(attribute);
    if (value == nullptr || *value == '\0') {
      fail(element, "<" + std::string(element->Name()) + "> needs a " + selfsim::quoted(attribute),
           value == nullptr ? nullptr : attribute);
    }
    return value;
  }

  int link(const XMLElement* element, const char* attribute) const {
    const std::string name = required(element, attribute);
    const NameLookup found = look_up_name(name, model.link_names(), "link",
                                          "the URDF has no link " + selfsim::quoted(name));
    if (!found.found()) fail(element, found.problem, attribute);
    return found.index;
  }

  // A joint by name: its joint index (any type).
  int joint(const XMLElement* element, const std::string& name) const {
    std::vector<std::string> names;
    for (const RobotJoint& j : model.joints()) names.push_back(j.name);
    const NameLookup found =
        look_up_name(name, names, "joint", "the URDF has no joint " + selfsim::quoted(name));
    if (!found.found()) fail(element, found.problem);
    return found.index;
  }

  int group(const XMLElement* element, const std::string& name) const {
    for (int i = 0; i < int(out.groups.size()); ++i) {
      if (out.groups[i].name == name) return i;
    }
    std::vector<std::string> names;
    for (const auto& g : out.groups) names.push_back(g.name);
    fail(element, "the SRDF has no group " + selfsim::quoted(name) + did_you_mean(name, names));
  }

  // The joints from `base` down to `tip`, parents first; fails when `tip` is not below `base`.
  std::vector<int> chain(const XMLElement* element, int base, int tip) const {
    std::vector<int> joints;
    for (int at = tip; at != base;) {
      const int j = model.links()[at].parent_joint;
      if (j < 0) {
        fail(element, "link " + selfsim::quoted(model.links()[tip].name) + " is not below link " +
                          selfsim::quoted(model.links()[base].name) + " in the URDF");
      }
      joints.push_back(j);
      at = model.joints()[j].parent_link;
    }
    std::reverse(joints.begin(), joints.end());
    return joints;
  }

  // Fills group `index`'s joints from its element; `visiting` catches a group that contains
  // itself through subgroups.
  void fill_group(int index, std::set<int>& visiting, std::set<int>& done) {
    if (done.count(index)) return;
    SrdfDescription::Group& g = out.groups[index];
    const XMLElement* element = group_elements.at(g.name);
    if (!visiting.insert(index).second)
      fail(element, "group " + selfsim::quoted(g.name) + " contains itself");
    std::vector<int> joints;
    for (const XMLElement* child = element->FirstChildElement(); child;
         child = child->NextSiblingElement()) {
      const std::string kind = child->Name();
      if (kind == "joint") {
        allow_only(child, {"name"});
        joints.push_back(joint(child, required(child, "name")));
      } else if (kind == "link") {
        allow_only(child, {"name"});
        const int l = link(child, "name");
        // A link's group holds the joint that moves it.
        if (model.links()[l].parent_joint >= 0) joints.push_back(model.links()[l].parent_joint);
      } else if (kind == "chain") {
        allow_only(child, {"base_link", "tip_link"});
        const int tip = link(child, "tip_link");
        for (int j : chain(child, link(child, "base_link"), tip)) joints.push_back(j);
        out.groups[index].chain_tips.push_back(tip);
      } else if (kind == "group") {
        allow_only(child, {"name"});
        const int sub = group(child, required(child, "name"));
        fill_group(sub, visiting, done);
        for (int q : out.groups[sub].q_indices) joints.push_back(-1 - q);  // already q indices
      } else {
        fail(child, "a <group> holds <joint>, <link>, <chain> and <group>, not <" + kind + ">");
      }
    }
    std::vector<int>& q_indices = out.groups[index].q_indices;
    for (int j : joints) {
      const int q = j < 0 ? -1 - j : model.joints()[j].q_index;
      if (q >= 0 && std::find(q_indices.begin(), q_indices.end(), q) == q_indices.end()) {
        q_indices.push_back(q);
      }
    }
    visiting.erase(index);
    done.insert(index);
  }

  void read_state(const XMLElement* element) {
    allow_only(element, {"name", "group"});
    SrdfDescription::State state;
    state.name = required(element, "name");
    state.group = group(element, required(element, "group"));
    state.line = element->GetLineNum();
    for (const auto& other : out.states) {
      if (other.name == state.name && other.group == state.group) {
        fail(element, "group " + selfsim::quoted(out.groups[state.group].name) +
                          " has two states " + selfsim::quoted(state.name) +
                          " (the other at line " + std::to_string(other.line) + ")");
      }
    }
    const std::vector<int>& in_group = out.groups[state.group].q_indices;
    for (const XMLElement* child = element->FirstChildElement(); child;
         child = child->NextSiblingElement()) {
      if (std::string(child->Name()) != "joint") {
        fail(child,
             "a <group_state> holds <joint> elements, not <" + std::string(child->Name()) + ">");
      }
      allow_only(child, {"name", "value"});
      const std::string name = required(child, "name");
      const RobotJoint& j = model.joints()[joint(child, name)];
      // A joint that mimics another (URDF <mimic>) follows its leader's value, as in MoveIt:
      // the value written for it is not used.
      if (j.mimic_q >= 0) continue;
      if (j.q_index < 0)
        fail(child, "joint " + selfsim::quoted(name) + " is fixed: it has no value");
      if (std::find(in_group.begin(), in_group.end(), j.q_index) == in_group.end()) {
        fail(child, "joint " + selfsim::quoted(name) + " is not in group " +
                        selfsim::quoted(out.groups[state.group].name));
      }
      std::string written = required(child, "value");
      while (!written.empty() && std::isspace(static_cast<unsigned char>(written.back()))) {
        written.pop_back();
      }
      written.erase(0, written.find_first_not_of(" \t\n\r"));
      const std::optional<double> parsed = parse_decimal(written);
      if (!parsed) {
        fail(child, "the value of joint " + selfsim::quoted(name) + " must be one number, got " +
                        selfsim::quoted(written));
      }
      const double value = *parsed;
      if (value < j.lower - 1e-9 || value > j.upper + 1e-9) {
        fail(child, "value " + written + " is outside the limits of joint " +
                        selfsim::quoted(name) + " [" + format_number(j.lower) + ", " +
                        format_number(j.upper) + "]");
      }
      for (const auto& [q, ignored] : state.values) {
        if (q == j.q_index) fail(child, "joint " + selfsim::quoted(name) + " is given twice");
      }
      state.values.emplace_back(j.q_index, value);
    }
    out.states.push_back(state);
  }

  void read_end_effector(const XMLElement* element) {
    allow_only(element, {"name", "parent_link", "group", "parent_group"});
    SrdfDescription::EndEffector effector;
    effector.name = required(element, "name");
    if (out.find_end_effector(effector.name) >= 0) {
      fail(element, "two end effectors are named " + selfsim::quoted(effector.name));
    }
    effector.parent_link = link(element, "parent_link");
    group(element, required(element, "group"));
    effector.line = element->GetLineNum();
    if (element->Attribute("parent_group") != nullptr) {
      effector.arm_group = group(element, required(element, "parent_group"));
    } else {
      // The arm: the first group one of whose chains ends at the parent link.
      effector.arm_group = out.chain_group_ending_at(effector.parent_link);
    }
    out.end_effectors.push_back(effector);
  }

  void read(const XMLElement* robot) {
    if (std::string(robot->Name()) != "robot") {
      fail(robot, "the root element must be <robot>, not <" + std::string(robot->Name()) + ">");
    }
    allow_only(robot, {"name"});
    int count = 0;
    for (const XMLElement* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
      if (++count > kMaxSrdfElements) {
        fail(e, "more than " + std::to_string(kMaxSrdfElements) + " elements");
      }
      if (std::string(e->Name()) != "group") continue;
      allow_only(e, {"name"});
      const std::string name = required(e, "name");
      if (group_elements.count(name)) fail(e, "two groups are named " + selfsim::quoted(name));
      group_elements[name] = e;
      SrdfDescription::Group g;
      g.name = name;
      g.line = e->GetLineNum();
      out.groups.push_back(g);
    }
    std::set<int> done;
    for (int g = 0; g < int(out.groups.size()); ++g) {
      std::set<int> visiting;
      fill_group(g, visiting, done);
    }
    std::set<std::pair<int, int>> disabled;
    for (const XMLElement* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
      const std::string kind = e->Name();
      if (kind == "group") continue;
      if (kind == "group_state") {
        read_state(e);
      } else if (kind == "end_effector") {
        read_end_effector(e);
      } else if (kind == "disable_collisions") {
        allow_only(e, {"link1", "link2", "reason"});
        const int a = link(e, "link1");
        const int b = link(e, "link2");
        disabled.insert({std::min(a, b), std::max(a, b)});
      } else if (kind == "virtual_joint") {
        // The base's planar pose is the agent's base: the joint is checked, not needed.
        allow_only(e, {"name", "type", "parent_frame", "child_link"});
        required(e, "name");
        const std::string type = required(e, "type");
        if (type != "planar" && type != "floating" && type != "fixed") {
          fail(e,
               "a virtual joint's type is planar, floating or fixed, not " + selfsim::quoted(type));
        }
        required(e, "parent_frame");
        const int child = link(e, "child_link");
        if (child != 0) {
          fail(e, "the virtual joint's child link " + selfsim::quoted(model.links()[child].name) +
                      " is not the URDF's root link " + selfsim::quoted(model.links()[0].name));
        }
      } else if (kind == "passive_joint") {
        // Joints no motor drives: selfsim's planner moves only the hands' arm joints.
        allow_only(e, {"name"});
        joint(e, required(e, "name"));
      } else if (kind == "link_sphere_approximation") {
        // MoveIt's spheres for fast checks: selfsim collides with the URDF's shapes instead.
        allow_only(e, {"link"});
        link(e, "link");
        for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
          if (std::string(c->Name()) != "sphere") fail(c, "expected <sphere>");
          allow_only(c, {"center", "radius"});
        }
      } else {
        fail(e,
             "selfsim reads <group>, <group_state>, <end_effector>, <disable_collisions>, "
             "<virtual_joint>, <passive_joint> and <link_sphere_approximation>, not <" +
                 kind + ">");
      }
    }
    out.disabled_collisions.assign(disabled.begin(), disabled.end());
  }
};

}  // namespace

SrdfDescription read_srdf(const RobotModel& model, const std::string& path) {
  const std::string text = read_input_file(path, "the SRDF file");
  require_utf8(text, path);
  tinyxml2::XMLDocument document;
  document.Parse(text.data(), text.size());
  SrdfDescription out;
  out.path = path;
  Reader reader{model, out, path, {}};
  if (document.Error()) {
    Diagnostic diagnostic;
    diagnostic.place.file = path;
    diagnostic.place.line = document.ErrorLineNum();
    const char* detail = document.ErrorStr();
    diagnostic.message =
        std::string("invalid SRDF: malformed XML: ") + (detail != nullptr ? detail : "?");
    throw InputError(diagnostic);
  }
  const XmlPlaces places(path, text, document);
  reader.places = &places;
  const XMLElement* robot = document.RootElement();
  if (robot == nullptr) reader.fail(nullptr, "no <robot> element");
  reader.read(robot);
  return out;
}

}  // namespace selfsim
