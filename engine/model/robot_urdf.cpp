// Reading a robot's URDF (through urdfdom): links, joints, collision shapes, adjacent pairs.
#include "engine/model/robot_urdf.hpp"

#include <console_bridge/console.h>
#include <tinyxml.h>  // urdfdom parses with TinyXML; we ask it for the place of XML errors
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstring>
#include <map>
#include <mutex>
#include <set>
#include <vector>

#include "dsl/diagnostics.hpp"
#include "dsl/input_file.hpp"
#include "dsl/names.hpp"
#include "engine/model/json_input.hpp"
#include "engine/model/mesh_file.hpp"
#include "engine/model/urdf_document.hpp"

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

// The 1-based line of the element a needle `<KIND name="NAME"` names, or 0: found as written
// first, else through TinyXML (any spacing and quoting), only when an error is reported.
int line_of(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  if (at != std::string::npos) {
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
  }
  const std::size_t space = needle.find(' ');
  const std::size_t open = needle.find('"');
  if (needle.empty() || needle[0] != '<' || space == std::string::npos ||
      open == std::string::npos || needle.back() != '"') {
    return 0;
  }
  const std::string kind = needle.substr(1, space - 1);
  const std::string name = needle.substr(open + 1, needle.size() - open - 2);
  TiXmlDocument document;
  document.Parse(text.c_str());
  const TiXmlElement* robot = document.RootElement();
  if (robot == nullptr) return 0;
  for (const TiXmlElement* element = robot->FirstChildElement(kind.c_str()); element;
       element = element->NextSiblingElement(kind.c_str())) {
    const char* value = element->Attribute("name");
    if (value != nullptr && name == value) return element->Row();
  }
  return 0;
}

