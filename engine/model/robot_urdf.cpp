// Reading a robot's URDF (through urdfdom): links, joints, collision shapes, adjacent pairs.
#include "engine/model/robot_urdf.hpp"

#include <console_bridge/console.h>
#include <tinyxml.h>  // urdfdom parses with TinyXML; we ask it for the place of XML errors
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>
#include <set>

#include "dsl/diagnostics.hpp"
#include "dsl/input_file.hpp"
#include "engine/model/json_input.hpp"

namespace selfsim {

namespace {

// Collects urdfdom's console_bridge messages so that they become part of our error.
class CollectingOutput : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) messages_.push_back(text);
  }
  std::vector<std::string> messages_;
};

// The 1-based line of the first occurrence of `needle` in `text`, or 0.
int line_of(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  if (at == std::string::npos) return 0;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

[[noreturn]] void fail_urdf(const std::string& path, const std::string& text,
                            const std::string& needle, const std::string& message) {
  Diagnostic diagnostic;
  diagnostic.place.file = path;
  diagnostic.place.line = needle.empty() ? 0 : line_of(text, needle);
  diagnostic.message = message;
  throw InputError(diagnostic);
}

std::string trim(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  std::size_t start = 0;
  while (start < text.size() && text[start] == ' ') ++start;
  return text.substr(start);
}

// TinyXML parses nested elements recursively: a deep enough file overflows the stack (and a
// merely deep one takes quadratic time). A robot's tree is a few levels deep, so elements nested
// deeper than kMaxXmlDepth are refused before TinyXML sees them. The scan only bounds the depth;
// TinyXML still judges whether the XML is well formed.
constexpr int kMaxXmlDepth = 100;

void check_xml_depth(const std::string& path, const std::string& text) {
  int depth = 0;
  for (std::size_t i = text.find('<'); i != std::string::npos; i = text.find('<', i)) {
    const auto skip_to = [&](const char* end) {
      const std::size_t found = text.find(end, i);
      return found == std::string::npos ? text.size() : found + std::strlen(end);
    };
    if (text.compare(i, 4, "<!--") == 0) {
      i = skip_to("-->");
    } else if (text.compare(i, 9, "<![CDATA[") == 0) {
      i = skip_to("]]>");
    } else if (text.compare(i, 2, "<?") == 0 || text.compare(i, 2, "<!") == 0) {
      i = skip_to(">");
    } else if (text.compare(i, 2, "</") == 0) {
      --depth;
      i = skip_to(">");
    } else {
      // A start tag: find its end outside quoted attribute values.
      const std::size_t start = i;
      char quote = 0;
      for (++i; i < text.size() && (quote != 0 || text[i] != '>'); ++i) {
        if (quote != 0 && text[i] == quote) {
          quote = 0;
        } else if (quote == 0 && (text[i] == '"' || text[i] == '\'')) {
          quote = text[i];
        }
      }
      const bool empty_element = i < text.size() && text[i - 1] == '/';
      if (i < text.size()) ++i;
      if (!empty_element && ++depth > kMaxXmlDepth) {
        Diagnostic diagnostic;
        diagnostic.place.file = path;
        diagnostic.place.line = place_at_byte(path, text, start).line;
        diagnostic.message =
            "invalid URDF: elements nested more than " + std::to_string(kMaxXmlDepth) + " deep";
        throw InputError(diagnostic);
      }
    }
  }
}

// urdfdom reports XML syntax errors without a place; TinyXML (which it uses) knows the line.
void check_xml(const std::string& path, const std::string& text) {
  const std::size_t nul = text.find('\0');
  if (nul != std::string::npos) {
    // TinyXML reads C strings: the rest of the file would silently vanish.
    Diagnostic diagnostic;
    diagnostic.place.file = path;
    diagnostic.place.line = place_at_byte(path, text, nul).line;
    diagnostic.message = "invalid URDF: the file contains a NUL byte";
    throw InputError(diagnostic);
  }
  check_xml_depth(path, text);
  TiXmlDocument document;
  document.Parse(text.c_str());
  if (!document.Error()) return;
  Diagnostic diagnostic;
  diagnostic.place.file = path;
  diagnostic.place.line = document.ErrorRow();
  diagnostic.place.column = document.ErrorCol();
  diagnostic.message = std::string("invalid URDF: malformed XML: ") + document.ErrorDesc();
  std::size_t start = 0;
  for (int line = 1; line < diagnostic.place.line && start != std::string::npos; ++line) {
    start = text.find('\n', start);
    if (start != std::string::npos) ++start;
  }
  if (start != std::string::npos && start < text.size()) {
    diagnostic.source_line = text.substr(start, text.find('\n', start) - start);
  }
  throw InputError(diagnostic);
}

urdf::ModelInterfaceSharedPtr parse_urdf_text(const std::string& path, const std::string& text) {
  check_xml(path, text);
  // console_bridge's handler is global state: one parse at a time.
  static std::mutex mutex;
  std::lock_guard<std::mutex> lock(mutex);
  CollectingOutput output;
  console_bridge::useOutputHandler(&output);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(text);
  } catch (const std::exception& error) {
    output.messages_.push_back(error.what());
  }
  console_bridge::restorePreviousOutputHandler();
  // urdfdom logs some errors and carries on without the part it could not read (a collision
  // whose radius is "nan" is dropped): any error it logs fails the load.
  if (!model || !output.messages_.empty()) {
    std::string message = "invalid URDF";
    std::string needle;
    if (!output.messages_.empty()) {
      message += ": " + trim(output.messages_.front());
      for (const std::string& logged : output.messages_) {
        // "Could not parse collision element for Link [base_link]": place it at the link.
        const std::size_t open = logged.find("Link [");
        const std::size_t close = logged.find(']', open);
        if (open != std::string::npos && close != std::string::npos) {
          const std::string link = logged.substr(open + 6, close - open - 6);
          needle = "<link name=\"" + link + "\"";
          message += " (link \"" + link + "\")";
          break;
        }
      }
    }
    fail_urdf(path, text, needle, message);
  }
  return model;
}

