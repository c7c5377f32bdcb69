// Arm speed: IK solves per second, collision checks, joint paths, candidate views per second.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>
#include <vector>

#include "activemap/hw/arm/candidate_views.hpp"
#include "activemap/hw/arm/desk_reach.hpp"
#include "activemap/hw/arm/joint_path.hpp"

namespace {
using namespace activemap::hw::arm;

const ArmModel& model() {
  static const ArmModel m = ArmModel::load(std::filesystem::path(ACTIVEMAP_SOURCE_DIR) /
                                           "assets/robot/kinova_mico/urdf/m1n6s200_standalone.urdf");
  return m;
}
const ArmCollision& collision() {
  static const ArmCollision c(model());
  return c;
}

// IK of reachable camera poses (FK of random joints) from random seeds, default options.
void BM_IkSolve(benchmark::State& state) {
  InverseKinematics ik(model());
  std::mt19937_64 rng(1);
  std::vector<std::pair<activemap::slam::Isometry3, JointVector>> cases;
  for (int i = 0; i < 256; ++i) {
    const JointVector q = model().random_within_limits(rng);
    cases.emplace_back(model().T_world_camera(q), model().random_within_limits(rng));
  }
  size_t i = 0, ok = 0;
  for (auto _ : state) {
    const auto& [T, seed] = cases[i++ % cases.size()];
    const IkResult r = ik.solve_world_camera(T, seed);
    ok += r.ok;
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
  state.counters["success"] = static_cast<double>(ok) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_IkSolve)->Unit(benchmark::kMicrosecond);

// IK from a seed near the answer (the next view, tracking a moving target).
void BM_IkSolveNearSeed(benchmark::State& state) {
  InverseKinematics ik(model());
  std::mt19937_64 rng(2);
  std::normal_distribution<double> n(0.0, 0.1);
  std::vector<std::pair<activemap::slam::Isometry3, JointVector>> cases;
  for (int i = 0; i < 256; ++i) {
    const JointVector q = model().random_within_limits(rng);
    JointVector seed = q;
    for (Eigen::Index k = 0; k < seed.size(); ++k) seed[k] += n(rng);
    cases.emplace_back(model().T_world_camera(q), seed);
  }
  size_t i = 0;
  for (auto _ : state) {
    const auto& [T, seed] = cases[i++ % cases.size()];
    benchmark::DoNotOptimize(ik.solve_world_camera(T, seed));
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_IkSolveNearSeed)->Unit(benchmark::kMicrosecond);

void BM_ForwardKinematicsAllLinks(benchmark::State& state) {
  std::mt19937_64 rng(3);
  const JointVector q = model().random_within_limits(rng);
  for (auto _ : state) benchmark::DoNotOptimize(model().T_base_links(q));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_ForwardKinematicsAllLinks)->Unit(benchmark::kMicrosecond);

// Full check (desk, no objects, self collision) at random joints.
void BM_CollisionCheck(benchmark::State& state) {
  std::mt19937_64 rng(4);
  std::vector<JointVector> qs;
  for (int i = 0; i < 256; ++i) qs.push_back(model().random_within_limits(rng));
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(collision().check(qs[i++ % qs.size()]));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_CollisionCheck)->Unit(benchmark::kMicrosecond);

// A collision-checked joint path from home across the desk (about 1.5 rad of base turn).
void BM_JointPathPlan(benchmark::State& state) {
  JointVector goal = model().home();
  goal[0] += 1.5;
  goal[4] += 0.3;
  goal = model().wrap(goal);
  for (auto _ : state) benchmark::DoNotOptimize(plan_joint_path(model(), &collision(), model().home(), goal));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_JointPathPlan)->Unit(benchmark::kMillisecond);

// One NBV step's candidates around a target on the desk (300 samples, SPEC section 4);
// items = sampled poses, views_per_s = kept (reachable, collision-free) views per second.
void BM_CandidateViews(benchmark::State& state) {
  InverseKinematics ik(model());
  int64_t kept = 0, sampled = 0;
  for (auto _ : state) {
    CandidateStats stats;
    const auto views = sample_candidate_views(ik, collision(), {0.35, 0.0, 0.05}, model().home(), {}, &stats);
    benchmark::DoNotOptimize(views);
    kept += stats.kept;
    sampled += stats.sampled;
  }
  state.SetItemsProcessed(sampled);
  state.counters["views_per_s"] = benchmark::Counter(static_cast<double>(kept), benchmark::Counter::kIsRate);
  state.counters["kept"] = static_cast<double>(kept) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_CandidateViews)->Unit(benchmark::kMillisecond);

// The desk reach report (10 cm grid, camera 40 cm above, looking down) over the default
// scene's desk (x 0.1..0.7, y -0.4..0.4, surface at z = 0).
void BM_DeskReach(benchmark::State& state) {
  InverseKinematics ik(model());
  activemap::hw::sim::DeskSpec desk;
  desk.size = {0.6, 0.8};
  desk.centre = {0.4, 0.0};
  double fraction = 0.0;
  for (auto _ : state) fraction = desk_reach(ik, collision(), desk, model().home()).fraction();
  state.counters["fraction"] = fraction;
}
BENCHMARK(BM_DeskReach)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
