// The scene's constant model (bodies, regions, objects, agents, settings), its look-ups and its
// loading (scene_loader.cpp, scene_agents.cpp).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dsl/names.hpp"
#include "engine/model/geometry.hpp"
#include "engine/model/robot_model.hpp"
#include "engine/model/world.hpp"

namespace selfsim {

/// A fixed body that blocks sight and motion: walls, tables, occluders.
struct StaticBody {
  std::string name;
  Shape shape;
  Pose pose = Pose::Identity();
  int door = -1;  ///< the door this body closes (present only while it is closed), or -1
};

/// A doorway in a wall of a room: an opening people walk through, optionally closed by a door
/// body (which blocks sight and walking while it is closed; WorldState::doors_closed).
struct Door {
  std::string name;
  int region = -1;                                     ///< the room whose wall it is in
  Eigen::Vector2d at = Eigen::Vector2d::Zero();        ///< the opening's middle on the floor
  Eigen::Vector2d outward = Eigen::Vector2d::UnitX();  ///< its wall's normal, out of the room
  double width = 1;                                    ///< the opening's width (m)
  int body = -1;        ///< the door body (index into SceneModel::bodies), or -1: an opening only
  bool closed = false;  ///< how it starts (a door without a body is always open)
};

/// A named volume: a goal area, a repository, a room, or a container that holds objects.
struct Region {
  std::string name;
  std::string kind;  ///< "area", "room", "container", ... (free text, documented)
  Shape shape;       ///< the volume
  Pose pose = Pose::Identity();
  int parent = -1;  ///< the smallest region containing this one, or -1
};

/// A movable object's constant description.
struct ObjectModel {
  std::string id;
  std::string kind;  ///< e.g. "cylinder", "football"
  std::string colour;
  Shape shape;
  bool graspable = true;
};

/// A human's simple body: a torso cylinder standing on the floor and a head sphere on top.
struct HumanBody {
  double torso_radius = 0.2;
  double torso_height = 1.45;
  double head_radius = 0.12;
  double eye_height = 1.6;  ///< above the floor
};

/// Where an agent looks: a fixed heading, or turning to track another agent.
struct Gaze {
  enum class Mode { kFixed, kTrack };
  Mode mode = Mode::kFixed;
  double yaw = 0;   ///< kFixed: world heading (radians)
  int target = -1;  ///< kTrack: agent index
};

/// An agent's constant description.
struct AgentModel {
  enum class Kind { kRobot, kHuman };
  std::string name;
  Kind kind = Kind::kHuman;
  std::shared_ptr<const RobotModel> robot;  ///< robots only
  HumanBody body;                           ///< humans only
  double fov_horizontal_deg = 120;          ///< humans (robots: RobotEyes)
  double fov_vertical_deg = 90;
  double range = 12;
  Gaze gaze;
  int hands = 2;  ///< how many things it can hold (robots: RobotModel hands)
};

/// The whole constant scene. Shared as std::shared_ptr<const SceneModel>.
struct SceneModel {
  std::string name;
  std::string path;                   ///< the file it was loaded from
  double frame_rate = 30;             ///< frames per second of the virtual clock
  int mind_depth = 2;                 ///< levels of minds modelling minds
  double visibility_threshold = 0.3;  ///< fraction of sample points that must be in sight
  int root_agent = -1;                ///< observer mode: a robot whose mind is the root, or -1
  double walking_speed = 1.4;         ///< observer mode: how fast people walk (m/s)
  std::vector<StaticBody> bodies;
  std::vector<Region> regions;
  std::vector<ObjectModel> objects;
  std::vector<AgentModel> agents;
  std::vector<Door> doors;  ///< every room's doors, in the order the rooms declare them

  int find_door(const std::string& name) const;  ///< -1 if absent
  int find_object(const std::string& id) const;  ///< -1 if absent
  int find_agent(const std::string& name) const;
  int find_region(const std::string& name) const;
  /// The most specific region containing `point` (containers before rooms), or -1.
  int region_at(const Vec3& point) const;
  /// Every name goals may use (objects, agents, regions, kinds), for "did you mean".
  std::vector<std::string> names() const;
  std::vector<std::string> object_names() const;  ///< object ids, in object order
  std::vector<std::string> agent_names() const;   ///< agent names, in agent order
  std::vector<std::string> region_names() const;  ///< region names, in region order
  /// The hands of agent `agent` by hand index: a robot's from its sidecar, a human's
  /// human_hand_names() (as many as it has); none for an index out of range.
  std::vector<std::string> hand_names(int agent) const;
  /// The name of hand `hand` of agent `agent` for output: "" for no agent or no hand (< 0),
  /// the number for a hand the agent does not have.
  std::string hand_name(int agent, int hand) const;
};

/// A human's hands by index: "left" (0) and "right" (1), the only place these names are spelt.
const std::vector<std::string>& human_hand_names();

/// A loaded scene: the constant model and the initial world.
struct Scene {
  std::shared_ptr<const SceneModel> model;
  WorldState initial;
};

/// The volume of a region's shape (m^3); the smallest region around a point is the most specific.
double region_volume(const Region& region);

/// The names a scene offers to goals (agents with their kinds, objects, kinds, regions).
NameTable name_table(const SceneModel& scene);

/// The most minds a scene's mind tree may hold (every agent modelled to `mind_depth`).
inline constexpr int kMaxMinds = 10000;

/// How a scene's robots find their files: the packages their URDFs' `package://` URIs name.
struct SceneLoadOptions {
  PackagePath packages;
};

/// Reads a scene JSON file (and the robots' URDFs it names, relative to the file, with their
/// meshes and SRDFs); throws InputError with line/column or JSON pointer on any problem.
Scene load_scene(const std::string& path, const SceneLoadOptions& options = {});

}  // namespace selfsim
