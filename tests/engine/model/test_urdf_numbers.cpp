// URDF numbers: every number urdfdom reads must be a decimal as the other readers take them;
// hex, `inf`, `nan`, overflowing and trailing text are refused at their attribute (urdfdom
// refused most of them too, but named only the file or the link).
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "dsl/diagnostics.hpp"
#include "engine/model/robot_model.hpp"

using namespace selfsim;

namespace {

// A two-link robot whose numbers can be replaced one at a time: `values` maps a slot name
// (below) to the text written there. Line 4 holds the link's collision cylinder, line 6 the
// joint's origin, line 7 its axis and limit; column counts are of the attribute's name.
using Values = std::map<std::string, std::string>;

struct SmallRobot {
  std::string dir, urdf, sidecar;
  explicit SmallRobot(const Values& values, const std::string& extra = "") {
    const auto at = [&](const std::string& slot, const std::string& usual) {
      const auto found = values.find(slot);
      return found == values.end() ? usual : found->second;
    };
    static int count = 0;
    dir = (std::filesystem::temp_directory_path() /
           ("selfsim_urdf_numbers_" + std::to_string(::getpid()) + "_" + std::to_string(++count)))
              .string();
    std::filesystem::create_directories(dir);
    urdf = dir + "/small.urdf";
    sidecar = dir + "/small.sidecar.json";
    std::ofstream(urdf)
        << "<robot name=\"small\">\n"                                                          // 1
        << "<link name=\"l0\"/>\n"                                                             // 2
        << "<link name=\"l1\">\n"                                                              // 3
        << "<collision><geometry><cylinder radius=\"" << at("radius", "0.1")                   // 4
        << "\" length=\"0.2\"/></geometry></collision></link>\n"                               //
        << "<joint name=\"j1\" type=\"revolute\"><parent link=\"l0\"/><child link=\"l1\"/>\n"  // 5
        << "<origin xyz=\"" << at("xyz", "0 0 0.5") << "\" rpy=\"0 0 0\"/>\n"                  // 6
        << "<axis xyz=\"" << at("axis", "0 0 1") << "\"/><limit lower=\"-1\" upper=\""         // 7
        << at("upper", "1") << "\" effort=\"1\" velocity=\"" << at("velocity", "1")
        << "\"/></joint>\n"
        << extra << "</robot>\n";
    std::ofstream(sidecar) << "{\"hands\": [{\"name\": \"h\", \"link\": \"l1\", \"arm_joints\": "
                              "[\"j1\"]}], \"eyes\": {\"link\": \"l0\"}}";
  }
  ~SmallRobot() { std::filesystem::remove_all(dir); }
  SmallRobot(const SmallRobot&) = delete;
  SmallRobot& operator=(const SmallRobot&) = delete;

  std::string error() const {
    try {
      RobotModel::load(urdf, sidecar);
    } catch (const InputError& error) {
      return error.what();
    }
    return "(no error)";
  }
};

}  // namespace

TEST_CASE("a hex number in a URDF origin is refused at its attribute, naming the joint") {
  const SmallRobot robot(Values{{"xyz", "0x10 0 0"}});
  const std::string message = robot.error();
  INFO(message);
  CHECK(message.rfind(robot.urdf +
                          ":6:9: error: invalid URDF: joint `j1`: <origin> attribute `xyz`: hex "
                          "numbers are not read: write numbers in decimal, got `0x10`\n",
                      0) == 0);
  // The line is shown with a caret under the attribute.
  CHECK(message.find("<origin xyz=\"0x10 0 0\" rpy=\"0 0 0\"/>\n        ^") != std::string::npos);
}

TEST_CASE("hex, overflowing, infinite, NaN and unit-suffixed URDF numbers are refused in place") {
  struct Case {
    std::string slot, value, place, what, problem;
  };
  const Case cases[] = {
      {"velocity", "0x1p3", ":7:", "joint `j1`: <limit> attribute `velocity`",
       "hex numbers are not read: write numbers in decimal"},
      {"upper", "1e400", ":7:", "joint `j1`: <limit> attribute `upper`", "the number is too large"},
      {"axis", "0 0 inf", ":7:7:", "joint `j1`: <axis> attribute `xyz`", "not a decimal number"},
      {"radius", "nan", ":4:32:", "link `l1`: <cylinder> attribute `radius`",
       "not a decimal number"},
      {"radius", "0.1m", ":4:32:", "link `l1`: <cylinder> attribute `radius`",
       "not a decimal number"},
  };
  for (const Case& bad : cases) {
    DYNAMIC_SECTION(bad.slot << " = " << bad.value) {
      const SmallRobot robot(Values{{bad.slot, bad.value}});
      const std::string message = robot.error();
      INFO(message);
      CHECK(message.rfind(robot.urdf + bad.place, 0) == 0);
      const std::string number = bad.value.substr(bad.value.rfind(' ') + 1);
      CHECK(message.find("error: invalid URDF: " + bad.what + ": " + bad.problem + ", got `" +
                         number + "`") != std::string::npos);
    }
  }
}

TEST_CASE("decimal numbers in every written form still read as their values") {
  const SmallRobot robot(
      Values{{"xyz", "+1e-1 .25 -2.5E-1"}, {"velocity", "2."}, {"radius", "5e-2"}});
  const auto model = RobotModel::load(robot.urdf, robot.sidecar);
  const RobotJoint& joint = model->joints().at(0);
  CHECK(joint.origin.translation().x() == Approx(0.1));
  CHECK(joint.origin.translation().y() == Approx(0.25));
  CHECK(joint.origin.translation().z() == Approx(-0.25));
  CHECK(joint.max_velocity == Approx(2));
}

TEST_CASE("numbers inside elements urdfdom does not read are left to the tools that read them") {
  const SmallRobot robot(Values{}, "<gazebo><limit velocity=\"0x10\"/></gazebo>\n");
  CHECK(robot.error() == "(no error)");
}

TEST_CASE("an empty number in a URDF is refused at its attribute") {
  const SmallRobot robot(Values{{"radius", " "}});
  const std::string message = robot.error();
  INFO(message);
  CHECK(message.rfind(robot.urdf +
                          ":4:32: error: invalid URDF: link `l1`: <cylinder> attribute `radius`: "
                          "empty, where a decimal number is meant\n",
                      0) == 0);
}