// The needles (`<link name="X"`, `<joint name="X"`) of the elements a urdfdom message names in
// brackets ("Could not parse collision element for Link [base]"), in message order.
std::vector<std::string> needles_in_message(const std::string& message) {
  std::vector<std::string> needles;
  for (std::size_t open = message.find('['); open != std::string::npos;
       open = message.find('[', open + 1)) {
    const std::size_t close = message.find(']', open);
    if (close == std::string::npos) break;
    std::string before = message.substr(open >= 7 ? open - 7 : 0, open >= 7 ? 7 : open);
    std::transform(before.begin(), before.end(), before.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    const std::string name = message.substr(open + 1, close - open - 1);
    if (name.empty()) continue;
    if (before.find("joint") != std::string::npos)
      needles.push_back("<joint name=\"" + name + "\"");
    if (before.find("link") != std::string::npos) needles.push_back("<link name=\"" + name + "\"");
  }
  return needles;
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
  if (!document.Error()) {
    check_urdf_document(path, text, document);
    return;
  }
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
      // "Could not parse collision element for Link [base_link]": place it at the first link
      // or joint the messages name that the file has.
      for (const std::string& logged : output.messages_) {
        for (const std::string& candidate : needles_in_message(logged)) {
          if (line_of(text, candidate) == 0) continue;
          needle = candidate;
          const std::size_t open = needle.find('"') + 1;  // `<joint name="X"` names X
          message += std::string(needle.compare(0, 6, "<joint") == 0 ? " (joint " : " (link ") +
                     selfsim::quoted(needle.substr(open, needle.size() - open - 1)) + ")";
          break;
        }
        if (!needle.empty()) break;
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
    // A shape of no size (a disc of length 0, as some robots' files have) is no volume to check:
    // say what to write instead.
    fail_urdf(path, text, needle,
              what + " must be a length above 0 and at most " + format_number(kMaxRobotLength) +
                  " m, got " + format_number(value) +
                  (value <= 0 ? ": give the shape a size, or remove the <collision> element if the "
                                "link should collide with nothing"
                              : ""));
  }
  return value;
}

// The meshes of one URDF: each file (at one scale) read once and shared by the links naming it,
// and the triangles read so far against the robot's budget.
struct MeshReading {
  const PackagePath& packages;
  std::map<std::pair<std::string, std::array<double, 3>>, std::shared_ptr<const TriangleMesh>> read;
  int triangles = 0;
};

// The line of the mesh element naming `filename` (either quote), else the line of its link.
int mesh_line(const std::string& text, const std::string& filename, const std::string& link) {
  const int line = std::max(line_of(text, "filename=\"" + filename + "\""),
                            line_of(text, "filename='" + filename + "'"));
  return line > 0 ? line : line_of(text, "<link name=\"" + link + "\"");
}

Shape read_mesh(const urdf::Mesh& mesh, const std::string& link, const std::string& path,
                const std::string& text, MeshReading& meshes) {
  const auto fail = [&](const std::string& message) {
    Diagnostic diagnostic;
    diagnostic.place.file = path;
    diagnostic.place.line = mesh_line(text, mesh.filename, link);
    diagnostic.message = "link " + selfsim::quoted(link) + ": mesh " +
                         selfsim::quoted(mesh.filename) + ": " + message;
    throw InputError(diagnostic);
  };
  const Vec3 scale(mesh.scale.x, mesh.scale.y, mesh.scale.z);
  if (!(scale.minCoeff() > 0 && scale.maxCoeff() <= 1000)) {
    fail("the scale must be above 0 and at most 1000 on every axis, got " +
         format_number(scale.x()) + " " + format_number(scale.y()) + " " +
         format_number(scale.z()));
  }
  std::string file;
  try {
    file = resolve_resource(mesh.filename, path, meshes.packages);
  } catch (const std::runtime_error& error) {
    fail(error.what());
  }
  const auto key = std::make_pair(file, std::array<double, 3>{scale.x(), scale.y(), scale.z()});
  auto found = meshes.read.find(key);
  if (found == meshes.read.end()) {
    const int left = kMaxRobotTriangles - meshes.triangles;
    if (left <= 0) {
      fail("the robot's meshes have more than " + std::to_string(kMaxRobotTriangles) +
           " triangles together (docs/scene.md)");
    }
    std::shared_ptr<const TriangleMesh> read;
    try {
      read = read_mesh_file(file, mesh.filename, scale, std::min(kMaxMeshTriangles, left));
    } catch (const std::runtime_error& error) {
      fail(std::string("cannot read ") + selfsim::quoted(file) + ": " + error.what());
    }
    meshes.triangles += int(read->triangles.size());
    found = meshes.read.emplace(key, std::move(read)).first;
  }
  return Shape::triangles(found->second);
}

LinkShape to_link_shape(const urdf::Collision& collision, const std::string& link,
                        const std::string& path, const std::string& text, MeshReading& meshes) {
  LinkShape out;
  const urdf::Geometry* geometry = collision.geometry.get();
  const std::string needle = "<link name=\"" + link + "\"";
  const std::string collision_of = "link " + selfsim::quoted(link) + ": collision";
  check_origin(collision.origin, path, text, needle, collision_of);
  out.origin = to_eigen(collision.origin);
  const auto length = [&](double value, const char* what) {
    return checked_length(value, path, text, needle, collision_of + " " + what);
  };
  if (geometry == nullptr) fail_urdf(path, text, needle, collision_of + " without geometry");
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
    case urdf::Geometry::MESH: {
      out.shape = read_mesh(static_cast<const urdf::Mesh&>(*geometry), link, path, text, meshes);
      // The shape's frame is the mesh's bounding box centre: the file's origin is at `offset`.
      out.origin = out.origin * Eigen::Translation3d(-out.shape.mesh->offset);
      break;
    }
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
                "joint " + selfsim::quoted(joint.name) +
                    ": only revolute, continuous, prismatic and fixed joints are supported "
                    "(the base's planar pose is the agent's base, not a joint)");
  }
}

// Adjacent links never collide: a link and its parent, and a link and the nearest ancestor that
// has shapes (links without shapes between them do not keep them apart). Links come parents
// first, so each link's nearest shaped ancestor follows from its parent's: linear in the links
// (walking up from every link was quadratic in a long chain without shapes).
void add_adjacent_pairs(RobotModel& model) {
  const int count = static_cast<int>(model.links_.size());
  std::vector<int> nearest_shaped(count, -1);  // the link itself if it has shapes
  std::set<std::pair<int, int>> pairs;
  for (int link = 0; link < count; ++link) {
    const int joint = model.links_[link].parent_joint;
    if (joint >= 0) {
      const int parent = model.joints_[joint].parent_link;
      pairs.insert({std::min(link, parent), std::max(link, parent)});
      const int ancestor = nearest_shaped[parent];
      if (ancestor >= 0) pairs.insert({std::min(link, ancestor), std::max(link, ancestor)});
      nearest_shaped[link] = ancestor;
    }
    if (!model.links_[link].shapes.empty()) nearest_shaped[link] = link;
  }
  model.allowed_.assign(pairs.begin(), pairs.end());
}

}  // namespace

