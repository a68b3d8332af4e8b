// Loading a room's doors (docs/scene.md): where each opening is, on which wall, and its body.
#include <cmath>

#include "dsl/names.hpp"
#include "dsl/numbers.hpp"
#include "engine/model/scene_loader.hpp"

namespace selfsim {

namespace {

constexpr double kDoorBodyThickness = 0.1;  // thinner than any wall it stands in
constexpr double kMostOffTheWall = 0.5;     // how far a door's middle may be from its room's side

}  // namespace

void SceneLoader::load_doors(const JsonValue& list, int region_index) {
  const Region& region = scene.regions[region_index];
  for (const JsonValue& item : list.as_array()) {
    item.allow_only({"name", "at", "width", "body", "closed"});
    Door door;
    door.name = read_scene_name(item.at("name"));
    names.add(item.at("name"), door.name, "door");
    door.region = region_index;
    if (region.shape.kind != ShapeKind::kBox) {
      item.fail("door " + selfsim::quoted(door.name) +
                ": only a room shaped as a box has doors, and " + selfsim::quoted(region.name) +
                " is not a box");
    }
    const JsonValue at = item.at("at");
    const std::vector<JsonValue> xy = at.as_array();
    if (xy.size() != 2) at.fail("expected [x, y], the door's middle on the floor");
    door.at = Eigen::Vector2d(xy[0].as_number(), xy[1].as_number());
    door.width = item.has("width") ? item.at("width").as_positive() : 1.0;
    // The side of the room's box nearest the door's middle, in the room's own frame.
    const Eigen::Matrix3d rotation = region.pose.linear();
    const Vec3 local = region.pose.inverse() * Vec3(door.at.x(), door.at.y(), 0);
    const Vec3 half = region.shape.size / 2;
    const double off_x = std::abs(half.x() - std::abs(local.x()));
    const double off_y = std::abs(half.y() - std::abs(local.y()));
    const bool on_x_side = off_x <= off_y;
    const double off = on_x_side ? off_x : off_y;
    if (off > kMostOffTheWall) {
      at.fail("door " + selfsim::quoted(door.name) + " is " + format_number(off) +
              " m from the nearest side of room " + selfsim::quoted(region.name) +
              ": a door's middle must lie on a side of its room (within " +
              format_number(kMostOffTheWall) + " m)");
    }
    const double along = on_x_side ? half.y() : half.x();
    if (door.width > 2 * along) {
      item.at("width").fail("door " + selfsim::quoted(door.name) + " is wider than its wall (" +
                            format_number(2 * along) + " m)");
    }
    const Vec3 normal_local = on_x_side ? Vec3(std::copysign(1.0, local.x()), 0, 0)
                                        : Vec3(0, std::copysign(1.0, local.y()), 0);
    const Vec3 normal = rotation * normal_local;
    door.outward = normal.head<2>().normalized();
    door.closed = item.bool_or("closed", false);
    const bool has_body = item.bool_or("body", false);
    if (door.closed && !has_body) {
      item.at("closed").fail("door " + selfsim::quoted(door.name) +
                             " has no body to close it: give it " +
                             selfsim::quoted("\"body\": true"));
    }
    if (has_body) {
      StaticBody body;
      body.name = door.name;
      body.shape.kind = ShapeKind::kBox;
      body.shape.size = on_x_side ? Vec3(kDoorBodyThickness, door.width, region.shape.size.z())
                                  : Vec3(door.width, kDoorBodyThickness, region.shape.size.z());
      body.pose = region.pose;
      body.pose.translation() = Vec3(door.at.x(), door.at.y(), region.pose.translation().z());
      body.door = static_cast<int>(scene.doors.size());
      door.body = static_cast<int>(scene.bodies.size());
      scene.bodies.push_back(body);
    }
    scene.doors.push_back(door);
  }
}

}  // namespace selfsim
