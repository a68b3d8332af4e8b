// Sight lines through a mesh: selfsim's own BVH (engine/sight/mesh_sight.hpp) against testing
// every triangle and against FCL's BVH model (OBBRSS) hit by a thin capsule along the line, on
// the same segments in the same run. Usage: bench_mesh_sight [LINES [SEED [STACKS]]].
#include <fcl/fcl.h>
#include <time.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "engine/model/mesh.hpp"
#include "engine/sight/mesh_sight.hpp"

using namespace selfsim;

namespace {

double cpu_now() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// A bumpy ball of radius about 0.3 m: `stacks` x 2 `stacks` quads, two triangles each.
std::shared_ptr<TriangleMesh> bumpy_ball(int stacks) {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
  const int slices = 2 * stacks;
  for (int i = 0; i <= stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      const double theta = M_PI * i / stacks, phi = 2 * M_PI * j / slices;
      const double r = 0.3 * (1 + 0.1 * std::sin(5 * theta) * std::cos(7 * phi));
      vertices.emplace_back(r * std::sin(theta) * std::cos(phi),
                            r * std::sin(theta) * std::sin(phi), r * std::cos(theta));
    }
  }
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      const int a = i * slices + j, b = i * slices + (j + 1) % slices;
      const int c = a + slices, d = b + slices;
      triangles.push_back({a, c, b});
      triangles.push_back({b, c, d});
    }
  }
  return TriangleMesh::build(std::move(vertices), std::move(triangles));
}

struct Segment {
  Vec3 from, to;
};

}  // namespace

int main(int argc, char** argv) {
  const int count = argc > 1 ? std::atoi(argv[1]) : 20000;
  const unsigned seed = argc > 2 ? unsigned(std::atoi(argv[2])) : 7u;
  const int stacks = argc > 3 ? std::atoi(argv[3]) : 100;
  const auto mesh = bumpy_ball(stacks);
  // Eyes 2-4 m away looking at points within 0.5 m of the ball: about half the lines hit it.
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::vector<Segment> lines;
  for (int i = 0; i < count; ++i) {
    Vec3 direction(unit(random), unit(random), unit(random));
    direction.normalize();
    const Vec3 from = direction * (2 + std::abs(unit(random)) * 2);
    const Vec3 to = 0.5 * Vec3(unit(random), unit(random), unit(random));
    lines.push_back({from, to});
  }
  auto time = [&](auto&& query, std::vector<char>& answers) {
    double best = 1e300;
    for (int round = 0; round < 3; ++round) {
      answers.assign(lines.size(), 0);
      const double start = cpu_now();
      for (std::size_t i = 0; i < lines.size(); ++i) answers[i] = query(lines[i]) ? 1 : 0;
      best = std::min(best, cpu_now() - start);
    }
    return best * 1e9 / double(lines.size());
  };
  std::vector<char> ours, brute, fcl_answers;
  const double ours_ns = time(
      [&](const Segment& s) { return segment_crosses_mesh(*mesh, s.from, s.to - s.from); }, ours);
  const double brute_ns = time(
      [&](const Segment& s) {
        return segment_crosses_mesh_brute_force(*mesh, s.from, s.to - s.from);
      },
      brute);
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Vector3d> points(mesh->vertices.begin(), mesh->vertices.end());
  std::vector<fcl::Triangle> faces;
  for (const auto& t : mesh->triangles) faces.emplace_back(t[0], t[1], t[2]);
  model->beginModel();
  model->addSubModel(points, faces);
  model->endModel();
  const fcl::CollisionObjectd mesh_object(model);
  const double fcl_ns = time(
      [&](const Segment& s) {
        const Vec3 delta = s.to - s.from;
        const double length = delta.norm();
        auto capsule = std::make_shared<fcl::Capsuled>(1e-6, length);
        fcl::Transform3d pose = fcl::Transform3d::Identity();
        pose.linear() =
            Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), delta / length).toRotationMatrix();
        pose.translation() = (s.from + s.to) / 2;
        const fcl::CollisionObjectd line(capsule, pose);
        fcl::CollisionRequestd request;
        fcl::CollisionResultd result;
        fcl::collide(&line, &mesh_object, request, result);
        return result.isCollision();
      },
      fcl_answers);
  int differ_brute = 0, differ_fcl = 0, blocked = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    differ_brute += ours[i] != brute[i];
    differ_fcl += ours[i] != fcl_answers[i];
    blocked += ours[i];
  }
  std::printf("mesh: %zu triangles, %d lines (seed %d), fastest of 3 rounds\n",
              mesh->triangles.size(), count, int(seed));
  std::printf("  selfsim BVH:          %9.1f ns/line\n", ours_ns);
  std::printf("  every triangle:       %9.1f ns/line  (%.1fx)\n", brute_ns, brute_ns / ours_ns);
  std::printf("  FCL OBBRSS + capsule: %9.1f ns/line  (%.1fx)\n", fcl_ns, fcl_ns / ours_ns);
  std::printf("  blocked: %.1f%%; answers differing from every triangle: %d, from FCL: %d\n",
              100.0 * blocked / count, differ_brute, differ_fcl);
  return differ_brute == 0 ? 0 : 1;
}