// Reads the URDF into the model's links and joints, parents first (depth first from the root,
// children in urdfdom's order, which is by joint name).
void read_urdf(RobotModel& model, const std::string& path, const PackagePath& packages) {
  read_urdf_text(model, read_input_file(path, "the URDF file"), path, packages);
}

void read_urdf_text(RobotModel& model, const std::string& text, const std::string& path,
                    const PackagePath& packages) {
  require_utf8(text, path);
  const urdf::ModelInterfaceSharedPtr urdf_model = parse_urdf_text(path, text);
  model.name_ = urdf_model->getName();
  std::vector<urdf::LinkConstSharedPtr> stack = {urdf_model->getRoot()};
  std::map<std::string, int> link_index;
  MeshReading meshes{packages, {}, 0};
  std::vector<std::pair<int, std::string>> mimics;  // (joint, the joint it mimics)
  while (!stack.empty()) {
    const urdf::LinkConstSharedPtr link = stack.back();
    stack.pop_back();
    RobotLink out;
    out.name = link->name;
    for (const auto& collision : link->collision_array) {
      if (collision)
        out.shapes.push_back(to_link_shape(*collision, link->name, path, text, meshes));
    }
    if (out.shapes.empty() && link->collision) {
      out.shapes.push_back(to_link_shape(*link->collision, link->name, path, text, meshes));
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
      const std::string joint_named = "joint " + selfsim::quoted(joint.name);
      check_origin(joint.parent_to_joint_origin_transform, path, text, joint_needle, joint_named);
      j.origin = to_eigen(joint.parent_to_joint_origin_transform);
      const Vec3 axis(joint.axis.x, joint.axis.y, joint.axis.z);
      if (j.type != RobotJoint::Type::kFixed) {
        if (axis.norm() < 1e-9) {
          fail_urdf(path, text, joint_needle, joint_named + ": zero axis");
        }
        j.axis = axis.normalized();
        if (joint.limits) {
          const double limits[] = {joint.limits->lower, joint.limits->upper,
                                   joint.limits->velocity};
          for (double limit : limits) {
            if (!(std::abs(limit) <= 1e6)) {
              fail_urdf(path, text, joint_needle, joint_named + ": limits must be finite numbers");
            }
          }
          j.lower = joint.limits->lower;
          j.upper = joint.limits->upper;
          // A joint that may not move at all (or only backwards) is no joint: say so rather
          // than plan with a made-up speed.
          if (!(joint.limits->velocity > 0)) {
            fail_urdf(path, text, joint_needle,
                      joint_named + ": the velocity limit must be above 0, got " +
                          format_number(joint.limits->velocity));
          }
          j.max_velocity = joint.limits->velocity;
        }
        if (j.type == RobotJoint::Type::kContinuous) {
          j.lower = -INFINITY;
          j.upper = INFINITY;
        } else if (!(j.lower <= j.upper)) {
          fail_urdf(path, text, joint_needle, joint_named + ": lower limit above upper limit");
        }
        if (joint.mimic) {  // it follows its leader (checked by check_urdf_document)
          mimics.emplace_back(static_cast<int>(model.joints_.size()), joint.mimic->joint_name);
          j.mimic_multiplier = joint.mimic->multiplier;
          j.mimic_offset = joint.mimic->offset;
        } else {
          j.q_index = model.dof_++;
          model.q_to_joint_.push_back(static_cast<int>(model.joints_.size()));
        }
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
  for (const auto& [follower, leader] : mimics) {
    for (const RobotJoint& j : model.joints_)
      if (j.name == leader) model.joints_[follower].mimic_q = j.q_index;
  }
  add_adjacent_pairs(model);
}

}  // namespace selfsim