Pose to_eigen(const urdf::Pose& pose) {
  Pose out = Pose::Identity();
  out.translation() = Vec3(pose.position.x, pose.position.y, pose.position.z);
  out.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .normalized()
          .toRotationMatrix();
  return out;
}

// A robot's lengths (m): positive and finite, at most kMaxRobotLength; offsets within it.
constexpr double kMaxRobotLength = 100;

void check_origin(const urdf::Pose& pose, const std::string& path, const std::string& text,
                  const std::string& needle, const std::string& what) {
  const double values[] = {pose.position.x, pose.position.y, pose.position.z, pose.rotation.x,
                           pose.rotation.y, pose.rotation.z, pose.rotation.w};
  for (double value : values) {
    if (!(std::abs(value) <= kMaxRobotLength)) {
      fail_urdf(
          path, text, needle,
          what + ": an origin must be finite and within " + format_number(kMaxRobotLength) + " m");
    }
  }
}

double checked_length(double value, const std::string& path, const std::string& text,
                      const std::string& needle, const std::string& what) {
  if (!(value > 0 && value <= kMaxRobotLength)) {
    fail_urdf(path, text, needle,
              what + " must be a length above 0 and at most " + format_number(kMaxRobotLength) +
                  " m, got " + format_number(value));
  }
  return value;
}

LinkShape to_link_shape(const urdf::Collision& collision, const std::string& link,
                        const std::string& path, const std::string& text) {
  LinkShape out;
  const urdf::Geometry* geometry = collision.geometry.get();
  const std::string needle = "<link name=\"" + link + "\"";
  check_origin(collision.origin, path, text, needle, "link \"" + link + "\": collision");
  out.origin = to_eigen(collision.origin);
  const auto length = [&](double value, const char* what) {
    return checked_length(value, path, text, needle, "link \"" + link + "\": collision " + what);
  };
  if (geometry == nullptr)
    fail_urdf(path, text, needle, "link \"" + link + "\": collision without geometry");
  switch (geometry->type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(*geometry);
      out.shape = Shape::box(length(box.dim.x, "box size x"), length(box.dim.y, "box size y"),
                             length(box.dim.z, "box size z"));
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cylinder = static_cast<const urdf::Cylinder&>(*geometry);
      out.shape = Shape::cylinder(length(cylinder.radius, "cylinder radius"),
                                  length(cylinder.length, "cylinder length"));
      break;
    }
    case urdf::Geometry::SPHERE:
      out.shape = Shape::sphere(
          length(static_cast<const urdf::Sphere&>(*geometry).radius, "sphere radius"));
      break;
    case urdf::Geometry::MESH:
      fail_urdf(path, text, needle,
                "link \"" + link +
                    "\": mesh collision geometry is not supported (use box, cylinder or sphere)");
  }
  return out;
}

