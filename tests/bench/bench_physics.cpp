// Physics speed (issue 7): internal steps (1/240 s) per second (the rate column of
// docs/results.md) of physics::World with 20
// dynamic virtual bodies on the desk among four map objects.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>

#include "activemap/physics/world.hpp"

namespace {
using namespace activemap;
using physics::World;

constexpr double kStep = 1.0 / 240;

physics::VirtualBodyShape box_hull(const Eigen::Vector3d& h) {
  physics::VirtualBodyShape s;
  for (int i = 0; i < 8; ++i)
    s.points_m.emplace_back((i & 1 ? 1 : -1) * h.x(), (i & 2 ? 1 : -1) * h.y(), (i & 4 ? 1 : -1) * h.z());
  return s;
}

// A rough convex "mug" of 64 points (a glTF model's hull would look like this).
physics::VirtualBodyShape cylinder_hull(double r, double hh) {
  physics::VirtualBodyShape s;
  for (int i = 0; i < 32; ++i) {
    const double a = 2 * M_PI * i / 32;
    for (double z : {-hh, hh}) s.points_m.emplace_back(r * std::cos(a), r * std::sin(a), z);
  }
  return s;
}

// The desk with four map objects and 20 bodies (hull boxes, box compounds, hull
// cylinders) dropped from 5-25 cm in a 5 x 4 grid, random sizes and yaws (seeded).
std::unique_ptr<World> make_world(unsigned seed) {
  auto world = std::make_unique<World>();
  slam::ObjectMap map;
  const Eigen::Vector3d centres[4] = {{0.15, 0.15, 0.05}, {-0.15, 0.15, 0.06}, {0.15, -0.15, 0.04}, {-0.15, -0.15, 0.05}};
  for (int i = 0; i < 4; ++i) {
    slam::MapObject o;
    o.id = i;
    o.shape = i % 2 ? slam::ObjectShape::cylinder : slam::ObjectShape::cuboid;
    o.centre = centres[i];
    o.rpy = {0, 0, 0.3 * i};
    o.half_extents = {0.04, 0.04, centres[i].z()};
    map.objects.push_back(o);
  }
  world->sync_map(map);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> size(0.015, 0.03), yaw(-M_PI, M_PI), height(0.05, 0.25);
  for (int i = 0; i < 20; ++i) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::AngleAxisd(yaw(rng), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    T.translation() = Eigen::Vector3d(-0.2 + 0.1 * (i % 5), -0.15 + 0.1 * (i / 5), height(rng));
    const Eigen::Vector3d h(size(rng), size(rng), size(rng));
    physics::VirtualBodyShape shape;
    if (i % 3 == 0) {
      shape = box_hull(h);
    } else if (i % 3 == 1) {
      shape.boxes.emplace_back(Eigen::Isometry3d::Identity(), h);
    } else {
      shape = cylinder_hull(h.x(), h.z());
    }
    world->add_virtual_body(shape, 600.0, T);
  }
  return world;
}

// The first 2 s after the drop: bodies fall, hit the desk, the map objects and each other.
void BM_PhysicsStep20BodiesSettling(benchmark::State& state) {
  unsigned seed = 1;
  auto world = make_world(seed);
  long steps = 0;
  for (auto _ : state) {
    if (world->internal_steps() >= 480) {
      state.PauseTiming();
      world = make_world(++seed);
      state.ResumeTiming();
    }
    world->step(kStep);
    ++steps;
  }
  state.SetItemsProcessed(steps);
  state.counters["bodies"] = 20;
}
BENCHMARK(BM_PhysicsStep20BodiesSettling)->Unit(benchmark::kMicrosecond);

// After 3 s: everything resting on the desk (Bullet puts resting bodies to sleep).
void BM_PhysicsStep20BodiesResting(benchmark::State& state) {
  auto world = make_world(1);
  for (int i = 0; i < 720; ++i) world->step(kStep);
  long steps = 0;
  for (auto _ : state) {
    world->step(kStep);
    ++steps;
  }
  state.SetItemsProcessed(steps);
  state.counters["kinetic_energy_J"] = world->kinetic_energy_J();
}
BENCHMARK(BM_PhysicsStep20BodiesResting)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
