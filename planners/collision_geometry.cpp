// FCL shapes for selfsim's primitives and meshes; meshes' BVH models shared between worlds;
// the exact test of two placed FCL objects, and of two placed shapes (collision.hpp).
#include "planners/collision_geometry.hpp"

#include <fcl/fcl.h>

#include <map>
#include <mutex>

#include "engine/model/mesh.hpp"
#include "planners/collision.hpp"  // shapes_overlap

namespace selfsim {

namespace {

using MeshModel = fcl::BVHModel<fcl::OBBRSSd>;

// The BVH models of the meshes in use, one per mesh: a collision world is built for every
// motion planned, and rebuilding a mesh's hierarchy each time would cost more than the motion.
// Entries are immutable once built (what they give never depends on the cache) and die with
// their mesh; the mutex makes it safe for worlds built on several threads.
std::shared_ptr<MeshModel> mesh_model(const std::shared_ptr<const TriangleMesh>& mesh) {
  struct Entry {
    std::weak_ptr<const TriangleMesh> mesh;
    std::shared_ptr<MeshModel> model;
  };
  static std::mutex mutex;
  static std::map<const TriangleMesh*, Entry> models;
  std::lock_guard<std::mutex> lock(mutex);
  const auto found = models.find(mesh.get());
  if (found != models.end() && found->second.mesh.lock() == mesh) return found->second.model;
  for (auto it = models.begin(); it != models.end();) {
    it = it->second.mesh.expired() ? models.erase(it) : std::next(it);
  }
  auto model = std::make_shared<MeshModel>();
  model->beginModel(int(mesh->triangles.size()), int(mesh->vertices.size()));
  std::vector<fcl::Vector3d> points(mesh->vertices.begin(), mesh->vertices.end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh->triangles.size());
  for (const auto& t : mesh->triangles) triangles.emplace_back(t[0], t[1], t[2]);
  model->addSubModel(points, triangles);
  model->endModel();
  model->computeLocalAABB();
  models[mesh.get()] = Entry{mesh, model};
  return model;
}

}  // namespace

std::shared_ptr<fcl::CollisionGeometryd> make_geometry(const Shape& shape, double padding) {
  switch (shape.kind) {
    case ShapeKind::kBox:
      return std::make_shared<fcl::Boxd>(shape.size.x() + 2 * padding, shape.size.y() + 2 * padding,
                                         shape.size.z() + 2 * padding);
    case ShapeKind::kCylinder:
      return std::make_shared<fcl::Cylinderd>(shape.radius + padding, shape.length + 2 * padding);
    case ShapeKind::kSphere:
      return std::make_shared<fcl::Sphered>(shape.radius + padding);
    case ShapeKind::kCapsule:
      return std::make_shared<fcl::Capsuled>(shape.radius + padding, shape.length);
    case ShapeKind::kMesh:
      return mesh_model(shape.mesh);
  }
  return nullptr;
}

bool objects_touch(const fcl::CollisionObjectd* a, const fcl::CollisionObjectd* b, double margin) {
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(a, b, request, result);
  if (result.isCollision()) return true;
  if (!(margin > 0)) return false;
  fcl::DistanceRequestd distance_request;
  fcl::DistanceResultd distance_result;
  return fcl::distance(a, b, distance_request, distance_result) < margin;
}

bool shapes_overlap(const PlacedShape& a, const PlacedShape& b) {
  const fcl::CollisionObjectd oa(make_geometry(a.shape, 0), a.pose);
  const fcl::CollisionObjectd ob(make_geometry(b.shape, 0), b.pose);
  return objects_touch(&oa, &ob, 0);
}

}  // namespace selfsim