RobotJoint::Type to_joint_type(const urdf::Joint& joint, const std::string& path,
                               const std::string& text) {
  switch (joint.type) {
    case urdf::Joint::REVOLUTE:
      return RobotJoint::Type::kRevolute;
    case urdf::Joint::CONTINUOUS:
      return RobotJoint::Type::kContinuous;
    case urdf::Joint::PRISMATIC:
      return RobotJoint::Type::kPrismatic;
    case urdf::Joint::FIXED:
      return RobotJoint::Type::kFixed;
    default:
      fail_urdf(path, text, "<joint name=\"" + joint.name + "\"",
                "joint \"" + joint.name +
                    "\": only revolute, continuous, prismatic and fixed joints are supported "
                    "(the base's planar pose is the agent's base, not a joint)");
  }
}

// Adjacent links never collide: a link and the nearest ancestor that has shapes.
void add_adjacent_pairs(RobotModel& model) {
  std::set<std::pair<int, int>> pairs;
  for (int link = 0; link < static_cast<int>(model.links_.size()); ++link) {
    int ancestor = link;
    while (model.links_[ancestor].parent_joint >= 0) {
      ancestor = model.joints_[model.links_[ancestor].parent_joint].parent_link;
      pairs.insert({std::min(link, ancestor), std::max(link, ancestor)});
      if (!model.links_[ancestor].shapes.empty()) break;
    }
  }
  model.allowed_.assign(pairs.begin(), pairs.end());
}

}  // namespace

// Reads the URDF into the model's links and joints, parents first (depth first from the root,
// children in urdfdom's order, which is by joint name).
void read_urdf(RobotModel& model, const std::string& path) {
  const std::string text = read_input_file(path, "the URDF file");
  require_utf8(text, path);
  const urdf::ModelInterfaceSharedPtr urdf_model = parse_urdf_text(path, text);
  model.name_ = urdf_model->getName();
  std::vector<urdf::LinkConstSharedPtr> stack = {urdf_model->getRoot()};
  std::map<std::string, int> link_index;
  while (!stack.empty()) {
    const urdf::LinkConstSharedPtr link = stack.back();
    stack.pop_back();
    RobotLink out;
    out.name = link->name;
    for (const auto& collision : link->collision_array) {
      if (collision) out.shapes.push_back(to_link_shape(*collision, link->name, path, text));
    }
    if (out.shapes.empty() && link->collision) {
      out.shapes.push_back(to_link_shape(*link->collision, link->name, path, text));
    }
    const int index = static_cast<int>(model.links_.size());
    link_index[link->name] = index;
    if (link->parent_joint) {
      const urdf::Joint& joint = *link->parent_joint;
      RobotJoint j;
      j.name = joint.name;
      j.type = to_joint_type(joint, path, text);
      j.parent_link = link_index.at(joint.parent_link_name);
      j.child_link = index;
      const std::string joint_needle = "<joint name=\"" + joint.name + "\"";
      check_origin(joint.parent_to_joint_origin_transform, path, text, joint_needle,
                   "joint \"" + joint.name + "\"");
      j.origin = to_eigen(joint.parent_to_joint_origin_transform);
      const Vec3 axis(joint.axis.x, joint.axis.y, joint.axis.z);
      if (j.type != RobotJoint::Type::kFixed) {
        if (axis.norm() < 1e-9) {
          fail_urdf(path, text, joint_needle, "joint \"" + joint.name + "\": zero axis");
        }
        j.axis = axis.normalized();
        if (joint.limits) {
          const double limits[] = {joint.limits->lower, joint.limits->upper,
                                   joint.limits->velocity};
          for (double limit : limits) {
            if (!(std::abs(limit) <= 1e6)) {
              fail_urdf(path, text, joint_needle,
                        "joint \"" + joint.name + "\": limits must be finite numbers");
            }
          }
          j.lower = joint.limits->lower;
          j.upper = joint.limits->upper;
          if (joint.limits->velocity > 0) j.max_velocity = joint.limits->velocity;
        }
        if (j.type == RobotJoint::Type::kContinuous) {
          j.lower = -INFINITY;
          j.upper = INFINITY;
        } else if (!(j.lower <= j.upper)) {
          fail_urdf(path, text, joint_needle,
                    "joint \"" + joint.name + "\": lower limit above upper limit");
        }
        j.q_index = model.dof_++;
        model.q_to_joint_.push_back(static_cast<int>(model.joints_.size()));
      }
      out.parent_joint = static_cast<int>(model.joints_.size());
      model.joints_.push_back(j);
    }
    model.links_.push_back(out);
    // Push children in reverse so that they are visited in urdfdom's order.
    for (auto child = link->child_links.rbegin(); child != link->child_links.rend(); ++child) {
      stack.push_back(*child);
    }
  }
  add_adjacent_pairs(model);
}

}  // namespace selfsim
